# Qt Test suites, one executable per test file, registered with CTest; folders mirror the sources.
#
#   rigscope_add_test(NAME <name> SOURCES <files...> [LIBS <targets...>] [GUI] [LABELS <labels...>])
#
# GUI tests run under xvfb-run (Mesa's software OpenGL) when it is available; QT_QPA_PLATFORM=offscreen
# cannot create an OpenGL context. Every test gets RIGSCOPE_SOURCE_DIR, RIGSCOPE_SAMPLE, RIGSCOPE_CLI and
# RIGSCOPE_TEST_ASSETS (the real characters in ../shared/assets, when present) as compile definitions.

find_program(XVFB_RUN xvfb-run)
get_filename_component(RIGSCOPE_DEFAULT_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets" ABSOLUTE)
set(RIGSCOPE_TEST_ASSETS "${RIGSCOPE_DEFAULT_ASSETS}" CACHE PATH "Folder of real third-party characters (optional)")

add_library(rigscope_test_support STATIC support/test_support.cpp support/test_support.h)
target_link_libraries(rigscope_test_support PUBLIC rigscope_core Qt6::Test PRIVATE rigscope_warnings TinyGLTF::TinyGLTF)
target_include_directories(rigscope_test_support SYSTEM PRIVATE /usr/include/stb)
target_compile_definitions(rigscope_test_support PUBLIC
  RIGSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  RIGSCOPE_SAMPLE="${RIGSCOPE_SAMPLE_CHARACTER}"
  RIGSCOPE_CLI="$<TARGET_FILE:rigscope-cli>"
  RIGSCOPE_DEFAULT_TEST_ASSETS="${RIGSCOPE_TEST_ASSETS}")

function(rigscope_add_test)
  cmake_parse_arguments(T "GUI" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE rigscope_test_support rigscope_warnings ${T_LIBS})
  if(T_GUI)
    if(XVFB_RUN)
      add_test(NAME ${T_NAME} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${T_NAME}>)
    else()
      add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    endif()
    set_tests_properties(${T_NAME} PROPERTIES LABELS "gui;${T_LABELS}")
    if(RIGSCOPE_SANITIZE) # keeps Mesa's driver mapped until LeakSanitizer has run (see the file)
      target_sources(${T_NAME} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support/keep_libraries_loaded.cpp)
      target_link_options(${T_NAME} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
    endif()
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
    set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" LABELS "core;${T_LABELS}")
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT 600)
  if(TARGET rigscope-cli)
    add_dependencies(${T_NAME} rigscope-cli)
  endif()
endfunction()

# Each concept folder owns its CMakeLists.txt and calls rigscope_add_test.
foreach(dir core/common core/rig core/io core/animation core/mapping core/skinning core/bounds core/evaluation core/lod core/picking
            core/optimize core/profile core/session core/output resources cli crosscheck app/common)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
if(RIGSCOPE_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
