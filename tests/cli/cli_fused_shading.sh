#!/bin/bash
# The packet march and shade fused into one kernel (render_simd.cl, what render and grid run on
# a CPU) give the pixels of the two kernels apart, in every EXR channel and the PNG: techniques
# whose blocks keep their hits in lanes (searches, exact, parallax, flat), lane refill (the
# fused kernel shades from the hit buffer then), shadows of each kind, partial blocks; and a bad
# HFR_FUSE_SHADING is one line, exit 2, nothing written.
# Usage: bash cli_fused_shading.sh <hfr binary> <source root> <scratch dir>
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE="$SRC/tests/data/reference/default_scene.json"

same_both_ways() { # name, then render arguments
    local name=$1
    shift
    for f in 0 1; do
        HFR_FUSE_SHADING=$f run "$HFR" render "$SCENE" --width 61 --height 45 -o "$SCRATCH/$name-$f.png" \
            --exr "$SCRATCH/$name-$f.exr" "$@"
        expect_rc 0
    done
    idiff -q -fail 0 -warn 0 "$SCRATCH/$name-0.exr" "$SCRATCH/$name-1.exr" >/dev/null ||
        fail "$name: the fused kernel's EXR differs from the two kernels'"
    cmp -s "$SCRATCH/$name-0.png" "$SCRATCH/$name-1.png" || fail "$name: the fused kernel's PNG differs"
}

same_both_ways pom --technique pom
same_both_ways relief_soft --technique relief --set 'technique.shadows="soft"'
same_both_ways exact --technique exact
same_both_ways parallax --technique parallax
same_both_ways flat --technique flat
HFR_SIMD_REFILL=1 same_both_ways steep_refill --technique steep
check "fused and apart: the same pixels for every path"

HFR_FUSE_SHADING=2 run "$HFR" render "$SCENE" -o "$SCRATCH/bad.png"
expect_rc 2
expect_one_line_stderr "HFR_FUSE_SHADING=2"
expect_stderr_contains "HFR_FUSE_SHADING=2: expected 0 or 1"
[ -e "$SCRATCH/bad.png" ] && fail "HFR_FUSE_SHADING=2 wrote an image"
check "a bad HFR_FUSE_SHADING: one line, exit 2, nothing written"

HFR_FUSE_SHADING=1 run "$HFR" render "$SCENE" --width 61 --height 45 -o "$SCRATCH/v.png" --verbose
expect_rc 0
expect_stderr_contains "march + shade"
check "--verbose names the fused kernel's time"
echo "cli_fused_shading: ok"
