#!/usr/bin/env bash
# Packets sized to the device (host/cl/simd_width.c) and lane refill give the same pixels: every
# technique that runs in packets, rendered with the 8-lane and the 16-lane build, with and
# without lane refill, has EXR pixels identical in every channel (colour, Z, uv, height, fetches,
# iterations) to the plain per-pixel kernels'; on the shipped scene, the grazing one and a deep
# relief (depth_scale 0.2), at an odd size so blocks and queues have partial tails. Bad
# HFR_SIMD_LANES / HFR_SIMD_REFILL / HFR_COUNT_LANES values are one-line input errors, and a
# counting build reports the march's lane utilisation with --verbose.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SIZE=(--width 75 --height 41)
CONFIGS=("HFR_SIMD_LANES=16 HFR_SIMD_REFILL=1" "HFR_SIMD_LANES=8 HFR_SIMD_REFILL=1"
         "HFR_SIMD_LANES=16 HFR_SIMD_REFILL=0" "HFR_SIMD_LANES=8 HFR_SIMD_REFILL=0")

# same_pixels NAME SCENE-ARGS...: the plain kernels' EXR, then each packet build's against it
same_pixels()
{
    local name=$1
    shift
    run env HFR_KERNEL_VARIANT=plain "$HFR" render "$@" "${SIZE[@]}" -o "$SCRATCH/$name-plain.png" \
        --exr "$SCRATCH/$name-plain.exr"
    expect_rc 0
    local i=0
    for cfg in "${CONFIGS[@]}"; do
        i=$((i + 1))
        run env HFR_KERNEL_VARIANT=simd $cfg "$HFR" render "$@" "${SIZE[@]}" -o "$SCRATCH/$name-$i.png" \
            --exr "$SCRATCH/$name-$i.exr"
        expect_rc 0
        run idiff -fail 0 -failpercent 0 -warn 0 "$SCRATCH/$name-plain.exr" "$SCRATCH/$name-$i.exr"
        [ "$RC" -eq 0 ] || fail "$name: $cfg differs from the plain kernels (idiff exit $RC)"
    done
}

SCENE=$SRC/tests/data/reference/default_scene.json # the default view with small maps: quicker to load
for t in flat normal parallax parallax-limited steep pom relief exact; do
    check "$t: 8 and 16 lanes, refill on and off, equal the plain kernels bit for bit"
    same_pixels "$t" "$SCENE" --technique "$t"
done
for t in pom relief; do
    check "$t, grazing and deep relief: 8 and 16 lanes, refill on and off, equal the plain kernels"
    same_pixels "grazing-$t" "$SRC/assets/scenes/grazing.json" --technique "$t"
    same_pixels "deep-$t" "$SCENE" --technique "$t" --set material.depth_scale=0.2 \
        --set technique.steps=64
done

check "bad packet build variables are one-line input errors naming the variable"
for bad in HFR_SIMD_LANES=12 HFR_SIMD_REFILL=yes HFR_COUNT_LANES=2; do
    run env HFR_KERNEL_VARIANT=simd "$bad" "$HFR" render "$SCENE" "${SIZE[@]}" -o "$SCRATCH/bad.png"
    expect_rc 2
    expect_one_line_stderr
    expect_stderr_contains "$bad"
    expect_no_file "$SCRATCH/bad.png"
done

check "a counting build reports the march's lane utilisation with --verbose"
run env HFR_KERNEL_VARIANT=simd HFR_COUNT_LANES=1 HFR_SIMD_LANES=8 "$HFR" render "$SCENE" "${SIZE[@]}" \
    --technique pom --verbose -o "$SCRATCH/count.png"
expect_rc 0
expect_stderr_contains "packets: 8 lanes, lane refill off; march lane utilisation 0."
pass
