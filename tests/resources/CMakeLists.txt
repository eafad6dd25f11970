rigscope_add_test(NAME test_resources_sample SOURCES test_resources_sample.cpp)

# Only when the generator is built (-DRIGSCOPE_BUILD_SAMPLE_GENERATOR=ON): regenerating must reproduce
# the committed sample byte for byte.
if(TARGET rigscope-make-sample)
  add_test(NAME test_resources_sample_regenerates
           COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:rigscope-make-sample>
                   -DCOMMITTED=${RIGSCOPE_SAMPLE_CHARACTER} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/regenerated_sample.glb
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_regenerated.cmake)
  set_tests_properties(test_resources_sample_regenerates PROPERTIES LABELS "core" TIMEOUT 120)
endif()
