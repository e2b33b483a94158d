#!/usr/bin/env bash
# The previews' exposure and tone curve (issue 20 item 5): output.exposure and output.tonemap,
# --exposure and --tonemap. clip at 0 stops is the preview as before, byte for byte; reinhard
# and aces take a point light of intensity 6 off white; -1 stop darkens; the EXR stays linear;
# bad values are one line naming the field, exit 2, nothing written. The curves' formulas are
# checked in tests/host/test_tone_map.c.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SCENE=$(default_scene)
SIZE=(--width 96 --height 72)
BRIGHT='light={"type": "point", "position": [0.3, 0.6, 0.4], "intensity": 6, "ambient": 0.12}'

# stats PNG: "<pixels with a channel at 255> <sum of all codes>", from a binary PPM copy.
stats()
{
    oiiotool "$1" -d uint8 -o "$SCRATCH/stats.ppm" || fail "oiiotool cannot read $1"
    python3 - "$SCRATCH/stats.ppm" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
fields, pos = [], 0
while len(fields) < 4:  # P6, width, height, maxval, then one whitespace byte
    while data[pos:pos + 1].isspace():
        pos += 1
    start = pos
    while not data[pos:pos + 1].isspace():
        pos += 1
    fields.append(data[start:pos])
px = data[pos + 1:]
sat = sum(1 for i in range(0, len(px), 3) if 255 in px[i:i + 3])
print(sat, sum(px))
PY
}

render() # render NAME ARGS...: NAME.png of the bright scene
{
    local name=$1
    shift
    run "$HFR" render "$SCENE" "${SIZE[@]}" --set "$BRIGHT" -q -o "$SCRATCH/$name.png" "$@"
    expect_rc 0
    expect_file "$SCRATCH/$name.png"
}

check "clip at 0 stops, given or not, is the same file byte for byte"
render default
render clip --tonemap clip --exposure 0
cmp "$SCRATCH/default.png" "$SCRATCH/clip.png" || fail "--tonemap clip --exposure 0 changed the PNG"
render clip_scene --set output.tonemap='"clip"' --set output.exposure=0
cmp "$SCRATCH/default.png" "$SCRATCH/clip_scene.png" || fail "output.tonemap clip changed the PNG"

read -r sat_clip sum_clip < <(stats "$SCRATCH/default.png")
note "clip: $sat_clip pixels saturated, code sum $sum_clip"
[ "$sat_clip" -gt 0 ] || fail "the bright scene saturates no pixel under clip: the test shows nothing"

for curve in reinhard aces; do
    check "$curve saturates fewer pixels than clip"
    render "$curve" --tonemap "$curve"
    read -r sat sum < <(stats "$SCRATCH/$curve.png")
    note "$curve: $sat pixels saturated, code sum $sum"
    [ "$sat" -lt "$sat_clip" ] || fail "$curve: $sat saturated pixels, clip $sat_clip"
    cmp -s "$SCRATCH/default.png" "$SCRATCH/$curve.png" && fail "$curve gave clip's PNG"
done

check "-1 stop darkens every curve's preview; +1 brightens"
cp "$SCRATCH/default.png" "$SCRATCH/clip.png"
for curve in clip reinhard aces; do
    render "dark_$curve" --tonemap "$curve" --exposure -1
    render "light_$curve" --tonemap "$curve" --exposure 1
    read -r _ dark < <(stats "$SCRATCH/dark_$curve.png")
    read -r _ base < <(stats "$SCRATCH/$curve.png")
    read -r _ light < <(stats "$SCRATCH/light_$curve.png")
    note "$curve: code sums -1 stop $dark, 0 $base, +1 $light"
    [ "$dark" -lt "$base" ] && [ "$base" -lt "$light" ] || fail "$curve: exposure does not order the sums"
done

check "grid takes --tonemap: its cells are tone mapped"
run "$HFR" grid "$SCENE" "${SIZE[@]}" --set "$BRIGHT" --techniques normal -q -o "$SCRATCH/grid_clip.png"
expect_rc 0
run "$HFR" grid "$SCENE" "${SIZE[@]}" --set "$BRIGHT" --techniques normal -q --tonemap reinhard \
    -o "$SCRATCH/grid_reinhard.png"
expect_rc 0
read -r gsat_clip _ < <(stats "$SCRATCH/grid_clip.png")
read -r gsat _ < <(stats "$SCRATCH/grid_reinhard.png")
note "grid: clip $gsat_clip saturated, reinhard $gsat (the white label saturates in both)"
[ "$gsat" -lt "$gsat_clip" ] || fail "grid --tonemap reinhard: $gsat saturated pixels, clip $gsat_clip"

check "the EXR stays linear: the same colour whatever the preview's settings"
run "$HFR" render "$SCENE" "${SIZE[@]}" --set "$BRIGHT" -q -o "$SCRATCH/plain.exr"
expect_rc 0
run "$HFR" render "$SCENE" "${SIZE[@]}" --set "$BRIGHT" -q --tonemap aces --exposure -3 \
    -o "$SCRATCH/aces.exr"
expect_rc 0
run idiff -fail 0 -failpercent 0 "$SCRATCH/plain.exr" "$SCRATCH/aces.exr"
expect_rc 0
oiiotool "$SCRATCH/plain.exr" --ch R,G,B --printstats | grep -E "Stats Max: *[1-9][0-9]*\.[0-9]* " -q ||
    fail "the EXR's colour never exceeds 1: it was clipped ($(oiiotool "$SCRATCH/plain.exr" --ch R,G,B --printstats | grep 'Stats Max'))"

# bad NAME EXPECTED ARGS...: one line naming the field, exit 2, no PNG, EXR or temp file.
bad()
{
    local expected=$1
    shift
    check "refused: $*"
    run "$HFR" render "$SCENE" "${SIZE[@]}" -o "$SCRATCH/bad.png" --exr "$SCRATCH/bad.exr" "$@"
    expect_rc 2
    expect_one_line_stderr "$SCENE" "$expected"
    expect_no_file "$SCRATCH/bad.png"
    expect_no_file "$SCRATCH/bad.exr"
    expect_no_temps "$SCRATCH"
}
bad 'output.tonemap: must be "clip", "reinhard" or "aces", got "foo"' --tonemap foo
bad 'output.tonemap: expected a string, got a number' --set output.tonemap=1
bad 'output.exposure: must be in [-32, 32], got 33' --exposure 33
bad 'output.exposure: must be in [-32, 32], got -1000000000' --set output.exposure=-1e9
bad 'output.exposure: expected a number, got a string' --exposure bright
bad 'output.exposure: expected a number, got a string' --set 'output.exposure="1"'

check "refused in the scene file too, naming it"
sed 's|"technique": "normal",|"technique": "normal", "output": {"tonemap": "filmic"},|' "$SCENE" >"$SCRATCH/bad_scene.json"
cp "$SRC"/tests/data/reference/default_*.png "$SCRATCH/"
run "$HFR" render "$SCRATCH/bad_scene.json" "${SIZE[@]}" -o "$SCRATCH/bad.png"
expect_rc 2
expect_one_line_stderr "$SCRATCH/bad_scene.json" 'output.tonemap: must be "clip", "reinhard" or "aces", got "filmic"'
expect_no_file "$SCRATCH/bad.png"

pass
