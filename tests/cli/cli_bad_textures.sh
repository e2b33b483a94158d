# Textures from anywhere: truncated, corrupt or non-image files fail with one line naming the
# scene, the field and the file, exit 2, nothing written; odd but valid maps (1x1, non-square,
# non-power-of-two, float heights outside [0, 1]) render with every technique; a camera below
# the surface renders the background with a warning.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
BRICKS=$SRC/assets/textures/bricks_height.png

scene() { # scene NAME HEIGHT_MAP [TECHNIQUE]
    cat >"$1.json" <<JSON
{"camera": {"position": [0.2, 1.0, 1.6], "look_at": [0, 0, 0], "width": 40, "height": 30},
 "material": {"height_map": "$2", "albedo": [0.6, 0.5, 0.4], "depth_scale": 0.1},
 "technique": "${3:-relief}"}
JSON
}

check "truncated PNG, text named .png, empty file: exit 2, one line, nothing written"
head -c 3000 "$BRICKS" >truncated.png
echo "not an image" >text.png
: >empty.png
for f in truncated text empty; do
    scene "bad_$f" "$f.png"
    run "$HFR" render "bad_$f.json" -o "bad_$f.png"
    [ "$RC" -eq 2 ] || fail "$f: exit $RC"
    [ "$(wc -l <"$ERR_FILE")" -eq 1 ] || fail "$f: not one line"
    grep -q "bad_$f.json: material.height_map: .*$f.png" "$ERR_FILE" || fail "$f: message does not name scene, field and file"
    [ ! -e "bad_$f.png" ] || fail "$f: output written"
done

check "a map over the texture limit (32768 a side): exit 2, one line naming it, refused before decoding"
oiiotool --pattern constant:color=0.5 32769x1 1 -d half -o wide.exr
tail -c +2 "$SRC/tests/fuzz/regressions/texture/openexr_wide_header_oom.bin" >header_only.exr
for m in wide header_only; do
    scene "big_$m" "$m.exr"
    run "$HFR" render "big_$m.json" -o "big_$m.png"
    [ "$RC" -eq 2 ] || fail "$m: exit $RC"
    [ "$(wc -l <"$ERR_FILE")" -eq 1 ] && grep -q "$m.exr: image is .*, over hfr's texture limit" "$ERR_FILE" ||
        fail "$m: not one line naming the file and the limit: $(cat "$ERR_FILE")"
    [ ! -e "big_$m.png" ] || fail "$m: output written"
done
oiiotool --pattern constant:color=0.5 32768x1 1 -d half -o widest.exr
scene widest widest.exr
run "$HFR" render widest.json -o widest.png -q
[ "$RC" -eq 0 ] || fail "a 32768x1 map (at the limit): exit $RC"

check "odd but valid maps render with every technique"
oiiotool --pattern constant:color=0.5 1x1 1 -d uint16 -o one.png
oiiotool "$BRICKS" --resize 37x19 -d uint16 -o npot.png
oiiotool "$BRICKS" --resize 64x64 --mulc 3 --subc 1 -d float -o outside.exr
for m in one.png npot.png outside.exr; do
    for t in flat normal parallax parallax-limited steep pom relief exact tessellation; do
        scene odd "$m" "$t"
        run "$HFR" render odd.json -o "odd_${m%.*}_$t.png" -q
        [ "$RC" -eq 0 ] || fail "$m with $t: exit $RC"
    done
done

check "a camera below the surface: the background, exit 0, one warning line"
scene below "$BRICKS"
run "$HFR" render below.json --set 'camera.position=[0.2, -1.0, 1.6]' -o below.png
[ "$RC" -eq 0 ] || fail "exit $RC"
grep -q "warning: .*below the surface" "$ERR_FILE" || fail "no warning"
check "albedo and normal maps holding NaN or Inf: sanitised on load, no NaN in any output pixel"
oiiotool --pattern constant:color=0.5,0.4,0.3,1 16x16 4 -d float --mulc nan,1,1,1 -o nan_albedo.exr
oiiotool --pattern constant:color=0.5,0.5,1,1 16x16 4 -d float --mulc 1,inf,1,1 -o inf_normal.exr
oiiotool nan_albedo.exr --printstats | grep -q "NanCount: 16" ||
    oiiotool nan_albedo.exr --printstats | grep -qE "NanCount: [1-9]" || fail "the NaN fixture has no NaN"
for t in normal pom; do
    scene sick "$BRICKS" "$t"
    run "$HFR" render sick.json --set material.albedo=nan_albedo.exr --set material.normal_map=inf_normal.exr \
        -o "sick_$t.png" --exr "sick_$t.exr" -q
    [ "$RC" -eq 0 ] || fail "$t: exit $RC"
    nans=$(oiiotool "sick_$t.exr" --ch R,G,B,A --printstats | sed -n 's/.*NanCount: //p')
    [ -n "$nans" ] && [ -z "$(tr -d ' 0' <<<"$nans")" ] || fail "$t: NaN counts in R,G,B,A: ${nans:-none read}"
    infs=$(oiiotool "sick_$t.exr" --ch R,G,B,A --printstats | sed -n 's/.*InfCount: //p')
    [ -z "$(tr -d ' 0' <<<"$infs")" ] || fail "$t: Inf counts in R,G,B,A: $infs"
done

echo "cli_bad_textures: all checks passed"
