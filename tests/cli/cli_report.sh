# hfr report: one self-contained page from the synthetic results in tests/data/results/ (rows,
# escaped text, every PNG embedded, no external reference); absent plots and a torn last line
# are notes; a missing folder or file, a malformed results.csv or an unwritable output is one
# line, exit 2 or 3, and no output file.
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
FIXTURE=$SRC/tests/data/results

check "the fixture gives one page, its path on stdout, nothing on stderr"
run "$HFR" report "$FIXTURE" -o report.html
expect_rc 0
expect_stdout_exactly report.html
expect_stderr_empty
expect_file report.html
expect_no_temps .

check "the page holds every row, the summary, and the configuration"
rows=$(grep -c '<td>cpu-haswell-Intel(R) Xeon(R) CPU</td></tr>' report.html || true)
[ "$rows" -eq 49 ] || fail "expected 49 result rows in the page, got $rows"
grep -qF '<td class="n">0.0606</td>' report.html || fail "the relief 8 binary:6 RMS of sine at 30 degrees is missing"
grep -qF '<td>pom 8 secant:2</td>' report.html || fail "the summary's cheapest configuration is missing"
grep -qF '<code>64x48</code> pixels' report.html || fail "the image size is missing"
grep -qF '(256 &times; 256 texels)' report.html || fail "the map size is missing"

check "text from the results is escaped"
grep -qF 'relief &lt;demo&gt;, &quot;v1&quot;' report.html || fail "the scene name is not escaped"
if grep -qF 'relief <demo>' report.html; then fail "raw < from the results in the page"; fi

