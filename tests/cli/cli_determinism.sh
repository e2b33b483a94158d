#!/usr/bin/env bash
# The same render twice gives byte-identical PNGs and identical EXR pixel data (the EXR headers
# differ: date, render time), for both techniques, with a freshly compiled and a cached program.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SCENE=$(default_scene)
SIZE=(--width 96 --height 72)

for technique in normal flat; do
    check "technique $technique: two renders (--no-cache, then cached) are identical"
    for i in 1 2; do
        cache=()
        [ "$i" -eq 1 ] && cache=(--no-cache)
        run "$HFR" render "$SCENE" "${SIZE[@]}" --technique "$technique" "${cache[@]}" \
            -o "$SCRATCH/$technique-$i.png" --exr "$SCRATCH/$technique-$i.exr"
        expect_rc 0
    done
    cmp "$SCRATCH/$technique-1.png" "$SCRATCH/$technique-2.png" ||
        fail "$technique: the two PNGs differ"
    run idiff -fail 0 -failpercent 0 -warn 0 "$SCRATCH/$technique-1.exr" "$SCRATCH/$technique-2.exr"
    [ "$RC" -eq 0 ] || fail "$technique: the two EXRs' pixels differ (idiff exit $RC)"
    # idiff compares every channel; make sure the EXR has the auxiliary ones, not just RGBA.
    nch=$(oiiotool --info "$SCRATCH/$technique-1.exr" | sed -n 's/^.* \([0-9][0-9]*\) channel.*$/\1/p')
    [ "${nch:-0}" -ge 9 ] || fail "$technique: EXR has ${nch:-no} channels, expected at least 9"
done

check "a frame spanning several tiles (600x8) is deterministic"
run "$HFR" render "$SCENE" --width 600 --height 8 -o "$SCRATCH/wide-1.png"
expect_rc 0
run "$HFR" render "$SCENE" --width 600 --height 8 -o "$SCRATCH/wide-2.png"
expect_rc 0
cmp "$SCRATCH/wide-1.png" "$SCRATCH/wide-2.png" || fail "multi-tile PNGs differ"

# Bit-identical EXR pixels whatever the thread count, kernel variant (plain one work-item per
# pixel, or the SIMD packet kernel with its own work-group shape) and raster path: the hit
# buffer depends only on the scene. (PoCL picks local sizes per variant; the tessellation
# tests cover explicit local sizes of the raster kernels.)
for technique in pom relief exact tessellation; do
    check "technique $technique: identical across POCL_MAX_PTHREAD_COUNT=1/2 and march variants"
    i=0
    for env in "POCL_MAX_PTHREAD_COUNT=1 HFR_KERNEL_VARIANT=simd" "POCL_MAX_PTHREAD_COUNT=2 HFR_KERNEL_VARIANT=simd" \
               "POCL_MAX_PTHREAD_COUNT=2 HFR_KERNEL_VARIANT=plain"; do
        i=$((i + 1))
        run env $env "$HFR" render "$SCENE" --width 77 --height 53 --technique "$technique" \
            -o "$SCRATCH/t-$technique-$i.png" --exr "$SCRATCH/t-$technique-$i.exr"
        expect_rc 0
    done
    for i in 2 3; do
        run idiff -fail 0 -failpercent 0 -warn 0 "$SCRATCH/t-$technique-1.exr" "$SCRATCH/t-$technique-$i.exr"
        [ "$RC" -eq 0 ] || fail "$technique: run $i differs from run 1"
    done
done
pass
