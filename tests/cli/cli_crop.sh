# hfr render --crop x0,y0,x1,y1: only that window of the frame is rendered, and its pixels are
# the full render's, bit for bit, on every path: the packet kernels (CPU default), the plain
# kernels, --device host and tessellation. The EXR keeps the frame as its display window and
# the crop as its data window; the PNG is the crop. Bad crops: one line, exit 2, no output.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
W=64
H=48
SIZE=(--width $W --height $H -q)

# expect_crop_matches FULL CROP X0 Y0 X1 Y1 [CHANNELS]: CROP.exr's data window is (X0,Y0)-(X1-1,Y1-1)
# of a WxH display window, its channels (all, or those named) equal FULL.exr's over that window
# exactly, and CROP.png is FULL.png's window (a size that differs fails the diff too).
expect_crop_matches()
{
    local full=$1 crop=$2 x0=$3 y0=$4 x1=$5 y1=$6 ch=()
    local window="$((x1 - x0))x$((y1 - y0))+$x0+$y0"
    [ $# -lt 7 ] || ch=(--ch "$7")
    exrheader "$crop.exr" >header.txt
    grep -qF "dataWindow (type box2i): ($x0 $y0) - ($((x1 - 1)) $((y1 - 1)))" header.txt ||
        fail "$crop.exr: data window is not the crop: $(grep Window header.txt | tr '\n' ' ')"
    grep -qF "displayWindow (type box2i): (0 0) - ($((W - 1)) $((H - 1)))" header.txt ||
        fail "$crop.exr: display window is not the frame: $(grep Window header.txt | tr '\n' ' ')"
    # --crop keeps the window's coordinates, as the cropped EXR has them; the PNG has none: --cut
    oiiotool "$full.exr" --crop "$window" "${ch[@]}" "$crop.exr" "${ch[@]}" --fail 0 --failpercent 0 \
        --diff >diff.txt 2>&1 || fail "$crop.exr differs from $full.exr over the crop: $(tail -n 4 diff.txt | tr '\n' ' ')"
    oiiotool "$full.png" --cut "$window" "$crop.png" --fail 0 --failpercent 0 --diff >diff.txt 2>&1 ||
        fail "$crop.png differs from $full.png over the crop: $(tail -n 4 diff.txt | tr '\n' ' ')"
}

# render_pair NAME CROP ARGS...: NAME_full and NAME_crop (.png and .exr) of the same frame.
render_pair()
{
    local name=$1 crop=$2
    shift 2
    run "$@" -o "${name}_full.png" --exr "${name}_full.exr"
    expect_rc 0
    run "$@" --crop "$crop" -o "${name}_crop.png" --exr "${name}_crop.exr"
    expect_rc 0
}

check "pom, packet kernels: an unaligned crop 3,5,37,29 is the full render's pixels"
render_pair pom 3,5,37,29 "$HFR" render "$SCENE" "${SIZE[@]}" --technique pom
expect_crop_matches pom_full pom_crop 3 5 37 29

check "pom: a one-pixel crop at the frame's far corner"
run "$HFR" render "$SCENE" "${SIZE[@]}" --technique pom --crop $((W - 1)),$((H - 1)),$W,$H -o one.png --exr one.exr
expect_rc 0
expect_crop_matches pom_full one $((W - 1)) $((H - 1)) $W $H

check "exact with hard shadows, packet kernels (the exact walk in lanes)"
render_pair exact 5,2,42,31 "$HFR" render "$SCENE" "${SIZE[@]}" --technique exact \
    --set 'technique.shadows="hard"'
expect_crop_matches exact_full exact_crop 5 2 42 31

check "pom, plain kernels (HFR_KERNEL_VARIANT=plain)"
render_pair plain 3,5,37,29 env HFR_KERNEL_VARIANT=plain "$HFR" render "$SCENE" "${SIZE[@]}" --technique pom
expect_crop_matches plain_full plain_crop 3 5 37 29

check "pom, --device host"
render_pair host 3,5,37,29 "$HFR" render "$SCENE" "${SIZE[@]}" --technique pom --device host
expect_crop_matches host_full host_crop 3 5 37 29

# fetches.Y of tessellation is the frame's micro-vertex count shared over the pixels the surface
# covers in the image (docs/tessellation.md): a crop covers fewer, so only that channel differs.
check "tessellation: colour and every hit channel but fetches.Y"
render_pair tess 3,5,37,29 "$HFR" render "$SCENE" "${SIZE[@]}" --technique tessellation
expect_crop_matches tess_full tess_crop 3 5 37 29 R,G,B,A,Z,uv.U,uv.V,height.Y,iterations.Y
check "tessellation, level 1: two triangles bigger than HFR_RASTER_SMALL_PIXELS (the binned path)"
render_pair big 3,5,37,29 "$HFR" render "$SCENE" "${SIZE[@]}" --technique tessellation --tess-pixels 0 --tess-level 1
expect_crop_matches big_full big_crop 3 5 37 29 R,G,B,A,Z,uv.U,uv.V,height.Y,iterations.Y

check "the budget counts the crop's pixels: 8x8 of a 16384x16384 frame fits --memory-cap 64"
run "$HFR" render "$SCENE" -q --width 16384 --height 16384 --technique pom --memory-cap 64 \
    --crop 8000,8000,8008,8008 -o huge.png
expect_rc 0
expect_image_size huge.png 8x8

# bad_crop VALUE SUBSTRING...: one line naming --crop and the problem, exit 2, no output.
bad_crop()
{
    local value=$1
    shift
    run "$HFR" render "$SCENE" "${SIZE[@]}" --crop "$value" -o bad.png --exr bad.exr
    expect_rc 2
    expect_one_line_stderr "--crop" "$@"
    expect_stdout_empty
    expect_no_file bad.png
    expect_no_file bad.exr
    expect_no_temps .
}

check "bad crops are refused: one line naming --crop, exit 2, nothing written"
bad_crop "3,5,37" "expected x0,y0,x1,y1"
bad_crop "3.5,5,37,29" "expected x0,y0,x1,y1"
bad_crop "-1,5,37,29" "x0 -1 is negative"
bad_crop "3,29,37,5" "y1 5 must be greater than y0 29"
bad_crop "0,0,0,0" "x1 0 must be greater than x0 0"
bad_crop "3,5,$((W + 1)),29" "$SCENE" "x1 $((W + 1)) is past the frame's width $W"
bad_crop "3,5,37,$((H + 1))" "$SCENE" "y1 $((H + 1)) is past the frame's height $H"
run "$HFR" render "$SCENE" "${SIZE[@]}" --device host --crop 0,0,$((W + 1)),$H -o bad.png
expect_rc 2
expect_one_line_stderr "--crop" "past the frame's width"
expect_no_file bad.png

check "--help lists --crop"
run "$HFR" render --help
expect_rc 0
grep -qF -- "--crop X0,Y0,X1,Y1" "$OUT_FILE" || fail "--help does not list --crop"

pass
