#!/usr/bin/env bash
# Renders the committed PNG icons from the hand-drawn SVG. Run after editing the SVG; the build only
# installs the committed files, so building RigScope needs no rasteriser.
# Needs rsvg-convert (Debian package librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")/../resources/linux/icons"
for size in 16 24 32 48 64 128 256; do
  rsvg-convert --width "$size" --height "$size" --output "org.rigscope.RigScope-$size.png" org.rigscope.RigScope.svg
done
