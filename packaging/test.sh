#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (core, CLI and GUI tests; GUI tests under xvfb-run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/build.sh
# In CI (CI=true) the independent checks are not optional: a failed install stops the run here, and a
# cross-check or validator check that cannot run fails (tests/crosscheck/common.mjs, RIGSCOPE_VALIDATE_GLTF).
in_ci() { [ "${CI:-}" = true ]; }
# The Khronos glTF-Validator checks what the exporters write (npm, pinned by packaging/gltf-validator).
if ( cd packaging/gltf-validator && npm ci --no-audit --no-fund --loglevel=error ); then
  export RIGSCOPE_GLTF_VALIDATOR="$PWD/packaging/gltf-validator/validate.mjs"
elif in_ci; then
  echo "test.sh: could not install gltf-validator from npm (CI=true: failing)" >&2
  exit 1
else
  echo "test.sh: could not install gltf-validator from npm; validator checks will be skipped" >&2
fi
# three.js for the cross-checks in tests/crosscheck (pinned by its package-lock.json); without it they are skipped.
if ! ( cd tests/crosscheck && npm ci --no-audit --no-fund --loglevel=error ); then
  if in_ci; then
    echo "test.sh: could not install three.js from npm (CI=true: failing)" >&2
    exit 1
  fi
  echo "test.sh: could not install three.js from npm; the three.js cross-checks will be skipped" >&2
fi
cd build
ctest --output-on-failure --timeout 900 -j "$(nproc)"
