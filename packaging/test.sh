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
# three.js for the cross-checks in tests/crosscheck (pinned by its package-lock.json); without it they are skipped.
( cd tests/crosscheck && npm ci --no-audit --no-fund --loglevel=error ) \
  || echo "test.sh: could not install three.js from npm; the three.js cross-checks will be skipped" >&2
cd build
ctest --output-on-failure --timeout 900 -j "$(nproc)"
