# --device host: the native C renderer runs the same shared pixel code as the OpenCL kernels,
# so its hits (uv, depth, height, fetches) equal PoCL's bit for bit; colour may differ in the
# last bits (pow and sqrt of two libraries).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$SRC/assets/scenes/default.json
for t in parallax steep pom relief exact; do
    check "$t: host and PoCL hits agree exactly"
    run "$HFR" render "$SCENE" --technique "$t" --width 96 --height 72 --device host -o n.png --exr n.exr
    [ "$RC" -eq 0 ] || fail "native render failed"
    run "$HFR" render "$SCENE" --technique "$t" --width 96 --height 72 -o c.png --exr c.exr
    [ "$RC" -eq 0 ] || fail "OpenCL render failed"
    for ch in uv.U uv.V Z height.Y fetches.Y iterations.Y; do
        oiiotool n.exr --ch "$ch" -o a.exr
        oiiotool c.exr --ch "$ch" -o b.exr
        idiff -q -fail 0 -failpercent 0 a.exr b.exr >/dev/null 2>&1 || fail "$t: channel $ch differs"
    done
    idiff -q -fail 1e-5 n.exr c.exr >/dev/null 2>&1 || fail "$t: colour differs by more than 1e-5"
done
check "--device host names itself in the EXR header"
oiiotool --info -v n.exr | grep -q 'hfr.device: "host (native C' || fail "device attribute"
check "HFR_DEVICE=host selects it too; tessellation is refused with a clear line"
run env HFR_DEVICE=host "$HFR" render "$SCENE" --width 32 --height 24 -o e.png
[ "$RC" -eq 0 ] || fail "HFR_DEVICE=host failed"
run "$HFR" render "$SCENE" --technique tessellation --device host --width 32 --height 24 -o t.png
[ "$RC" -eq 2 ] && grep -q "needs an OpenCL device" "$ERR_FILE" || fail "tessellation on host not refused"
[ ! -e t.png ] || fail "t.png written"
echo "cli_native: all checks passed"
