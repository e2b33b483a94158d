# --device host picks the copy of its loops compiled for the newest x86-64 level this CPU has
# (render/native_isa.h); HFR_NATIVE_ISA chooses one. The copies' bits are test_native_isa's;
# here: the choice shows in the EXR header, and a bad choice is one line, exit 2, no output.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$SRC/assets/scenes/default.json
check "HFR_NATIVE_ISA=x86-64: the portable copy, named in hfr.device"
run env HFR_NATIVE_ISA=x86-64 "$HFR" render "$SCENE" --technique pom --width 32 --height 24 --device host -o p.png --exr p.exr
expect_rc 0
oiiotool --info -v p.exr | grep -q 'hfr.device: "host (native C x86-64, ' || fail "device attribute lacks x86-64"
check "an unknown HFR_NATIVE_ISA: exit 2, one line naming it and the choices, nothing written"
run env HFR_NATIVE_ISA=avx9 "$HFR" render "$SCENE" --width 32 --height 24 --device host -o bad.png
expect_rc 2
expect_one_line_stderr "HFR_NATIVE_ISA=avx9: not an instruction set of this build (one of auto, x86-64"
expect_no_file bad.png
pass
