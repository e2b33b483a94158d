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

check "one patch over the cap: a one-line error naming technique.tess_memory, nothing written"
run "$HFR" render "$SCENES/sine.json" --technique tessellation --tess-pixels 0.001 --tess-memory 16 \
    --width 64 --height 48 -o over.png
expect_rc 2
expect_one_line_stderr "technique.tess_memory" "MiB"
expect_no_file over.png
pass
