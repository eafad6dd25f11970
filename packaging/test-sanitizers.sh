#!/usr/bin/env bash
# The whole test suite again, as a Debug build (asserts live) with AddressSanitizer and
# UndefinedBehaviorSanitizer (-DRIGSCOPE_SANITIZE=ON), in build-sanitize/. Any sanitizer report fails the
# test that triggered it (UB is fatal: -fno-sanitize-recover; ASan aborts). Run after packaging/test.sh
# (which installs the dependencies and the npm tools), e.g. from .ci/run:
#
#   bash packaging/test.sh && bash packaging/test-sanitizers.sh
#
# The GUI and its tests are built too; the GUI tests run under xvfb-run exactly as in test.sh (CTest starts
# them through it: rigscope_add_test in tests/CMakeLists.txt), on Mesa's software OpenGL, which is not
# instrumented and renders at its usual speed. RIGSCOPE_SANITIZE_GUI=OFF leaves the GUI out (a quicker local
# run). Extra arguments go to cmake's configure step (e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DRIGSCOPE_SANITIZE=ON -DRIGSCOPE_WERROR=ON \
  -DRIGSCOPE_BUILD_BENCHMARKS=OFF -DRIGSCOPE_BUILD_GUI="${RIGSCOPE_SANITIZE_GUI:-ON}" "$@"
cmake --build "$build" --parallel "$(nproc)"

if [ -d packaging/gltf-validator/node_modules ]; then
  export RIGSCOPE_GLTF_VALIDATOR="$PWD/packaging/gltf-validator/validate.mjs"
fi
# Leaks are checked too; Mesa's software OpenGL and fontconfig keep caches for the life of the process,
# which LeakSanitizer would report from the GUI tests: packaging/sanitizers/lsan.supp names them (and
# tests/support/keep_libraries_loaded.cpp keeps Mesa's driver loaded until then, so that they can be named).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:check_initialization_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/packaging/sanitizers/lsan.supp:print_suppressions=0}"
cd "$build"
ctest --output-on-failure --timeout 1800 -j "$(nproc)"
