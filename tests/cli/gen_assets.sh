#!/bin/bash
# The committed assets/textures are what `hfr gen` makes now (assets/tools/regenerate_assets.sh
# into a scratch folder, compared byte by byte, else pixel by pixel with idiff). On
# failure, rerun assets/tools/regenerate_assets.sh and commit the result.
# Usage: bash gen_assets.sh <hfr binary> <source root> <scratch dir>
set -u
HFR=$1
SRC=$2
SCRATCH=$3
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH"
unset HFR_DEVICE HFR_KERNEL_DIR
bash "$SRC/assets/tools/regenerate_assets.sh" "$HFR" "$SCRATCH" >"$SCRATCH/files.txt" ||
    { echo "FAIL: regenerate_assets.sh exited $?" >&2; exit 1; }
failures=0
# Equal bytes, or else equal pixels (another libpng/zlib may compress the same pixels differently).
same() { # fresh committed
    cmp -s "$1" "$2" && return 0
    command -v idiff >/dev/null && idiff -q -fail 0 -warn 0 "$1" "$2" >/dev/null 2>&1
}
while read -r fresh; do
    committed=$SRC/assets/${fresh#"$SCRATCH"/}
    if [ ! -f "$committed" ]; then
        echo "FAIL: $committed is not committed" >&2
        failures=$((failures + 1))
    elif ! same "$fresh" "$committed"; then
        echo "FAIL: $committed differs from hfr gen's output (rerun assets/tools/regenerate_assets.sh)" >&2
        failures=$((failures + 1))
    fi
done <"$SCRATCH/files.txt"
[ "$(wc -l <"$SCRATCH/files.txt")" -eq 48 ] || { echo "FAIL: expected 48 files" >&2; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] && echo "gen_assets: ok"
exit $((failures > 0))
