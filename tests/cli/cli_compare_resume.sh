# hfr compare is resumable: a run killed midway (SIGKILL), plus a torn CSV line and a JSONL a
# row short, then rerun, ends with the same results as an uninterrupted run (time ignored).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
SWEEP=(--width 64 --height 48 --techniques steep,pom,relief,exact --steps 4,8,16 --angles 25,50,75 -q)
# without the times: kernel_ms (the 25th of 30 columns) and frame_ms (the 30th), and their
# JSON fields
strip_csv() { cut -d, -f1-24,26-29 "$1"; }
strip_jsonl() { sed 's/"kernel_ms":[^,]*,//; s/,"frame_ms":[^}]*}/}/' "$1"; }

check "an uninterrupted run"
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o whole
expect_rc 0
rows=$(($(wc -l <whole/results.csv) - 1))
[ "$rows" -eq 30 ] || fail "expected 30 rows, got $rows"

check "a run killed after a few rows"
"$HFR" compare "$SCENE" "${SWEEP[@]}" -o part >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
    [ -f part/results.csv ] && [ "$(wc -l <part/results.csv)" -ge 4 ] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.02
done
kill -KILL "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
done_rows=$(($(wc -l <part/results.csv) - 1))
note "killed with $done_rows of 30 rows written"
[ "$done_rows" -lt 30 ] || note "the run finished before the kill: the resume below only repairs"
# every finished row is intact: each is a prefix row of the uninterrupted results
cmp -s <(strip_csv part/results.csv) <(strip_csv whole/results.csv | head -n $((done_rows + 1))) ||
    fail "the killed run's rows differ from the uninterrupted run's"

check "a torn CSV line and a JSONL a row short are repaired on the rerun"
printf '%s' "$SCENE|torn|" >>part/results.csv
if [ "$(wc -l <part/results.jsonl)" -ge 1 ]; then sed -i '$d' part/results.jsonl; fi
run "$HFR" compare "$SCENE" "${SWEEP[@]}" -o part
expect_rc 0
expect_stdout_exactly part/results.csv part/results.jsonl
cmp -s <(strip_csv part/results.csv) <(strip_csv whole/results.csv) ||
    fail "resumed results.csv differs from the uninterrupted one: $(diff <(strip_csv part/results.csv) <(strip_csv whole/results.csv) | head -n 5)"
cmp -s <(strip_jsonl part/results.jsonl) <(strip_jsonl whole/results.jsonl) ||
    fail "resumed results.jsonl differs from the uninterrupted one"

pass
