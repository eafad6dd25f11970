# Keyframe reduction (core/optimize): the three modes, statistics, and the export of optimized files.
add_library(rigscope_optimize_fixtures STATIC optimize_fixtures.cpp optimize_fixtures.h)
target_link_libraries(rigscope_optimize_fixtures PUBLIC rigscope_test_support PRIVATE rigscope_warnings)
set_target_properties(rigscope_optimize_fixtures PROPERTIES AUTOMOC OFF)

foreach(name meep lossless lossy stats keys_per_bone)
  rigscope_add_test(NAME test_optimize_${name} SOURCES test_optimize_${name}.cpp LIBS rigscope_optimize_fixtures)
endforeach()
foreach(name export file_size)
  rigscope_add_test(NAME test_optimize_${name} SOURCES test_optimize_${name}.cpp
                    LIBS rigscope_optimize_fixtures TinyGLTF::TinyGLTF)
  target_include_directories(test_optimize_${name} SYSTEM PRIVATE /usr/include/stb)
endforeach()
