#!/usr/bin/env bash
# One hfr command under Oclgrind, with its invalid-memory (always on), data-race,
# uninitialised-read and API checks. Oclgrind exits 0 even when it reports an error, so the
# test passes only when the command succeeds AND Oclgrind's log is empty.
#   bash run.sh <hfr> <source root> <scratch dir> [--skip-unavailable] -- ARGS...
# ARGS are hfr's; FIXTURE in them is replaced by this folder (the tiny scene and textures).
# --skip-unavailable: a technique this build does not have yet exits 77 (ctest SKIP).
# --no-uninitialized: leave out the uninitialised-read check where Oclgrind 21.10 reports
#   false positives (docs/hardening.md): it does not count clEnqueueFillBuffer as initialising.
# --packet: the CPU packet kernels (hfr_march_simd, hfr_shade_simd) instead of the plain ones,
#   from a copy of kernels/ whose HFR_SIMD_INLINE is plain `static inline`: Oclgrind 21.10
#   cannot create kernels whose helpers are always_inline (docs/hardening.md, "Known gaps").
# Otherwise march and shade run as the plain (one pixel per work-item, GPU-shaped) kernels.
source "$(dirname "$0")/../cli/lib.sh"
cli_init "$1" "$2" "$3"
shift 3
FIXTURE=$SRC/tests/oclgrind
SKIP_UNAVAILABLE=0
PACKET=0
UNINIT=(--uninitialized)
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    case "$1" in
    --skip-unavailable) SKIP_UNAVAILABLE=1 ;;
    --no-uninitialized) UNINIT=() ;;
    --packet) PACKET=1 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 1 ;;
    esac
    shift
done
[ "${1:-}" = "--" ] && shift
ARGS=()
for a in "$@"; do ARGS+=("${a//FIXTURE/$FIXTURE}"); done

command -v oclgrind >/dev/null || fail "oclgrind is not installed (Debian package oclgrind)"
# A fresh cache and --no-cache where the command takes it: Oclgrind must compile from source.
export HFR_CACHE_DIR=$SCRATCH/cache
# Refuse to pass on another device: without Oclgrind's runtime in front there is no Oclgrind
# device, and selecting it fails loudly instead of silently testing PoCL.
export HFR_DEVICE=Oclgrind
export HFR_KERNEL_VARIANT=plain
if [ "$PACKET" -eq 1 ]; then
    cp -r "$SRC/kernels" "$SCRATCH/kernels"
    inline='#define HFR_SIMD_INLINE static inline __attribute__((always_inline))'
    grep -qF "$inline" "$SCRATCH/kernels/packet/hfr_march_simd.h" ||
        fail "HFR_SIMD_INLINE's definition not found in hfr_march_simd.h (update run.sh)"
    sed -i "s|$inline|#define HFR_SIMD_INLINE static inline|" "$SCRATCH/kernels/packet/hfr_march_simd.h"
    export HFR_KERNEL_DIR=$SCRATCH/kernels HFR_KERNEL_VARIANT=simd
fi
# -cl-opt-disable: Oclgrind 21.10 cannot run the optimiser's output (clCreateKernel fails on
# "Undefined external function: llvm.experimental.noalias.scope.decl", and its uninitialised
# plugin segfaults in memcpy on optimised kernels). Unoptimised IR keeps every private load and
# store, which is what the uninitialised-read check wants to see anyway.
OG_FLAGS=(--data-races "${UNINIT[@]}" --check-api --build-options -cl-opt-disable)

# Fails the test on a bad exit status or on any Oclgrind report.
run_checked()
{
    local log=$SCRATCH/oclgrind.log
    run oclgrind "${OG_FLAGS[@]}" --log "$log" "$HFR" "${ARGS[@]}"
    if [ "$RC" -ne 0 ] && [ "$SKIP_UNAVAILABLE" -eq 1 ] && grep -q "not available in this build" "$ERR_FILE"; then
        note "skipped: $(head -n 1 "$ERR_FILE")"
        exit 77
    fi
    [ "$RC" -eq 0 ] || fail "hfr failed under Oclgrind"
    if [ -s "$log" ] || grep -qi "oclgrind.*error\|OCLGRIND FATAL" "$ERR_FILE"; then
        echo "--- Oclgrind log ($log) ---" >&2
        head -n 200 "$log" >&2
        fail "Oclgrind reported errors"
    fi
    check "clean under Oclgrind: hfr ${ARGS[*]}"
}

run_checked
pass
