# hfr compare's results folder (issue 17): one run at a time (a second is refused with one
# line naming the folder and the first run's PID; a lock left by a killed run does not block;
# runs started together leave each configuration once), image names that do not collide
# (maps m-1.png and m_1.png), results files and image names that are links or not regular
# files refused before anything is cut or written, and a CRLF results.csv resumed and reported.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
LOUD=(--width 32 --height 24 --techniques steep,pom,exact --steps 4,8 --angles 30,60)
SWEEP=("${LOUD[@]}" -q)
CONFIGS=10 # (2 steep + 2 pom + exact) x 2 angles
LOCK=.hfr-compare.lock

rows() { echo $(($(wc -l <"$1/results.csv") - 1)); }
unique_keys() { tail -n +2 "$1/results.csv" | cut -d, -f1 | sort -u | wc -l; }

check "a second run into a folder in use is refused: one line, the folder, the first's PID"
mkdir busy
"$HFR" compare "$SCENE" "${SWEEP[@]}" -o busy >/dev/null 2>&1 &
first=$!
for _ in $(seq 1 500); do
    [ "$(cat busy/$LOCK 2>/dev/null)" = "$first" ] && break
    sleep 0.01
done
kill -STOP "$first" 2>/dev/null || true # holds the lock, paused, until the checks below are done
[ "$(cat busy/$LOCK 2>/dev/null)" = "$first" ] || fail "the first run did not take the lock"
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o busy
expect_rc 3
expect_one_line_stderr "busy: another hfr compare (PID $first) is writing to this results folder"
expect_stdout_empty

check "a lock left by a killed run does not block the next"
kill -KILL "$first"
kill -CONT "$first" 2>/dev/null || true
wait "$first" 2>/dev/null || true
[ -f busy/$LOCK ] || fail "SIGKILL should have left the lock file"
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o busy
expect_rc 0
[ "$(rows busy)" -eq $CONFIGS ] || fail "expected $CONFIGS rows, got $(rows busy)"
expect_no_file busy/$LOCK

check "three runs started together: each configuration once (it was three times each)"
pids=()
for i in 1 2 3; do
    "$HFR" compare "$SCENE" "${SWEEP[@]}" -o together >"together.$i.out" 2>"together.$i.err" &
    pids+=($!)
