# The mapping accuracy benchmark (precision/recall of both mappers on the committed rigs) and the
# Google Benchmark timing of the smart mapper on a 1,000-bone skeleton. Neither is part of the test run.
set(RIGSCOPE_MAPPING_RIG_SOURCES ${CMAKE_SOURCE_DIR}/tests/core/mapping/benchmark_rig.cpp
                                 ${CMAKE_SOURCE_DIR}/tests/core/mapping/benchmark_rig.h)
rigscope_add_benchmark(NAME rigscope-mapping-benchmark SOURCES mapping_accuracy.cpp ${RIGSCOPE_MAPPING_RIG_SOURCES})
target_include_directories(rigscope-mapping-benchmark PRIVATE ${CMAKE_SOURCE_DIR}/tests/core/mapping)
rigscope_add_benchmark(NAME rigscope-mapping-timing SOURCES mapping_timing.cpp ${RIGSCOPE_MAPPING_RIG_SOURCES})
target_include_directories(rigscope-mapping-timing PRIVATE ${CMAKE_SOURCE_DIR}/tests/core/mapping)
