# hfr compare: bad input fails before any work (one line, exit 2, nothing created); a small
# sweep writes one row per configuration to both files; a rerun skips them all; --images.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
SMALL=(--width 64 --height 48)

check "bad input: one-line errors, exit status 2, no results folder"
expect_input_error()
{
    local what=$1
    shift
    run "$HFR" compare "$@"
    expect_rc 2
    expect_one_line_stderr "$what"
    expect_stdout_empty
    expect_no_file out
}
expect_input_error "--angles 0: an elevation in degrees in (0, 90]" "$SCENE" --angles 0 -o out
expect_input_error "--angles 95" "$SCENE" --angles 30,95 -o out
expect_input_error "--steps 8,,16: empty item" "$SCENE" --steps 8,,16 -o out
expect_input_error "--steps 64:8" "$SCENE" --steps 64:8 -o out
expect_input_error "--refine secant:99" "$SCENE" --refine secant:99 -o out
expect_input_error 'unknown technique "bogus"' "$SCENE" --techniques pom,bogus -o out
expect_input_error "--maps no_such_pattern: unknown map" "$SCENE" --maps sine,no_such_pattern -o out
expect_input_error "-o RESULTS_DIR is required" "$SCENE"
expect_input_error "no_such_scene.json" no_such_scene.json -o out
expect_input_error "camera.fov_y" "$SCENE" --set camera.fov_y=500 -o out
touch plain_file
expect_input_error "not a folder" "$SCENE" -o plain_file
expect_input_error "cannot create the results folder" "$SCENE" -o plain_file/out
mkdir other
printf 'config,something_else\n' >other/results.csv
run "$HFR" compare "$SCENE" "${SMALL[@]}" -o other
expect_rc 2
expect_one_line_stderr "columns differ"
[ "$(cat other/results.csv)" = "config,something_else" ] || fail "a foreign results.csv was changed"

check "a sweep: one row per configuration in both files, paths on stdout"
run "$HFR" compare "$SCENE" "${SMALL[@]}" --techniques parallax,pom,exact --steps 8,4:16 \
    --angles 35 -o out
expect_rc 0
expect_stdout_exactly out/results.csv out/results.jsonl
expect_stderr_contains "[1/4]" "[4/4]" "|35|pom|4:16|secant:1||64x48: rms"
[ "$(wc -l <out/results.csv)" -eq 5 ] || fail "expected a header and 4 rows: $(cat out/results.csv)"
[ "$(wc -l <out/results.jsonl)" -eq 4 ] || fail "expected 4 JSONL rows"
head -n 1 out/results.csv | grep -q '^config,scene,map,angle_deg,technique,steps,refine,width,height,texels_u,texels_v,ref_pixels,rms_uv_texels,' ||
    fail "unexpected header: $(head -n 1 out/results.csv)"
head -n 1 out/results.csv | grep -q ',kernel_ms,device,tess,triangles,device_mb,frame_ms$' ||
    fail "schema 2 columns missing: $(head -n 1 out/results.csv)"
grep -qF "$SCENE|default_height.png|35|parallax||||64x48,$SCENE,default_height.png,35,parallax,,,64,48,512,512," out/results.csv ||
    fail "parallax row missing"
# the exact row is the reference against itself: every error column is 0
exact_row=$(grep -F '|exact||||' out/results.csv)
[ "$(echo "$exact_row" | cut -d, -f13-21)" = "0,0,0,0,0,0,0,0,0" ] || fail "exact row has errors: $exact_row"
grep -q '"technique":"pom","steps":"4:16","refine":"secant:1"' out/results.jsonl || fail "JSONL row missing"
expect_no_file out/images

check "a rerun skips every configuration and leaves the files as they were"
cp out/results.csv before.csv
cp out/results.jsonl before.jsonl
run "$HFR" compare "$SCENE" "${SMALL[@]}" --techniques parallax,pom,exact --steps 8,4:16 \
    --angles 35 -o out
expect_rc 0
expect_stdout_exactly out/results.csv out/results.jsonl
expect_stderr_contains "[4/4]" "in the results, skipped"
cmp -s before.csv out/results.csv || fail "results.csv changed on a rerun"
cmp -s before.jsonl out/results.jsonl || fail "results.jsonl changed on a rerun"

check "--images with a shipped pattern: render, error EXR and PNG (with legend), layer mask"
run "$HFR" compare "$SCENE" "${SMALL[@]}" --techniques steep --steps 8 --maps sine --angles 40 \
    --images --quiet -o img
expect_rc 0
expect_stderr_empty
expect_stdout_exactly img/results.csv img/results.jsonl img/images
# the name: the scene file's stem, the map, technique, refinement, steps, angle and size, then a
# 12-digit hash, since the scene's folder is dropped (docs/compare.md)
stem=$(basename "$SCENE" .json)
readable="$stem-sine-steep-none-s8-a40-64x48"
names=(img/images/"$readable"-????????????_render.png)
[ "${#names[@]}" -eq 1 ] && [ -f "${names[0]}" ] || fail "no image named ${readable}-HASH_render.png: $(ls img/images)"
slug=${names[0]#img/images/}
slug=${slug%_render.png}
for f in render.png error.exr error.png layer.png; do expect_file "img/images/${slug}_$f"; done
expect_image_size "img/images/${slug}_render.png" 64x48
expect_image_size "img/images/${slug}_layer.png" 64x48
legend=$(image_size "img/images/${slug}_error.png")
[ "${legend%x*}" -gt 64 ] && [ "${legend#*x}" -eq 48 ] || fail "error.png has no legend strip: $legend"
oiiotool --info -v "img/images/${slug}_error.exr" | grep -q "error.Y" || fail "no error.Y channel"
grep -qF '|sine|40|steep|8|none||64x48,' img/results.csv || fail "sine row missing"
texels=$(oiiotool --info "$SRC/assets/textures/sine_height.png" | sed -n 's/^.*: *\([0-9]*\) x *\([0-9]*\),.*$/\1,\2/p')
grep -qF ",sine,40,steep,8,none,64,48,$texels," img/results.csv || fail "the row does not carry the map's texels ($texels)"
expect_no_temps img/images

check "progress lines name the scene relative to the working folder, not by its absolute path"
mkdir -p rel/scenes
cp "$SCENE" rel/scenes/s.json
cp "$(dirname "$SCENE")"/*.png rel/scenes/ 2>/dev/null || true
run bash -c 'cd rel && exec "$0" compare "$PWD/scenes/s.json" --width 16 --height 12 --techniques pom --steps 4 --angles 30 -o out' "$HFR"
expect_rc 0
expect_stderr_contains "compare: [1/1] scenes/s.json|"
if grep -qF "$SCRATCH" "$ERR_FILE"; then fail "a progress line holds the absolute path: $(cat "$ERR_FILE")"; fi
grep -qF "$SCRATCH/rel/scenes/s.json|" rel/out/results.csv || fail "the results lost the scene path as given"

pass
