#!/bin/bash
# `hfr gen` end to end: two runs with the same arguments give the same bytes, stdout lists the
# files, a bad --set or a missing folder fails with a one-line error and writes nothing.
# Usage: bash gen_cli.sh <hfr binary> <source root> <scratch dir>
set -u
HFR=$1
SCRATCH=$3
rm -rf "$SCRATCH" && mkdir -p "$SCRATCH/a" "$SCRATCH/b" "$SCRATCH/c" "$SCRATCH/bad"
cd "$SCRATCH" || exit 1
unset HFR_DEVICE HFR_KERNEL_DIR
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# determinism: same arguments, same bytes (every file of every pattern)
"$HFR" gen all --size 48 --seed 3 -q -o a >a.out 2>a.err || fail "gen all (a) exited $?"
"$HFR" gen all --size 48 --seed 3 -o b/ >b.out 2>b.err || fail "gen all (b) exited $?"
[ "$(wc -l <a.out)" -eq 40 ] || fail "expected 40 files listed, got $(wc -l <a.out)"
[ -s a.err ] && fail "stderr not empty with -q: $(cat a.err)"
# without -q, a run over a second (a loaded machine) may show progress lines, nothing else
grep -v '%' b.err | grep -q . && fail "stderr holds more than progress: $(cat b.err)"
grep -qx 'a/bricks_height.png' a.out || fail "stdout does not list a/bricks_height.png"
grep -qx 'b/flat_normal.png' b.out || fail "stdout does not list b/flat_normal.png (trailing slash)"
for f in a/*; do
    cmp -s "$f" "b/${f#a/}" || fail "$f differs between two identical runs"
done
[ "$(ls a | wc -l)" -eq 40 ] || fail "expected 40 files in a/"
ls -a a | grep -q '\.tmp' && fail "temp files left in a/"

# a different seed changes the random patterns, not the deterministic ones
"$HFR" gen noise --size 48 --seed 4 -o c >/dev/null 2>&1 || fail "gen noise --seed 4"
cmp -s a/noise_height.exr c/noise_height.exr && fail "--seed did not change noise"
"$HFR" gen sine --size 48 --seed 4 -o c >/dev/null 2>&1 || fail "gen sine --seed 4"
cmp -s a/sine_height.png c/sine_height.png || fail "sine depends on the seed"

# errors: exit 2, one line naming the problem, no files
expect_error() { # expected-status expected-text args...
    local want=$1 text=$2
    shift 2
    "$HFR" gen "$@" >err.out 2>err.txt
    local rc=$?
    [ "$rc" -eq "$want" ] || fail "hfr gen $*: exit $rc, expected $want"
    grep -qF -- "$text" err.txt || fail "hfr gen $*: stderr lacks '$text': $(cat err.txt)"
    [ "$(wc -l <err.txt)" -eq 1 ] || fail "hfr gen $*: error is not one line"
    [ -s err.out ] && fail "hfr gen $*: wrote to stdout"
}
expect_error 2 "gen: --set foo=1: unknown parameter for pattern bricks (known: rows," bricks --set foo=1 -o bad
expect_error 2 "rows must be an integer in [2, 256]" bricks --set rows=0.5 -o bad
expect_error 2 "rows=7 must be even" all --set rows=7 -o bad
expect_error 2 "gen: unknown pattern stripes" stripes -o bad
expect_error 2 "gen: --size 3: must be an integer" flat --size 3 -o bad
touch afile
expect_error 3 "is not a folder" flat -o afile/dir
[ -z "$(ls -A bad)" ] || fail "files written despite errors: $(ls -A bad)"
[ -e afile/dir ] && fail "a folder was made under a file"
rm -f afile

# --list names every pattern with its parameters
"$HFR" gen --list >list.txt || fail "--list exited $?"
for p in bricks tiles cobbles sine noise spikes terraces rings flat normal_scale grout_width; do
    grep -q "$p" list.txt || fail "--list lacks $p"
done

[ "$failures" -eq 0 ] && echo "gen_cli: ok"
exit $((failures > 0))
