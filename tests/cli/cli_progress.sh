# Progress as users expect (issue 19): counted in work done (pixels, micro-triangles,
# configurations, images, patterns) with elapsed time and an ETA, on lines under 80 columns; a
# CPU frame launched in several strips so that the bar moves, with the same pixels; the output
# phase says what it writes; --verbose prints the plan before the work. --progress forces the
# lines off a terminal; without it a quick job says nothing, with -q nothing at all.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
LINE='^[a-z]+: +[0-9]+% [0-9.]+/[0-9.]+ (k|M)?[a-z]+, [0-9]+:[0-9]{2} elapsed, ETA [0-9]+:[0-9]{2}$'

check "render --progress: pixel counts, elapsed and ETA, more than one strip, under 80 columns"
run "$HFR" render "$SCENE" --width 320 --height 240 --progress -o a.png --exr a.exr
expect_rc 0
grep -E '^render: ' "$ERR_FILE" | grep -vE '^render: writing' > bar.txt || true
[ -s bar.txt ] || fail "no progress lines: $(cat "$ERR_FILE")"
grep -qvE "$LINE" bar.txt && fail "a progress line out of form: $(grep -vE "$LINE" bar.txt | head -1)"
grep -q ' kpx, ' bar.txt || fail "progress not counted in pixels: $(cat bar.txt)"
grep -qE '^render: 100% 76\.8/76\.8 kpx, ' bar.txt || fail "no 100 % of 76.8 kpx: $(cat bar.txt)"
grep -qvE '^render: 100%' bar.txt || fail "one launch only: the bar cannot move: $(cat bar.txt)"
awk 'length($0) > 79 { exit 1 }' "$ERR_FILE" || fail "a line over 79 columns"

check "render: the output phase names what it writes, after the bar's 100 %"
last_bar=$(grep -n '^render: 100%' "$ERR_FILE" | cut -d: -f1)
exr_line=$(grep -n '^render: writing a\.exr (the EXR' "$ERR_FILE" | cut -d: -f1 || true)
png_line=$(grep -n '^render: writing a\.png (the image)' "$ERR_FILE" | cut -d: -f1 || true)
[ -n "$exr_line" ] && [ -n "$png_line" ] || fail "no 'writing' lines: $(cat "$ERR_FILE")"
[ "$exr_line" -gt "$last_bar" ] && [ "$png_line" -gt "$last_bar" ] || fail "writing before the frame ended"

check "render: strips of any size give the same pixels (0: the old fixed strips; 1 ms: 4-row strips)"
HFR_CPU_STRIP_SECONDS=0 run "$HFR" render "$SCENE" --width 320 --height 240 -o fixed.png -q
expect_rc 0
HFR_CPU_STRIP_SECONDS=0.001 run "$HFR" render "$SCENE" --technique exact --width 320 --height 238 -o small.png -q
expect_rc 0
HFR_CPU_STRIP_SECONDS=0 run "$HFR" render "$SCENE" --technique exact --width 320 --height 238 -o small_fixed.png -q
expect_rc 0
cmp -s a.png fixed.png || fail "adaptive strips changed the pixels"
cmp -s small.png small_fixed.png || fail "4-row strips changed the pixels"

check "render without --progress off a terminal, quick: stderr empty; -q --progress: empty too"
run "$HFR" render "$SCENE" --width 64 --height 48 -o b.png
expect_rc 0
expect_stderr_empty
run "$HFR" render "$SCENE" --width 64 --height 48 -o b.png -q --progress
expect_rc 0
expect_stderr_empty

check "render --verbose: the plan (size, launches, memory) before the work"
run "$HFR" render "$SCENE" --width 320 --height 240 --verbose --progress -o v.png
expect_rc 0
plan=$(grep -n '^plan: 320x240 ' "$ERR_FILE" | cut -d: -f1 || true)
first_bar=$(grep -n '^render: ' "$ERR_FILE" | head -1 | cut -d: -f1)
kernels=$(grep -n '^kernels: ' "$ERR_FILE" | cut -d: -f1)
[ -n "$plan" ] || fail "no plan line: $(cat "$ERR_FILE")"
grep -E '^plan: ' "$ERR_FILE" | grep -qE 'strips|launch.*; memory estimated [0-9.]+ MB host' ||
    fail "plan lacks launches or memory: $(grep '^plan' "$ERR_FILE")"
[ "$plan" -lt "$first_bar" ] && [ "$plan" -lt "$kernels" ] || fail "the plan came after the work"

check "render tessellation --progress: micro-triangles counted"
run "$HFR" render "$SCENE" --technique tessellation --tess-pixels 4 --width 160 --height 120 --progress -o t.png
expect_rc 0
grep -E '^tessellate: ' "$ERR_FILE" | grep -qE "$LINE" || fail "no tessellate line: $(cat "$ERR_FILE")"
grep -qE '^tessellate: 100% [0-9.]+/[0-9.]+ k?tri, ' "$ERR_FILE" || fail "not counted in triangles"

check "compare --progress: configurations counted, with ETA"
run "$HFR" compare "$SCENE" -o cmp --techniques pom,relief --steps 8 --width 32 --height 24 --progress
expect_rc 0
grep -qE '^compare:  50% 1/2 configurations, [0-9]+:[0-9]{2} elapsed, ETA ' "$ERR_FILE" || fail "no 1/2: $(cat "$ERR_FILE")"
grep -qE '^compare: 100% 2/2 configurations, ' "$ERR_FILE" || fail "no 2/2"
grep -qE '^compare: \[2/2\] ' "$ERR_FILE" || fail "the configurations' own lines are gone"

check "grid --progress: images counted, then the output phase"
run "$HFR" grid "$SCENE" --techniques flat,pom --width 32 --height 24 --progress -o g/grid.png
expect_rc 0
grep -qE '^grid:  50% 1/2 images, .*ETA ' "$ERR_FILE" || fail "no 1/2 images: $(cat "$ERR_FILE")"
tail -1 "$ERR_FILE" | grep -qx 'grid: writing g/grid.png (64x24)' || fail "no grid output phase: $(cat "$ERR_FILE")"

check "gen --progress: patterns counted, the output phase named; -q: silent"
run "$HFR" gen sine --size 32 -o gen --progress
expect_rc 0
grep -qE '^gen: 100% 1/1 patterns, .*ETA 0:00$' "$ERR_FILE" || fail "no gen progress: $(cat "$ERR_FILE")"
grep -qx 'gen: writing gen/sine_\* (4 files)' "$ERR_FILE" || fail "no gen output phase: $(cat "$ERR_FILE")"
run "$HFR" gen sine --size 32 -o gen2 --progress -q
expect_rc 0
expect_stderr_empty

check "HFR_CPU_STRIP_SECONDS out of range: one line naming it, exit 2, nothing written"
for bad in -1 abc 61; do
    HFR_CPU_STRIP_SECONDS=$bad run "$HFR" render "$SCENE" --width 64 --height 48 -o bad.png
    expect_rc 2
    expect_one_line_stderr "HFR_CPU_STRIP_SECONDS=$bad: expected seconds in [0, 60]"
    expect_no_file bad.png
    expect_no_temps .
done

pass
