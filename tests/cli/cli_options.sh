#!/usr/bin/env bash
# The command line every command shares (issue 19): --help for each command names every option
# its parser accepts; hfr help CMD; --opt=value is --opt value; bundled flags and --; outputs
# by extension with their folders made; --device by type; --version.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SCENE=$(default_scene)
SMALL=(--width 48 --height 36 -q)
COMMANDS=(render grid compare report gen bench devices)

# That each help names every option its parser accepts, with its default, and that the parser
# takes each in both value forms, is test_cli_options (the host tier walks the tables): here each
# process costs a second of library loading.
check "every command's --help exits 0 and hfr help CMD is the same text"
for c in "${COMMANDS[@]}"; do
    run "$HFR" "$c" --help
    expect_rc 0
    expect_stderr_empty
    cp "$OUT_FILE" "help_$c.txt"
    grep -q "^usage: hfr $c" "help_$c.txt" || fail "hfr $c --help: no usage line"
    grep -q "^exit status:" "help_$c.txt" || fail "hfr $c --help: no exit statuses"
    run "$HFR" help "$c"
    expect_rc 0
    cmp -s "$OUT_FILE" "help_$c.txt" || fail "hfr help $c differs from hfr $c --help"
done
run "$HFR" help nosuch
expect_rc 2
expect_one_line_stderr "nosuch"

check "--opt=value and --opt value give the same image bytes; -qv bundles; -- ends the options"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o base.png
expect_rc 0
run "$HFR" render "$SCENE" --width 48 --height 36 --steps 8:16 -o a.png -q
expect_rc 0
run "$HFR" render "$SCENE" --width=48 --height=36 --steps=8:16 --output=b.png -qv
expect_rc 0
expect_stderr_empty # -v under -q says nothing
cmp a.png b.png || fail "--opt=value gave other bytes than --opt value"
cp "$SCENE" ./-scene.json
cp -r "$(dirname "$SCENE")"/* . 2>/dev/null || true
run "$HFR" render "${SMALL[@]}" -o c.png -- -scene.json
expect_rc 0
expect_file c.png

check "names are spelt in full; a flag takes no value; messages stay one line"
run "$HFR" render "$SCENE" --wid 48 -o x.png
expect_rc 2
expect_one_line_stderr "unknown option --wid"
run "$HFR" render "$SCENE" --quiet=1 -o x.png
expect_rc 2
expect_one_line_stderr "--quiet takes no value"
run "$HFR" gen flat -o
expect_rc 2
expect_one_line_stderr "gen: -o needs a value"
expect_no_file x.png

check "-o by extension: .exr is the AOV EXR, .jpg, .tif, 16-bit .png and .tif; folders made"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/exr/x.exr
expect_rc 0
expect_stdout_exactly "out/exr/x.exr"
oiiotool --info -v out/exr/x.exr | grep -q "height.Y" || fail "-o x.exr lacks the AOVs"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/jpg/x.jpg
expect_rc 0
oiiotool --info out/jpg/x.jpg | grep -qE "48 x +36, 3 channel, uint8 jpeg" || fail "x.jpg: $(oiiotool --info out/jpg/x.jpg)"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/x.tif
expect_rc 0
oiiotool --info out/x.tif | grep -qE "uint8 tiff" || fail "x.tif: $(oiiotool --info out/x.tif)"
oiiotool out/x.tif base.png --diff >/dev/null || fail "the TIFF's pixels differ from the PNG's"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/x16.png --bits 16
expect_rc 0
oiiotool --info out/x16.png | grep -q "uint16 png" || fail "--bits 16: $(oiiotool --info out/x16.png)"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/x16.tif --bits=16
expect_rc 0
oiiotool --info out/x16.tif | grep -q "uint16 tiff" || fail "--bits 16 tif: $(oiiotool --info out/x16.tif)"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/bad.jpg --bits 16
expect_rc 2
expect_one_line_stderr "--bits 16"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o out/y.exr --exr out/z.exr
expect_rc 2
expect_one_line_stderr "both name an EXR"
expect_no_file out/bad.jpg
expect_no_file out/y.exr
expect_no_temps out
run "$HFR" grid "$SCENE" --techniques flat,pom --width 32 --height 24 -q -o grids/new/g.jpg
expect_rc 0
expect_image_size grids/new/g.jpg 64x24
run "$HFR" gen flat --size 16 -o maps/new
expect_rc 0
expect_file maps/new/flat_height.png
run "$HFR" report "$SRC/tests/data/results" -o reports/new/r.html -q
expect_rc 0
expect_file reports/new/r.html

check "--device by type: cpu renders, gpu (none here) is one line and exit 4"
run "$HFR" render "$SCENE" "${SMALL[@]}" --device cpu -o cpu.png
expect_rc 0
cmp cpu.png base.png || fail "--device cpu differs from the default device"
if "$HFR" devices | grep -q "| GPU |"; then
    note "skipped --device gpu's error: this machine has a GPU"
else
    run "$HFR" render "$SCENE" "${SMALL[@]}" --device gpu -o gpu.png
    expect_rc 4
    expect_one_line_stderr "--device gpu" "no GPU device"
    expect_no_file gpu.png
fi

check "--version names hfr, the OpenCL platform, OpenImageIO and OpenEXR"
run "$HFR" --version
expect_rc 0
for w in "^hfr " "^OpenCL: " "^OpenImageIO [0-9]" "^OpenEXR [0-9]"; do
    grep -qE "$w" "$OUT_FILE" || fail "--version lacks $w: $(cat "$OUT_FILE")"
done
run env OCL_ICD_VENDORS=/nonexistent "$HFR" --version
expect_rc 0
grep -q "^OpenCL: " "$OUT_FILE" || fail "--version without a platform: $(cat "$OUT_FILE")"
pass
