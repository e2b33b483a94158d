# The device compiler's own lines ("1 warning generated.", "1 error generated.", which PoCL's
# clang writes straight to fd 2) reach stderr only with --verbose or inside a failed build's
# message. Kernels with a #warning / #error probe stand in for real ones (kernels are clean:
# test_kernel_warnings).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
TINY=(--width 32 --height 24 --no-cache)
cp -r "$SRC/kernels" warn && sed -i '1i #warning probe' warn/primary.cl
cp -r "$SRC/kernels" err && sed -i '1i #error probe' err/primary.cl

check "a build with a warning: nothing on stderr; --verbose shows the compiler's line"
HFR_KERNEL_DIR=warn run "$HFR" render "$SCENE" "${TINY[@]}" -o a.png
expect_rc 0
expect_stderr_empty
HFR_KERNEL_DIR=warn run "$HFR" render "$SCENE" "${TINY[@]}" --verbose -o b.png
expect_rc 0
expect_stderr_contains "compiler output (" "1 warning generated."

check "a failed build: hfr's message comes first and holds the compiler's line"
HFR_KERNEL_DIR=err run "$HFR" render "$SCENE" "${TINY[@]}" -o c.png
expect_rc 4
head -n 1 "$ERR_FILE" | grep -q '^hfr: kernel build failed' || fail "stderr does not start with hfr's message: $(head -n 2 "$ERR_FILE")"
expect_stderr_contains "probe" "compiler output:" "1 error generated."
[ "$(grep -c 'error generated' "$ERR_FILE")" -eq 1 ] || fail "the compiler's line is not there exactly once"
expect_no_file c.png
pass
