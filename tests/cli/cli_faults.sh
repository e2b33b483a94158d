# Faults: a device-memory cap, interrupts during render and compare, a full disk. Nothing
# may be left under a final name, no temp files may survive, finished compare rows stay
# intact, and a rerun completes.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$SRC/assets/scenes/default.json

check "--memory-cap below the frame's needs: one clear line, exit 2, nothing written"
run "$HFR" render "$SCENE" --memory-cap 20 -o cap.png --exr cap.exr
[ "$RC" -eq 2 ] || fail "exit $RC"
[ "$(wc -l <"$ERR_FILE")" -eq 1 ] && grep -q "over the --memory-cap of 20.0 MiB" "$ERR_FILE" || fail "message"
[ ! -e cap.png ] && [ ! -e cap.exr ] || fail "output written"
check "a frame beyond the device's memory: clear error, not a crash"
run "$HFR" render "$SCENE" --width 16384 --height 16384 -o huge.png
[ "$RC" -eq 2 ] && grep -q "device's budget" "$ERR_FILE" || fail "exit $RC for a 16384^2 frame"

no_temps() { ! ls -a "$1" | grep -q '\.tmp-' || fail "temp files left in $1: $(ls -a "$1")"; }

check "SIGINT during a long render: no file under the final name, no temp file; a rerun works"
mkdir -p int
"$HFR" render "$SCENE" --technique relief --steps 256 --width 3000 --height 2200 \
    -o int/a.png --exr int/a.exr -q 2>/dev/null &
pid=$!
sleep 1.5
kill -INT "$pid" 2>/dev/null || true
wait "$pid" && fail "the interrupted render exited 0" || true
[ ! -e int/a.png ] && [ ! -e int/a.exr ] || fail "a final output exists after the interrupt"
no_temps int
run "$HFR" render "$SCENE" --width 64 --height 48 -o int/a.png --exr int/a.exr -q
[ "$RC" -eq 0 ] && [ -s int/a.png ] && [ -s int/a.exr ] || fail "rerun failed"

check "SIGTERM during compare: every finished row intact, a rerun completes the same set"
ARGS=(compare "$SCENE" --techniques steep,pom --steps 4,8,16,32,64 --refine none,secant:1,secant:2
      --angles 20,45,70 --width 48 --height 36 -q)
"$HFR" "${ARGS[@]}" -o cmp 2>/dev/null &
pid=$!
for _ in $(seq 50); do [ -s cmp/results.csv ] && [ "$(wc -l <cmp/results.csv)" -ge 4 ] && break; sleep 0.2; done
kill -TERM "$pid" 2>/dev/null || true
wait "$pid" || true
rows=$(($(wc -l <cmp/results.csv) - 1))
note "$rows rows before the kill"
[ "$(tail -c 1 cmp/results.csv | od -An -c | tr -d ' ')" = '\n' ] || note "torn last line (compare drops it on resume)"
no_temps cmp
run "$HFR" "${ARGS[@]}" -o cmp
[ "$RC" -eq 0 ] || fail "resumed compare failed"
run "$HFR" "${ARGS[@]}" -o cmp_clean
[ "$RC" -eq 0 ] || fail "clean compare failed"
keys() { cut -d, -f1 "$1" | sort; }
[ "$(keys cmp/results.csv)" = "$(keys cmp_clean/results.csv)" ] || fail "resumed run has other configurations"

check "a full disk: a clear error, the previous output untouched, no temp file"
if mkdir -p full && mount -t tmpfs -o size=256k tmpfs full 2>/dev/null; then
    trap 'umount "$SCRATCH/full" 2>/dev/null || true' EXIT
    run "$HFR" render "$SCENE" --width 32 --height 24 -o full/keep.png -q
    [ "$RC" -eq 0 ] || fail "small render into the tmpfs failed"
    before=$(md5sum <full/keep.png)
    run "$HFR" render "$SCENE" --width 800 --height 600 -o full/keep.png --exr full/big.exr -q
    [ "$RC" -ne 0 ] || fail "a render larger than the disk succeeded"
    [ "$(wc -l <"$ERR_FILE")" -eq 1 ] || fail "not one line: $(cat "$ERR_FILE")"
    [ "$(md5sum <full/keep.png)" = "$before" ] || fail "the previous output changed"
    [ ! -e full/big.exr ] || fail "partial EXR left"
    no_temps full
else
    note "skipped: cannot mount a tmpfs here"
fi
echo "cli_faults: all checks passed"
