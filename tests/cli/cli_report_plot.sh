# bench/accuracy/plot.py on the synthetic results: the three plots (and one per map) are valid
# PNGs, the same bytes twice, and hfr report embeds them; a missing or bad results file is a
# clear non-zero exit. Skipped with a note where Debian's python3 lacks matplotlib/numpy
# (.ci/quickstart installs python3-matplotlib python3-numpy, so CI runs it).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

# embedded PNG PAGE: the page holds PNG's bytes as a data: URI (a pattern file: a plot's
# base64 is longer than an argument may be).
embedded()
{
    { printf 'data:image/png;base64,'; base64 -w0 "$1"; printf '"'; } >"$SCRATCH/.pattern"
    grep -qFf "$SCRATCH/.pattern" "$2"
}
PY=/usr/bin/python3
PLOT=$SRC/bench/accuracy/plot.py
FIXTURE=$SRC/tests/data/results

if ! "$PY" -c 'import matplotlib, numpy' >/dev/null 2>&1; then
    note "$PY lacks matplotlib or numpy (apt-get install python3-matplotlib python3-numpy): skipped"
    pass
    exit 0
fi

check "plot.py writes valid PNGs"
run "$PY" "$PLOT" "$FIXTURE" --out plots
expect_rc 0
for name in rms_vs_fetches rms_vs_fetches_sine rms_vs_fetches_bricks layer_errors_vs_steps error_vs_angle; do
    expect_file "plots/$name.png"
    oiiotool --info "plots/$name.png" | grep -qE ' [0-9]+ x +[0-9]+, [34] channel, uint8 png' ||
        fail "plots/$name.png is not a valid PNG: $(oiiotool --info "plots/$name.png" 2>&1)"
    grep -qF "plots/$name.png" "$OUT_FILE" || fail "plots/$name.png not listed on stdout"
done
[ "$(ls plots | wc -l)" -eq 5 ] || fail "unexpected files in plots/: $(ls plots)"
if grep -aq 'Matplotlib version' plots/*.png; then fail "the PNGs carry the matplotlib version"; fi

check "the same results give the same bytes"
run "$PY" "$PLOT" "$FIXTURE" --out again
expect_rc 0
for f in plots/*.png; do
    cmp -s "$f" "again/$(basename "$f")" || fail "$f differs between two runs"
done

check "hfr report embeds the plots"
mkdir study
cp "$FIXTURE"/results.csv study/
cp -r plots study/plots
run "$HFR" report study -o report.html
expect_rc 0
expect_stderr_empty
for f in plots/*.png; do
    embedded "$f" report.html || fail "$f is not embedded"
done

check "a plot whose columns are absent is skipped with a note"
mkdir partial
sed '1s/,layer_error_pct,/,layer_pct,/' "$FIXTURE"/results.csv >partial/results.csv
run "$PY" "$PLOT" partial
expect_rc 0
expect_stderr_contains "layer_errors_vs_steps: needs layer_error_pct"
expect_file partial/plots/rms_vs_fetches.png
expect_no_file partial/plots/layer_errors_vs_steps.png

check "a missing or malformed results file: non-zero, one clear message"
run "$PY" "$PLOT" nowhere
expect_rc_nonzero
expect_one_line_stderr "nowhere/results.csv: cannot read"
mkdir bad
echo 'config,scene' >bad/results.csv
run "$PY" "$PLOT" bad
expect_rc_nonzero
expect_one_line_stderr "missing column 'map'"
expect_no_file bad/plots

check "one series per technique and refinement, titles naming them (issue 19)"
run "$PY" "$PLOT" "$FIXTURE" --out legends --legends
expect_rc 0
# the fixture: steep none, pom secant:1 and secant:2, relief binary:2 and binary:6, on the sine
# and bricks maps at 30 and 60 degrees: every panel of the step and fetch plots has all five
for plot in layer_errors_vs_steps rms_vs_fetches; do
    panels=$(grep -c "^legend $plot.png: " "$OUT_FILE" || true)
    [ "$panels" -eq 4 ] || fail "$plot: $panels panels, expected one per map and view (4)"
    grep "^legend $plot.png: " "$OUT_FILE" | while IFS= read -r line; do
        for series in "steep none" "pom secant:1" "pom secant:2" "relief binary:2" "relief binary:6"; do
            case "$line" in *": $series;"* | *"; $series;"* | *"; $series") ;;
                *) fail "$plot: a panel lacks the series '$series': $line" ;; esac
        done
        case "$line" in *"pom, relief, steep by refinement"* | *"steep, pom, relief by refinement"*) ;;
            *) fail "$plot: the title does not name the techniques and refinement: $line" ;; esac
    done
done
pass
