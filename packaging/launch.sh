#!/usr/bin/env bash
# Sets up, builds and launches RigScope on its bundled sample character (or on the files given).
# Without a display (a bare server or a container) it runs inside a virtual X server, so the command
# still works; on a desktop it opens a window.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/build.sh
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/app/gui/rigscope "$@"
else
  echo "rigscope: no display found; running under xvfb-run (set DISPLAY to see the window)" >&2
  exec xvfb-run -a -s "-screen 0 1600x1000x24" ./build/app/gui/rigscope "$@"
fi
