# --technique tessellation: hfr grid takes it, --verbose and the EXR header report the counts,
# chunking under a small --tess-memory gives the same image as one pass, and a patch beyond the
# cap is a clear one-line error (every shipped scene: cli_tess_scenes.sh).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENES=$SRC/assets/scenes

check "hfr grid takes tessellation"
run "$HFR" grid "$SCENES/default.json" --techniques relief,tessellation --columns 2 --width 48 --height 36 -o grid.png -q
[ "$RC" -eq 0 ] || fail "grid failed"
oiiotool --info grid.png | grep -qE "96 x +36," || fail "grid is not 96x36"

check "--verbose and the EXR header report patches, micro-triangles and bytes"
run "$HFR" render "$SCENES/sine.json" --technique tessellation --tess-pixels 4 --width 64 --height 48 \
    -o v.png --exr v.exr --verbose
[ "$RC" -eq 0 ] || fail "verbose render failed"
expect_stderr_contains "tessellation: " "patches" "micro-triangles" "MiB held at once in 1 chunk(s)"
header=$(oiiotool --info -v v.exr)
for attr in hfr.tess.patches hfr.tess.triangles hfr.tess.bytes; do
    echo "$header" | grep -q "$attr" || fail "EXR header lacks $attr"
done
run "$HFR" render "$SCENES/sine.json" --technique relief --width 16 --height 12 --exr r.exr -q
oiiotool --info -v r.exr | grep -q "hfr.tess" && fail "a relief EXR carries tessellation counts"

check "a 16 MiB cap splits the geometry into chunks; the image is the same as in one pass"
run "$HFR" render "$SCENES/sine.json" --technique tessellation --tess-level 768 --tess-memory 16 \
    --width 64 --height 48 -o chunked.png --exr chunked.exr --verbose
[ "$RC" -eq 0 ] || fail "chunked render failed"
chunks=$(sed -n 's/.*in \([0-9]*\) chunk(s).*/\1/p' "$ERR_FILE")
[ "${chunks:-0}" -gt 1 ] || fail "expected several chunks, got '${chunks}'"
run "$HFR" render "$SCENES/sine.json" --technique tessellation --tess-level 768 --width 64 --height 48 \
    -o whole.png --exr whole.exr -q
[ "$RC" -eq 0 ] || fail "one-pass render failed"
idiff -q -fail 0 chunked.png whole.png >/dev/null || fail "chunked PNG differs from the one-pass PNG"
idiff -q -fail 0 chunked.exr whole.exr >/dev/null || fail "chunked EXR differs from the one-pass EXR"

# A camera 0.06 above the quad looking straight down: one patch (1/32 of the quad) spans more
# than the frame, so at 0.25 px per micro-edge it alone needs more than 16 MiB.
CLOSE=(--set 'camera.position=[0.01,0.06,0.01]' --set 'camera.look_at=[0.01,0,0]' --set 'camera.up=[0,0,-1]')
check "one patch over the cap: a one-line error naming technique.tess_memory, nothing written"
run "$HFR" render "$SCENES/sine.json" --technique tessellation --tess-pixels 0.25 --tess-memory 16 \
    --width 200 --height 150 "${CLOSE[@]}" -o over.png
expect_rc 2
expect_one_line_stderr "technique.tess_memory" "MiB"
expect_no_file over.png

# Issue 17 item 11: --tess-pixels 1e-30 made 2.15 G micro-triangles at 160x120 (178 s, silent).
check "a micro-edge finer than HFR_TESS_MIN_PIXELS (0.25): one warning, dicing as at 0.25"
run "$HFR" render "$SCENES/default.json" --technique tessellation --tess-pixels 1e-30 --width 160 --height 120 \
    -o fine.png --exr fine.exr --verbose
expect_rc 0
[ "$(grep -c "warning: .*technique.tess_pixels 1e-30 is finer .*: using 0.25" "$ERR_FILE")" -eq 1 ] ||
    fail "no single warning about tess_pixels 1e-30"
plan_fine=$(grep '^tessellation plan' "$ERR_FILE") || fail "--verbose printed no tessellation plan"
run "$HFR" render "$SCENES/default.json" --technique tessellation --tess-pixels 0.25 --width 160 --height 120 \
    -o floor.png --exr floor.exr --verbose
expect_rc 0
grep -q "warning" "$ERR_FILE" && fail "tess_pixels 0.25 drew a warning"
[ "$plan_fine" = "$(grep '^tessellation plan' "$ERR_FILE")" ] || fail "1e-30 planned differently from 0.25"
idiff -q -fail 0 fine.exr floor.exr >/dev/null || fail "1e-30 rendered differently from 0.25"
run "$HFR" render "$SCENES/default.json" --technique tessellation --tess-pixels 1e-30 --width 16 --height 12 -q -o q.png
expect_rc 0
expect_stderr_empty

check "--verbose prints the plan before the work: ahead of the first progress line"
run "$HFR" render "$SCENES/default.json" --technique tessellation --tess-pixels 2 --width 64 --height 48 \
    -o plan.png --verbose --progress
expect_rc 0
plan_line=$(grep -n '^tessellation plan (adaptive, 2 px per micro-edge): [0-9]* patches' "$ERR_FILE" | cut -d: -f1)
progress_line=$(grep -n 'render: *[0-9]*%' "$ERR_FILE" | head -1 | cut -d: -f1)
[ -n "$plan_line" ] && [ -n "$progress_line" ] && [ "$plan_line" -lt "$progress_line" ] ||
    fail "the plan is not printed before the work (plan line ${plan_line:-none}, progress ${progress_line:-none})"
pass
