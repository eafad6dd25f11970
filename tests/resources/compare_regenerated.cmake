# Runs the sample generator and compares its output with the committed sample: the generator must be
# deterministic and the committed file must be what the generator's sources make. On a mismatch the
# regenerated file is left at OUT for inspection.
#   cmake -DGENERATOR=... -DCOMMITTED=... -DOUT=... -P compare_regenerated.cmake
execute_process(COMMAND ${GENERATOR} ${OUT} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${GENERATOR} failed (exit ${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${COMMITTED} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${COMMITTED} is not what the generator makes now; the regenerated file is ${OUT}")
endif()
