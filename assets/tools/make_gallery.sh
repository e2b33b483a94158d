#!/bin/bash
# Renders the gallery in docs/gallery/: one 256x192 thumbnail per pattern, from the pattern's
# scene in assets/scenes/ with the project's own renderer (`hfr render`), plus a 3x3 montage
# (gallery.png, via oiiotool when it is installed).
# Usage: make_gallery.sh [HFR_BINARY [OUT_DIR]]   (defaults: build/host/hfr, docs/gallery)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
hfr=${1:-$root/build/host/hfr}
out=${2:-$root/docs/gallery}
[ -x "$hfr" ] || { echo "make_gallery.sh: no hfr binary at $hfr (build first, or pass its path)" >&2; exit 1; }
patterns="bricks tiles cobbles sine noise spikes terraces rings flat"
mkdir -p "$out"
thumbs=()
for p in $patterns; do
    "$hfr" render "$root/assets/scenes/$p.json" --width 256 --height 192 --quiet -o "$out/$p.png"
    thumbs+=("$out/$p.png")
done
if command -v oiiotool >/dev/null; then
    oiiotool "${thumbs[@]}" --mosaic:pad=4 3x3 -d uint8 -o "$out/gallery.png"
    echo "$out/gallery.png"
fi