done
ok=0
for i in 0 1 2; do
    rc=0
    wait "${pids[$i]}" || rc=$?
    [ "$rc" -eq 0 ] && ok=$((ok + 1))
    [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || fail "run $((i + 1)) exited $rc: $(cat "together.$((i + 1)).err")"
    [ "$rc" -eq 0 ] || grep -qF "is writing to this results folder" "together.$((i + 1)).err" ||
        fail "run $((i + 1)) failed otherwise: $(cat "together.$((i + 1)).err")"
done
[ "$ok" -ge 1 ] || fail "no run finished"
[ "$(rows together)" -eq $CONFIGS ] && [ "$(unique_keys together)" -eq $CONFIGS ] ||
    fail "expected $CONFIGS distinct rows, got $(rows together) rows, $(unique_keys together) keys"
expect_no_file together/$LOCK

check "maps m-1.png and m_1.png: distinct images, each named by and holding its own key"
cp "$SRC/tests/data/reference/default_height.png" m-1.png
cp "$SRC/assets/textures/sine_height.png" m_1.png
run "$HFR" compare "$SCENE" --width 32 --height 24 --techniques steep --steps 4 --angles 30 \
    --maps m-1.png,m_1.png --images -q -o maps
expect_rc 0
n=$(find maps/images -type f | wc -l)
[ "$n" -eq 8 ] || fail "expected 4 images for each of the 2 configurations, got $n: $(ls maps/images)"
for map in m-1.png m_1.png; do
    key="$SCENE|$map|30|steep|4|none||32x24"
    hits=$(for exr in maps/images/*_error.exr; do oiiotool --info -v "$exr" | grep -F "hfr.config" | grep -qF "\"$key\"" && echo "$exr"; done || true)
    [ "$(echo "$hits" | grep -c .)" -eq 1 ] || fail "expected one error.exr holding $key, got: $hits"
done
cmp -s maps/images/*-m_1-*_render.png 2>/dev/null && fail "the two renders are the same file"
expect_no_file maps/$LOCK

check "a results.jsonl that is a link: refused before anything is cut, the target untouched"
mkdir linked
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o linked
expect_rc 0
printf 'precious\nlines\n' >precious.txt
mv linked/results.jsonl linked.jsonl
ln -s ../precious.txt linked/results.jsonl
cp linked/results.csv before.csv
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o linked
expect_rc 3
expect_one_line_stderr "linked/results.jsonl: a symbolic link, not a regular file"
[ "$(cat precious.txt)" = "$(printf 'precious\nlines')" ] || fail "the link's target was changed: $(cat precious.txt)"
[ -L linked/results.jsonl ] || fail "the link was replaced"
cmp -s before.csv linked/results.csv || fail "results.csv changed"
expect_no_file linked/$LOCK

check "a results.csv that is a link or a FIFO: refused, one line, exit 3, no wait"
mkdir csvlink
cp before.csv precious.csv
ln -s ../precious.csv csvlink/results.csv
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o csvlink
expect_rc 3
expect_one_line_stderr "csvlink/results.csv: a symbolic link, not a regular file"
cmp -s before.csv precious.csv || fail "the CSV link's target was changed"
mkdir fifo
mkfifo fifo/results.csv
run timeout 20 "$HFR" compare "$SCENE" "${SWEEP[@]}" -o fifo
expect_rc 3
expect_one_line_stderr "fifo/results.csv: a special file, not a regular file"

check "--images over a link at an image's name: refused before any work, the target untouched"
mkdir -p implink/images
name=$(basename "$(ls maps/images/*_render.png | head -n 1)")
cp m-1.png precious.png
ln -s ../../precious.png "implink/images/$name"
run "$HFR" compare "$SCENE" --width 32 --height 24 --techniques steep --steps 4 --angles 30 \
    --maps m-1.png,m_1.png --images -q -o implink
expect_rc 3
expect_one_line_stderr "$name: a symbolic link, not a regular file"
expect_no_file implink/results.csv
cmp -s m-1.png precious.png || fail "the image link's target was changed"
[ -L "implink/images/$name" ] || fail "the image link was replaced"

check "a CRLF results.csv (saved by a spreadsheet) is resumed, then reported as its LF twin"
mkdir crlf
head -n 8 linked/results.csv | sed 's/$/\r/' >crlf/results.csv # the header and 7 of 10 rows
cp crlf/results.csv crlf.before
run "$HFR" compare "$SCENE" "${LOUD[@]}" -o crlf
expect_rc 0
expect_stderr_contains "[7/$CONFIGS]" "in the results, skipped" "[$CONFIGS/$CONFIGS]"
[ "$(rows crlf)" -eq $CONFIGS ] && [ "$(unique_keys crlf)" -eq $CONFIGS ] || fail "expected $CONFIGS rows: $(rows crlf)"
cmp -s crlf.before <(head -n 8 crlf/results.csv) || fail "the CRLF rows were changed"
[ "$(wc -l <crlf/results.jsonl)" -eq $CONFIGS ] || fail "expected $CONFIGS JSONL rows"
cmp -s <(head -n 7 linked.jsonl) <(head -n 7 crlf/results.jsonl) ||
    fail "the JSONL rows rebuilt from the CRLF rows differ from the run's own"
run "$HFR" report crlf -o crlf.html -q
expect_rc 0
tr -d '\r' <crlf/results.csv >lf.csv
mv lf.csv crlf/results.csv
run "$HFR" report crlf -o lf.html -q
expect_rc 0
cmp -s crlf.html lf.html || fail "the report of the CRLF results differs from the LF one's"

pass
