#!/usr/bin/env bash
# Golden image: the default scene at 320x240 against tests/data/reference/default_320x240.png,
# the EXR's channels and metadata, and a smoke render of the shipped assets/scenes/default.json.
#
# The scene is a frozen copy, tests/data/reference/default_scene.json (assets/scenes/default.json
# as of when the reference was made), with frozen textures next to it (default_albedo_256.png, a
# 256x256 resize of assets/textures/bricks_albedo.png; default_height.png, a copy of
# bricks_height.png), so regenerating or changing the assets does not move the golden image.
#
# To regenerate the reference after an intended change of the renderer's output (and look at it
# before committing it):
#   hfr render tests/data/reference/default_scene.json --width 320 --height 240 \
#       -o tests/data/reference/default_320x240.png
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

REF=$SRC/tests/data/reference
SCENE=$REF/default_scene.json
GOLDEN=$REF/default_320x240.png
[ -f "$SCENE" ] || fail "$SCENE is missing"
[ -f "$GOLDEN" ] || fail "$GOLDEN is missing"

check "render the frozen default scene at 320x240 to PNG + EXR"
run "$HFR" render "$SCENE" --width 320 --height 240 -o "$SCRATCH/default.png" --exr "$SCRATCH/default.exr"
expect_rc 0
expect_stdout_exactly "$SCRATCH/default.png" "$SCRATCH/default.exr"
expect_image_size "$SCRATCH/default.png" 320x240
expect_image_size "$SCRATCH/default.exr" 320x240

check "PNG matches the golden image $GOLDEN"
# Thresholds: a pixel fails when a channel differs by more than 0.02 (about 5 of 255 levels) and
# the image fails when more than 0.5% of its pixels do; differences over 0.01 only warn. They
# absorb last-bit float differences between CPUs, compilers and OpenCL drivers (which can flip an
# 8-bit rounding or move a silhouette pixel), not real changes in shading or geometry.
run idiff -fail 0.02 -failpercent 0.5 -warn 0.01 "$SCRATCH/default.png" "$GOLDEN"
if [ "$RC" -ne 0 ] && [ "$RC" -ne 1 ]; then # 1 is a warning only
    idiff -fail 0.02 -failpercent 0.5 -warn 0.01 -o "$SCRATCH/diff.png" -abs -scale 10 \
        "$SCRATCH/default.png" "$GOLDEN" >/dev/null 2>&1 || true
    fail "render differs from $GOLDEN (idiff exit $RC; diff image x10 in $SCRATCH/diff.png)"
fi
grep -qE '^(PASS|WARNING)' "$OUT_FILE" || fail "idiff did not report PASS or WARNING"

check "EXR has channels R G B A Z uv.U uv.V height.Y fetches.Y"
info=$(oiiotool --info -v "$SCRATCH/default.exr")
channels=" $(printf '%s\n' "$info" | sed -n 's/^ *channel list: *//p' | tr -d ' ' | tr ',' ' ') "
for ch in R G B A Z uv.U uv.V height.Y fetches.Y; do
    [[ $channels == *" $ch "* ]] || fail "EXR has no channel $ch (channels:$channels)"
done
echo "channels:$channels"
printf '%s\n' "$info" | grep -q 'float openexr' || fail "EXR is not float data: $(printf '%s\n' "$info" | head -n 1)"

check "EXR attributes software, hfr.technique, hfr.device, hfr.renderTime, capDate, hfr.commandLine"
# Attribute names as stored in the file header (OIIO shows capDate as DateTime). In the header
# each attribute is "name\0type\0size value", and a string value has no terminator, so a name
# shows up as the end of a NUL-separated field that is followed by its type.
head -c 65536 "$SCRATCH/default.exr" | tr '\0' '\n' >"$SCRATCH/header.txt"
for name in software hfr.technique hfr.device hfr.renderTime capDate hfr.commandLine; do
    awk -v n="$name" 'found { if ($0 ~ /^(string|float|double|int)$/) ok = 1; found = 0 }
                      length($0) >= length(n) && substr($0, length($0) - length(n) + 1) == n { found = 1 }
                      END { exit ok ? 0 : 1 }' "$SCRATCH/header.txt" ||
        fail "EXR header has no attribute $name"
done
attr() { printf '%s\n' "$info" | sed -n "s/^ *$1: *//p" | head -n 1; }
[[ $(attr software) == '"hfr '* ]] || fail "software is '$(attr software)', expected \"hfr <version>\""
[ "$(attr hfr.technique)" = '"normal"' ] || fail "hfr.technique is '$(attr hfr.technique)', expected \"normal\""
[[ $(attr hfr.device) == '"'?*'"' ]] || fail "hfr.device is empty"
[[ $(attr hfr.renderTime) =~ ^[0-9]+(\.[0-9]+)?(e-?[0-9]+)?$ ]] ||
    fail "hfr.renderTime is '$(attr hfr.renderTime)', expected a number of seconds"
[[ $(attr DateTime) =~ ^\"[0-9]{4}:[0-9]{2}:[0-9]{2}\ [0-9]{2}:[0-9]{2}:[0-9]{2}\"$ ]] ||
    fail "capDate (DateTime) is '$(attr DateTime)', expected \"YYYY:MM:DD HH:MM:SS\""
cmdline=$(attr hfr.commandLine)
[[ $cmdline == *render* && $cmdline == *default_scene.json* && $cmdline == *"--width 320 --height 240"* ]] ||
    fail "hfr.commandLine is '$cmdline', expected the render command line"

check "EXR colour matches the PNG (same frame, 8-bit rounding and sRGB encoding aside)"
oiiotool "$SCRATCH/default.exr" --ch R,G,B --tocolorspace sRGB -d uint8 -o "$SCRATCH/exr_rgb.png" ||
    fail "oiiotool could not convert the EXR"
run idiff -fail 0.02 -failpercent 0.5 "$SCRATCH/exr_rgb.png" "$SCRATCH/default.png"
[ "$RC" -eq 0 ] || [ "$RC" -eq 1 ] || fail "EXR RGB and PNG disagree"
check "the shipped scene $(shipped_scene) renders (64x48 smoke test)"
run "$HFR" render "$(shipped_scene)" --width 64 --height 48 -o "$SCRATCH/shipped.png" --exr "$SCRATCH/shipped.exr"
expect_rc 0
expect_stdout_exactly "$SCRATCH/shipped.png" "$SCRATCH/shipped.exr"
expect_image_size "$SCRATCH/shipped.png" 64x48
pass
