# valgrind memcheck of `hfr render` on the default scene: zero errors and zero definite leaks.
# It renders with --device host: under valgrind hwloc is disabled, PoCL sees another CPU, and
# every kernel would be recompiled inside the emulator (many minutes). The host path runs all
# of hfr's host code (scene, textures, pyramid, outputs) but the OpenCL runtime, which the ASan
# build checks. Usage: run.sh <hfr> <source root> <scratch>
set -euo pipefail
hfr=$1 src=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
scene=$src/assets/scenes/default.json
valgrind --error-exitcode=9 --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    --suppressions="$src/tests/valgrind/valgrind.supp" --log-file="$scratch/memcheck.log" \
    "$hfr" render "$scene" --device host --width 96 --height 72 -o "$scratch/out.png" \
    --exr "$scratch/out.exr" -q >/dev/null
grep -E "ERROR SUMMARY|definitely lost" "$scratch/memcheck.log"
grep -q "ERROR SUMMARY: 0 errors" "$scratch/memcheck.log" || { echo "FAIL: memcheck errors (see $scratch/memcheck.log)"; exit 1; }
echo "valgrind: 0 errors, no definite leaks"
