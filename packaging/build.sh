#!/usr/bin/env bash
# Installs the dependencies and builds RigScope into ./build (Release). Used by launch.sh and test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRIGSCOPE_WERROR=ON "$@"
cmake --build build --parallel "$(nproc)"
