#!/usr/bin/env bash
# Regenerates the user guide's pictures (resources/screenshots/*.png) with `rigscope --screenshot`, from the
# bundled sample character, under a virtual X server when there is no display. Run after a build.
set -euo pipefail
cd "$(dirname "$0")/.."
rigscope=${RIGSCOPE_GUI:-build/app/gui/rigscope}
out=resources/screenshots
mkdir -p "$out"
run() {
  if [ -n "${DISPLAY:-}" ]; then "$rigscope" "$@"; else xvfb-run -a -s "-screen 0 1600x1000x24" "$rigscope" "$@"; fi
}
sample=resources/sample/rigscope_sample.glb
run "$sample" --screenshot "$out/rest-pose.png"
run "$sample" --clip Walk --time 0.55 --screenshot "$out/walk.png"
run "$sample" --clip Wave --time 1.0 --screenshot "$out/wave.png"
echo "make-screenshots: wrote $(ls "$out"/*.png | wc -l) pictures to $out"
