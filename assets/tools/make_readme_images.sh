#!/bin/bash
# Renders the README's technique images into docs/images/ with the project's own commands:
# every technique on the default scene and on the close-up (hfr grid), and the grazing-angle
# scene with parallax, offset limiting and relief side by side.
# Usage: make_readme_images.sh [HFR_BINARY [OUT_DIR]]   (defaults: build/release/host/hfr, docs/images)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
hfr=${1:-$root/build/release/host/hfr}
out=${2:-$root/docs/images}
[ -x "$hfr" ] || { echo "make_readme_images.sh: no hfr binary at $hfr (build first, or pass its path)" >&2; exit 1; }
mkdir -p "$out"
"$hfr" grid "$root/assets/scenes/default.json" --width 320 --height 240 --quiet -o "$out/grid_default.png"
"$hfr" grid "$root/assets/scenes/closeup.json" --width 320 --height 240 --quiet -o "$out/grid_closeup.png"
"$hfr" grid "$root/assets/scenes/grazing.json" --techniques parallax,parallax-limited,relief \
    --columns 3 --width 360 --height 270 --quiet -o "$out/grazing.png"
