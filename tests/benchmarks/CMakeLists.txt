# Google Benchmark programs (and the mapping accuracy benchmark): never part of the test run.
#   rigscope_add_benchmark(NAME <name> SOURCES <files...> [LIBS <targets...>])
function(rigscope_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE rigscope_core rigscope_warnings benchmark::benchmark ${B_LIBS})
  target_compile_definitions(${B_NAME} PRIVATE RIGSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             RIGSCOPE_SAMPLE="${RIGSCOPE_SAMPLE_CHARACTER}")
  set_target_properties(${B_NAME} PROPERTIES AUTOMOC OFF)
  rigscope_use_large_pages(${B_NAME}) # measure what the executables run
endfunction()

foreach(dir mapping skinning bounds optimize io tools gui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
