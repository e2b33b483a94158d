#!/bin/bash
# Regenerates the shipped textures from `hfr gen`, so they never drift from the pattern code:
#   assets/textures/<pattern>_{height.png,height.exr,albedo.png,normal.png}   all patterns, 512^2
#   assets/textures/1024/bricks_*                                            the default scene's, 1024^2
#   assets/textures/1024/ledges_*                                            the deep scene's, 1024^2
# Every map uses the default parameters and seed (docs/gen.md); normal maps use the default
# normal_scale 0.05, which matches the shipped scenes (depth_scale * uv_tiling / size); the deep
# scene's (assets/scenes/deep.json: depth_scale 0.2, uv_tiling 1, size 2) is 0.1.
# Usage: regenerate_assets.sh [HFR_BINARY [OUT_ROOT]]   (defaults: build/host/hfr, assets/)
# tests/cli/gen_assets.sh runs this into a scratch folder and compares with the committed files.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
hfr=${1:-$root/build/host/hfr}
out=${2:-$root/assets}
[ -x "$hfr" ] || { echo "regenerate_assets.sh: no hfr binary at $hfr (build first, or pass its path)" >&2; exit 1; }
mkdir -p "$out/textures/1024"
"$hfr" gen all --size 512 -o "$out/textures"
"$hfr" gen bricks --size 1024 -o "$out/textures/1024"
"$hfr" gen ledges --size 1024 --set normal_scale=0.1 -o "$out/textures/1024"
