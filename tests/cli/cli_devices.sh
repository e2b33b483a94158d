#!/usr/bin/env bash
# Device listing and selection (--device, HFR_DEVICE), and the message when no OpenCL driver is
# installed.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

SCENE=$(default_scene)
SMALL=(--width 16 --height 12)

check "hfr devices: exit 0, at least one device, exactly one marked '*'"
run "$HFR" devices
expect_rc 0
[ "$(wc -l <"$OUT_FILE")" -ge 1 ] || fail "hfr devices listed nothing"
[ "$(grep -c '^\*' "$OUT_FILE")" -eq 1 ] || fail "expected exactly one line starting with '*'"
expect_stderr_empty
cp "$OUT_FILE" "$SCRATCH/devices.txt"

check "hfr devices with a bad HFR_DEVICE still lists (and marks none)"
run env HFR_DEVICE=99 "$HFR" devices
expect_rc 0
cmp -s <(sed 's/^./ /' "$SCRATCH/devices.txt") "$OUT_FILE" ||
    fail "listing with HFR_DEVICE=99 differs from the plain one (apart from the '*')"

check "render --device 99 -> exit 2, one line naming --device 99"
run "$HFR" render "$SCENE" "${SMALL[@]}" --device 99 -o "$SCRATCH/d.png"
expect_rc 2
expect_stdout_empty
expect_one_line_stderr "--device 99"
expect_no_file "$SCRATCH/d.png"

check "HFR_DEVICE=99 render -> exit 2, one line naming HFR_DEVICE"
run env HFR_DEVICE=99 "$HFR" render "$SCENE" "${SMALL[@]}" -o "$SCRATCH/d.png"
expect_rc 2
expect_stdout_empty
expect_one_line_stderr "HFR_DEVICE"
expect_no_file "$SCRATCH/d.png"

check "render --device no-such-name -> exit 2, one line"
run "$HFR" render "$SCENE" "${SMALL[@]}" --device no-such-device-name -o "$SCRATCH/d.png"
expect_rc 2
expect_one_line_stderr "--device no-such-device-name"
expect_no_file "$SCRATCH/d.png"

if grep -qi pthread "$SCRATCH/devices.txt"; then
    check "render --device pthread (part of PoCL's device name) works"
    run "$HFR" render "$SCENE" "${SMALL[@]}" --device pthread -o "$SCRATCH/d.png"
    expect_rc 0
    expect_stdout_exactly "$SCRATCH/d.png"
    expect_file "$SCRATCH/d.png"
    check "render --device PTHREAD (matching ignores case) works"
    run "$HFR" render "$SCENE" "${SMALL[@]}" --device PTHREAD -o "$SCRATCH/d2.png"
    expect_rc 0
    check "HFR_DEVICE=pthread render works"
    run env HFR_DEVICE=pthread "$HFR" render "$SCENE" "${SMALL[@]}" -o "$SCRATCH/d3.png"
    expect_rc 0
else
    note "no PoCL pthread device listed; --device pthread checks skipped"
fi
check "--device 0 wins over HFR_DEVICE=99"
run env HFR_DEVICE=99 "$HFR" render "$SCENE" "${SMALL[@]}" --device 0 -o "$SCRATCH/d4.png"
expect_rc 0
expect_file "$SCRATCH/d4.png"

check "no ICD (OCL_ICD_VENDORS=/nonexistent-dir): non-zero exit, one line with the install hint"
run env OCL_ICD_VENDORS=/nonexistent-dir "$HFR" devices
expect_rc_nonzero
expect_stdout_empty
expect_one_line_stderr "no OpenCL platform found" "pocl-opencl-icd"
run env OCL_ICD_VENDORS=/nonexistent-dir "$HFR" render "$SCENE" "${SMALL[@]}" -o "$SCRATCH/n.png"
expect_rc_nonzero
expect_stdout_empty
expect_one_line_stderr "no OpenCL platform found" "pocl-opencl-icd"
expect_no_file "$SCRATCH/n.png"

# A registered driver that does not load (as under `ulimit -v 600M`, where glibc cannot map
# libLLVM) used to get the install hint too: the line now names the .icd, the library and
# the loader's own reason.
check "a driver registered but not loadable: exit 4, one line naming the .icd, library and reason"
mkdir -p "$SCRATCH/vendors"
echo "$SCRATCH/no-such-libOpenCL-driver.so" >"$SCRATCH/vendors/broken.icd"
run env OCL_ICD_VENDORS="$SCRATCH/vendors" "$HFR" devices
expect_rc 4
expect_stdout_empty
expect_one_line_stderr "no OpenCL platform could be loaded: $SCRATCH/vendors/broken.icd names" \
    "no-such-libOpenCL-driver.so, which could not be loaded:" "No such file or directory"
pass