check "every PNG is embedded, byte for byte, and nothing outside the page is referenced (one inline script)"
n=$(grep -o 'data:image/png;base64,' report.html | wc -l)
[ "$n" -eq 8 ] || fail "expected 8 embedded PNGs (1 plot, 1 grid, 6 heat maps, layer masks and renders), got $n"
for png in "$FIXTURE"/plots/*.png "$FIXTURE"/grids/*.png "$FIXTURE"/images/*.png; do
    embedded "$png" report.html || fail "$png is not embedded"
done
# one inline script (the table's sorting), none loaded from anywhere
[ "$(grep -c '<script' report.html)" -eq 1 ] && grep -qF '<script>' report.html || fail "expected one inline <script>"
if grep -qiE 'https?://|src="[^d]|href="[^#]|<script[^>]|<link' report.html; then
    fail "the page references something outside itself: $(grep -oiE 'https?://[^"]*|src="[^d][^"]*|href="[^#][^"]*' report.html | head -3)"
fi
grep -qF 'No images for this configuration' report.html || fail "a worst case without images is not said"

check "the same results give the same page"
run "$HFR" report "$FIXTURE" -o again.html -q
expect_rc 0
cmp -s report.html again.html || fail "two reports of the same folder differ"

check "without plots/: the page says how to make them, and so does a note on stderr"
mkdir noplots
cp -r "$FIXTURE"/results.csv "$FIXTURE"/images noplots/
run "$HFR" report noplots
expect_rc 0
expect_stdout_exactly noplots/report.html
expect_stderr_contains "note: no plots in noplots/plots/" "bench/accuracy/plot.py noplots"
grep -qF 'No plots:' noplots/report.html || fail "the page does not say the plots are absent"
grep -qF 'No technique grids' noplots/report.html || fail "the page does not say the grids are absent"
check "a .png that is not a PNG is skipped with a note"
mkdir noplots/grids
echo "not an image" >noplots/grids/bogus.png
run "$HFR" report noplots -o skipped.html
expect_rc 0
expect_stderr_contains "note: skipped noplots/grids/bogus.png: not a PNG file"
n=$(grep -o 'data:image/png;base64,' skipped.html | wc -l)
[ "$n" -eq 6 ] || fail "expected the 6 heat maps, layer masks and renders only, got $n images"
run "$HFR" report noplots -o quiet.html --quiet
expect_rc 0
expect_stderr_empty

check "a torn last line (an interrupted compare) is ignored with a note"
mkdir torn
cp "$FIXTURE"/results.csv torn/
printf '%s' 'x|sine|30|pom|64|secant:1|64x48,x,sine,30,pom,64,secant:1,64,48,256,256,29' >>torn/results.csv
run "$HFR" report torn -o torn.html
expect_rc 0
expect_stderr_contains "ignored the torn last line"
grep -qF '49 rows (a torn last line was ignored)' torn.html || fail "the page does not count 49 rows"

check "a missing folder, a folder without results.csv: exit 3, one line, no output"
run "$HFR" report nowhere -o out.html
expect_rc 3
expect_one_line_stderr "nowhere" "does not exist"
expect_no_file out.html
mkdir empty
run "$HFR" report empty -o out.html
expect_rc 3
expect_one_line_stderr "empty/results.csv" "no results.csv"
expect_no_file out.html

check "a malformed results.csv: exit 2, one line naming the problem, an older page kept"
mkdir bad
sed '1s/,fetches_mean,/,fetches_avg,/' "$FIXTURE"/results.csv >bad/results.csv
echo "old page" >bad/report.html
run "$HFR" report bad
expect_rc 2
expect_one_line_stderr "bad/results.csv" 'missing column "fetches_mean"'
[ "$(cat bad/report.html)" = "old page" ] || fail "the older page was replaced"
expect_no_temps bad
head -n 3 "$FIXTURE"/results.csv >bad/results.csv
echo 'k,s,m,30,pom' >>bad/results.csv
run "$HFR" report bad -o bad.html
expect_rc 2
expect_one_line_stderr "bad/results.csv:4: 5 fields, the header has 26"
expect_no_file bad.html
head -n 1 "$FIXTURE"/results.csv >bad/results.csv
run "$HFR" report bad -o bad.html
expect_rc 2
expect_one_line_stderr "no result rows"
expect_no_file bad.html

check "an unwritable output: exit 3, one line"
run "$HFR" report "$FIXTURE" -o "$FIXTURE/results.csv/report.html"
expect_rc 3
expect_one_line_stderr "results.csv" "is not a folder"
run "$HFR" report "$FIXTURE" -o empty
expect_rc 3
expect_one_line_stderr "is a folder"

check "an output that is the results it reports (-o DIR/results.csv): exit 2, one line, the csv untouched"
cp -r "$FIXTURE" "$SCRATCH/own"
run "$HFR" report "$SCRATCH/own" -o "$SCRATCH/own/results.csv"
expect_rc 2
expect_one_line_stderr "never replaces an input"
cmp -s "$FIXTURE/results.csv" "$SCRATCH/own/results.csv" || fail "results.csv was changed"

check "bad arguments: exit 2, one line"
run "$HFR" report
expect_rc 2
expect_one_line_stderr "RESULTS_DIR is required"
run "$HFR" report "$FIXTURE" --bogus
expect_rc 2
expect_one_line_stderr "unknown option --bogus"
run "$HFR" report "$FIXTURE" -o
expect_rc 2
expect_one_line_stderr "-o needs a value"
run "$HFR" report --help
expect_rc 0
grep -qF 'usage: hfr report RESULTS_DIR' "$OUT_FILE" || fail "no usage"
check "worst cases: heat maps zoomed (nearest) to about 640 px, the colour bar's clip said, layer masks shown"
# the fixture's images are 4 x 3: a whole multiple, 160 times, keeps their pixels square
[ "$(grep -o '<figure class="case"><img alt="[^"]*" width="640"' report.html | wc -l)" -eq 6 ] ||
    fail "expected 6 worst-case images 640 px wide: $(grep -o '<figure class="case"><img alt="[^"]*"[^s]*' report.html)"
grep -qF 'image-rendering:pixelated' report.html || fail "images are not drawn nearest-neighbour"
grep -qF 'alt="layer errors (white: off by more than 1 texel)"' report.html || fail "the layer mask is not shown"
# the fixture has no EXR beside its heat maps, so its p99 is not known; the max is the row's
grep -qF 'colour bar clipped at max(1, p99) (p99 not recorded); max = 56.2<' report.html ||
    fail "the heat map's caption does not say where its colour bar clips"

pass
