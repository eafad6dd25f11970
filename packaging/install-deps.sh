#!/usr/bin/env bash
# Installs everything RigScope needs to build, run and test, from Debian 12 packages only.
# Safe to run again: apt-get skips what is already there.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build git ca-certificates \
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-charts-dev libgl-dev libglx-mesa0 libgl1-mesa-dri \
  libtinygltf-dev libglm-dev nlohmann-json3-dev libstb-dev \
  libbenchmark-dev \
  clang-14 libfuzzer-14-dev \
  xvfb xauth \
  dpkg-dev file lintian appstream desktop-file-utils
# Node.js runs the Khronos glTF-Validator in the tests. Only install Debian's when no node is present,
# so a machine with its own Node.js (and bundled npm) keeps it.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
fi
