# Tessellation's default dicing is adaptive (tess_pixels 1), a scene naming tess_level alone
# gets uniform dicing at that level, and hfr grid's default is every technique, tessellation
# included (issue 19).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(shipped_scene)
TINY=(--width 32 --height 24)

check "the default is tess_pixels 1; --tess-level alone is uniform dicing"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique tessellation --verbose -o a.png
expect_rc 0
expect_stderr_contains "tess_level=64 tess_pixels=1 "
run "$HFR" render "$SCENE" "${TINY[@]}" --technique tessellation --tess-level 8 --verbose -o b.png
expect_rc 0
expect_stderr_contains "tess_level=8 tess_pixels=0 "

check "grid: every technique by default, tessellation included (9 cells in 4 columns: 3 rows)"
run "$HFR" grid "$SCENE" "${TINY[@]}" -o grid.png
expect_rc 0
expect_image_size grid.png 128x72
pass
