#!/usr/bin/env bash
# HFR_KERNEL_DIR: kernels loaded from a folder instead of the embedded copies. A syntax error is
# reported as a build failure pointing at the file and line; an unchanged copy renders exactly
# like the embedded kernels; the program cache never serves a program built from other sources.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SCENE=$(default_scene)
SMALL=(--width 64 --height 48)
KERNELS=$SRC/kernels
[ -f "$KERNELS/shade.cl" ] || fail "$KERNELS/shade.cl not found"

check "reference render with the embedded kernels"
run "$HFR" render "$SCENE" "${SMALL[@]}" -o "$SCRATCH/embedded.png" --exr "$SCRATCH/embedded.exr"
expect_rc 0

# A broken copy: a statement with a syntax error inserted before a known line of shade.cl.
cp -r "$KERNELS" "$SCRATCH/broken"
anchor='int idx = y \* cam.width + x;'
line=$(grep -n "$anchor" "$SCRATCH/broken/shade.cl" | head -n 1 | cut -d: -f1)
[ -n "$line" ] || fail "anchor line '$anchor' not found in shade.cl (update this test)"
sed -i "${line}i\\    int hfr_broken = ;" "$SCRATCH/broken/shade.cl"
[ "$(sed -n "${line}p" "$SCRATCH/broken/shade.cl")" = "    int hfr_broken = ;" ] ||
    fail "could not insert the syntax error at shade.cl:$line"

# shade.cl is the per-pixel variant: a render builds only its device's variant (render.c), so
# the plain one is asked for (a CPU device would build shade_simd.cl instead).
for cache in --no-cache ""; do
    check "broken shade.cl (${cache:-cache enabled}) -> exit 4, 'kernel build failed', $SCRATCH/broken/shade.cl:$line:"
    run env HFR_KERNEL_DIR="$SCRATCH/broken" HFR_KERNEL_VARIANT=plain "$HFR" render "$SCENE" "${SMALL[@]}" $cache \
        -o "$SCRATCH/broken.png" --exr "$SCRATCH/broken.exr"
    expect_rc 4
    expect_stdout_empty
    expect_stderr_contains "kernel build failed" "$SCRATCH/broken/shade.cl:$line:"
    expect_no_file "$SCRATCH/broken.png"
    expect_no_file "$SCRATCH/broken.exr"
    expect_no_temps "$SCRATCH"
done

check "HFR_KERNEL_DIR that does not exist -> exit 4, one line 'kernel file not found'"
run env HFR_KERNEL_DIR="$SCRATCH/no-such-dir" "$HFR" render "$SCENE" "${SMALL[@]}" --no-cache \
    -o "$SCRATCH/nodir.png"
expect_rc 4
expect_stdout_empty
expect_one_line_stderr "$SCRATCH/no-such-dir/" "kernel file not found"
expect_no_file "$SCRATCH/nodir.png"

check "missing shared header in the copy -> exit 4, names the header and its includer"
cp -r "$KERNELS" "$SCRATCH/noheader"
header=$(sed -n 's/^#include "\(shared\/[^"]*\)".*$/\1/p' "$KERNELS/shade.cl" | head -n 1)
[ -n "$header" ] || fail "shade.cl includes no shared/ header (update this test)"
rm "$SCRATCH/noheader/$header"
run env HFR_KERNEL_DIR="$SCRATCH/noheader" "$HFR" render "$SCENE" "${SMALL[@]}" --no-cache \
    -o "$SCRATCH/noheader.png"
expect_rc 4
expect_one_line_stderr "$header" "kernel file not found" "included from"
expect_no_file "$SCRATCH/noheader.png"

check "unchanged copy via HFR_KERNEL_DIR renders byte-identically to the embedded kernels"
cp -r "$KERNELS" "$SCRATCH/copy"
for cache in --no-cache ""; do
    rm -f "$SCRATCH/copy.png" "$SCRATCH/copy.exr"
    run env HFR_KERNEL_DIR="$SCRATCH/copy" "$HFR" render "$SCENE" "${SMALL[@]}" $cache \
        -o "$SCRATCH/copy.png" --exr "$SCRATCH/copy.exr"
    expect_rc 0
    expect_stdout_exactly "$SCRATCH/copy.png" "$SCRATCH/copy.exr"
    # The EXRs carry a date and a command line, so compare the PNGs byte for byte and the
    # EXRs' pixels exactly.
    cmp "$SCRATCH/embedded.png" "$SCRATCH/copy.png" ||
        fail "PNG from the kernel copy (${cache:-cache enabled}) differs from the embedded render"
    run idiff -fail 0 -failpercent 0 -warn 0 "$SCRATCH/embedded.exr" "$SCRATCH/copy.exr"
    expect_rc 0
done

check "an edited (valid) shade.cl changes the image, with the cache enabled"
cp -r "$KERNELS" "$SCRATCH/edited"
grep -q 'rgba\[idx\] = hfr_pixel_shade_refs(&s, &m, &f, hits\[idx\], x, y);' "$SCRATCH/edited/shade.cl" ||
    fail "shade.cl's final store not found (update this test)"
sed -i 's/rgba\[idx\] = hfr_pixel_shade_refs(&s, &m, &f, hits\[idx\], x, y);/rgba[idx] = hfr_pixel_shade_refs(\&s, \&m, \&f, hits[idx], x, y).zyxw;/' \
    "$SCRATCH/edited/shade.cl"
# shade.cl holds the per-pixel kernel; a CPU device would run shade_simd.cl's packet kernel
run env HFR_KERNEL_DIR="$SCRATCH/edited" HFR_KERNEL_VARIANT=plain "$HFR" render "$SCENE" "${SMALL[@]}" \
    -o "$SCRATCH/edited.png"
expect_rc 0
if cmp -s "$SCRATCH/embedded.png" "$SCRATCH/edited.png"; then
    fail "edited kernel gave the same image as the embedded one (stale program from the cache?)"
fi
pass
