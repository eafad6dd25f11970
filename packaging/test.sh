#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (core, CLI and GUI tests; GUI tests under xvfb-run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/build.sh
# The Khronos glTF-Validator checks what the exporters write (npm, pinned by packaging/gltf-validator).
if ( cd packaging/gltf-validator && npm ci --no-audit --no-fund --loglevel=error ); then
  export RIGSCOPE_GLTF_VALIDATOR="$PWD/packaging/gltf-validator/validate.mjs"
else
  echo "test.sh: could not install gltf-validator from npm; validator checks will fail" >&2
fi
cd build
ctest --output-on-failure --timeout 900 -j "$(nproc)"
