cmake_minimum_required(VERSION 3.25)
project(RigScope VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Inspect rigged characters: bone mapping, live bounds, keyframe reduction")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RIGSCOPE_BUILD_GUI "Build the Qt Widgets application (needs Qt6 Gui/Widgets/OpenGL)" ON)
option(RIGSCOPE_BUILD_TESTS "Build the Qt Test suites" ON)
option(RIGSCOPE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(RIGSCOPE_WERROR "Treat warnings in RigScope's own code as errors" OFF)
option(RIGSCOPE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIGSCOPE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (needs Clang, e.g. clang++-14)" OFF)

# Sanitizers apply to every target of the project (core, CLI, tests), so that the code the tests or the
# fuzzers reach is instrumented; UB is fatal so that a test or fuzzer run fails on the first report.
if(RIGSCOPE_SANITIZE OR RIGSCOPE_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(RIGSCOPE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RIGSCOPE_BUILD_FUZZERS needs Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings apply to our targets only (through this interface library), never to third-party headers,
# which are included as SYSTEM by their imported targets.
add_library(rigscope_warnings INTERFACE)
target_compile_options(rigscope_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(RIGSCOPE_WERROR)
  target_compile_options(rigscope_warnings INTERFACE -Werror)
endif()

# core/ may see QtCore only: Gui and Widgets are not even looked up here.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(TinyGLTF REQUIRED)
find_package(glm REQUIRED)
set(CMAKE_AUTOMOC ON)

set(RIGSCOPE_SAMPLE_CHARACTER "${CMAKE_SOURCE_DIR}/resources/sample/rigscope_sample.glb")

# ---- Install layout (see "Install and package" at the end) -------------------------------------------
# The executables find installed data relative to their own folder, so an installation works from any
# prefix: only the relative path from bin/ to share/rigscope is compiled in.
include(GNUInstallDirs)
set(RIGSCOPE_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/rigscope")
file(RELATIVE_PATH RIGSCOPE_DATA_DIR_FROM_BIN "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/rigscope")

add_subdirectory(core)
if(EXISTS ${CMAKE_SOURCE_DIR}/resources/CMakeLists.txt)
  add_subdirectory(resources) # the sample generator (off by default: the .glb is committed)
endif()
add_subdirectory(app/common)
add_subdirectory(app/cli)

if(RIGSCOPE_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets OpenGL OpenGLWidgets Concurrent Charts)
  add_subdirectory(ui)
  add_subdirectory(app/gui)
endif()

if(RIGSCOPE_BUILD_TESTS)
  enable_testing()
  find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
  add_subdirectory(tests)
endif()

if(RIGSCOPE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(RIGSCOPE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests/benchmarks)
endif()

# ---- Install and package ---------------------------------------------------------------------------
# Data files, man pages and desktop integration (packaging/install.cmake; the executables' own install()
# rules are in app/*/CMakeLists.txt), then the Debian packages (packaging/cpack.cmake).
include(packaging/install.cmake)
include(packaging/cpack.cmake)
# ---- end of install and package --------------------------------------------------------------------
