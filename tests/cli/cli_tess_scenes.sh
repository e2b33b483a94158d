# --technique tessellation renders every shipped scene, uniform and adaptive (the rest of the
# technique's command-line checks are in cli_tess.sh).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENES=$SRC/assets/scenes
check "every shipped scene renders with tessellation (uniform and adaptive)"
for scene in "$SCENES"/*.json; do
    name=$(basename "$scene" .json)
    run "$HFR" render "$scene" --technique tessellation --width 48 --height 36 -o "$name.png" -q
    [ "$RC" -eq 0 ] || fail "$name: tessellation render failed"
    expect_image_size "$name.png" 48x36
done
run "$HFR" render "$SCENES/grazing.json" --technique tessellation --tess-pixels 2 --width 48 --height 36 \
    -o grazing_adaptive.png -q
[ "$RC" -eq 0 ] || fail "adaptive render failed"

pass
