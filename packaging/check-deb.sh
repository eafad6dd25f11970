#!/usr/bin/env bash
# Builds RigScope's Debian packages (rigscope and rigscope-cli) with CPack, checks them with lintian
# (fails on errors, prints warnings) and validates the desktop entry and AppStream metainfo, installs them
# with apt-get from a clean temporary folder, runs both programs from the installed files, then purges
# them. Also installs the build into a throw-away prefix with a space in its name and runs the CLI there,
# to check that an installation works from any prefix.
#
# Run as root (or with sudo) from anywhere in a clone on Debian 12. Build folder: build-deb/, configured
# here. RIGSCOPE_DEB_BUILD_DIR=DIR packages DIR instead; when DIR is already configured (a Release build
# with the GUI, e.g. build/ after packaging/test.sh), its options are kept and only what is out of date is
# built. Exit code 0 only when every step passed.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=${RIGSCOPE_DEB_BUILD_DIR:-$ROOT/build-deb}
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
step() { printf '\n== check-deb: %s\n' "$*"; }

for tool in cmake cpack lintian appstreamcli desktop-file-validate dpkg-shlibdeps; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    step "installing dependencies ($tool missing)"
    bash packaging/install-deps.sh
    break
  fi
done

if [ -n "${RIGSCOPE_DEB_BUILD_DIR:-}" ] && [ -f "$BUILD/CMakeCache.txt" ]; then
  # A Release build with the GUI that is already configured (packaging/test.sh's build/ in .ci/run) is
  # packaged as it is: configuring it again with other options would rebuild everything.
  step "reusing the configured build in $BUILD"
  grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' "$BUILD/CMakeCache.txt" &&
    grep -qx 'RIGSCOPE_BUILD_GUI:BOOL=ON' "$BUILD/CMakeCache.txt" ||
    { echo "check-deb: $BUILD is not a Release build with the GUI" >&2; exit 1; }
else
  step "build (GUI on, tests off) in $BUILD"
  launcher=()
  if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DRIGSCOPE_WERROR=ON -DRIGSCOPE_BUILD_GUI=ON \
    -DRIGSCOPE_BUILD_TESTS=OFF -DRIGSCOPE_BUILD_BENCHMARKS=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$BUILD" --parallel "$(nproc)"

step "cpack -G DEB"
rm -f "$BUILD"/rigscope*.deb
(cd "$BUILD" && cpack -G DEB >/dev/null)
debs=("$BUILD"/rigscope_*.deb "$BUILD"/rigscope-cli_*.deb)
ls -l "${debs[@]}"

step "lintian (errors fail, warnings are listed)"
lintian --fail-on error --tag-display-limit 0 "${debs[@]}"

WORK=$(mktemp -d)
PREFIX="$WORK/any prefix"
cleanup() {
  $SUDO apt-get purge -y -qq rigscope rigscope-cli >/dev/null 2>&1 || true
  rm -rf "$WORK"
}
trap cleanup EXIT
chmod 755 "$WORK" # apt's _apt user reads the .debs from here

step "desktop entry and AppStream metainfo, from the package"
dpkg-deb -x "$BUILD"/rigscope_*.deb "$WORK/contents"
desktop-file-validate "$WORK"/contents/usr/share/applications/org.rigscope.RigScope.desktop
appstreamcli validate --no-net "$WORK"/contents/usr/share/metainfo/org.rigscope.RigScope.metainfo.xml

step "apt-get install from a clean folder"
mkdir "$WORK/clean"
cp "${debs[@]}" "$WORK/clean/"
(cd "$WORK/clean" && $SUDO apt-get install -y -qq ./rigscope_*.deb ./rigscope-cli_*.deb)

step "smoke test of the installed programs"
(
  cd "$WORK/clean"
  rigscope-cli --version
  rigscope-cli info --sample
  rigscope-cli info --json /usr/share/rigscope/rigscope_sample.glb >/dev/null
  rigscope-cli bounds --sample --json >/dev/null
  rigscope --help >/dev/null
  rigscope --version
  for page in rigscope rigscope-cli; do test -f "/usr/share/man/man1/$page.1.gz"; done
  for size in 16 24 32 48 64 128 256; do
    test -f "/usr/share/icons/hicolor/${size}x${size}/apps/org.rigscope.RigScope.png"
  done
  test -f /usr/share/mime/packages/rigscope.xml
)

step "apt-get purge"
$SUDO apt-get purge -y -qq rigscope rigscope-cli
if command -v rigscope-cli >/dev/null 2>&1 || [ -e /usr/share/rigscope ]; then
  echo "check-deb: files left after purge" >&2
  exit 1
fi

step "cmake --install into a prefix with a space: '$PREFIX'"
cmake --install "$BUILD" --prefix "$PREFIX" >/dev/null
"$PREFIX/bin/rigscope-cli" info --sample | grep -qxF "$PREFIX/share/rigscope/rigscope_sample.glb"
"$PREFIX/bin/rigscope" --version >/dev/null

step "all checks passed"
