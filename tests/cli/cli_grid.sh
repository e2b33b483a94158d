# hfr grid: one labelled cell per technique, each the same pixels as a plain render of that
# technique outside its label; bad options are one-line errors.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$SRC/assets/scenes/default.json

check "a 3-technique grid in 2 columns is 2 x 2 cells of 64x48"
run "$HFR" grid "$SCENE" --techniques flat,pom,relief --columns 2 --width 64 --height 48 -o grid.png
[ "$RC" -eq 0 ] || fail "grid failed"
[ "$(cat "$OUT_FILE")" = "$SCRATCH/grid.png" ] || [ "$(cat "$OUT_FILE")" = "grid.png" ] || fail "stdout is not the path"
oiiotool --info grid.png | grep -qE "128 x +96," || fail "grid is not 128x96: $(oiiotool --info grid.png)"

check "the pom cell equals a pom render below its label"
run "$HFR" render "$SCENE" --technique pom --width 64 --height 48 -o pom.png -q
[ "$RC" -eq 0 ] || fail "render failed"
oiiotool grid.png --cut 64x28+64+20 -o cell_lower.png
oiiotool pom.png --cut 64x28+0+20 -o pom_lower.png
idiff -q -fail 0 cell_lower.png pom_lower.png >/dev/null || fail "pom cell differs from the pom render"
check "the label changes the top of the cell"
oiiotool grid.png --cut 64x12+64+0 -o cell_top.png
oiiotool pom.png --cut 64x12+0+0 -o pom_top.png
if idiff -q -fail 0 cell_top.png pom_top.png >/dev/null 2>&1; then fail "no label drawn"; fi

check "bad technique and bad options"
run "$HFR" grid "$SCENE" --techniques pom,bogus --width 32 --height 24 -o bad.png
[ "$RC" -eq 2 ] || fail "exit $RC for a bad technique"
grep -q 'unknown technique "bogus"' "$ERR_FILE" || fail "message does not name the technique"
[ ! -e bad.png ] || fail "bad.png written"
run "$HFR" grid "$SCENE" --columns 0 -o bad.png
[ "$RC" -eq 2 ] || fail "exit $RC for --columns 0"
run "$HFR" grid "$SCENE"
[ "$RC" -eq 2 ] && grep -q "\-o grid.png is required" "$ERR_FILE" || fail "missing -o not reported"
echo "cli_grid: all checks passed"
