# hfr report in a real browser (issue 19): Debian's chromium, headless, opens the page of a
# small compare --images and a probe page reads it back through an iframe: every plot and
# worst-case image decodes and shows at a non-zero size (heat maps zoomed nearest-neighbour),
# the results table sorts by a header click (numbers as numbers, then descending on a second
# click) and by #sort= on load, the filter box hides rows, and the page is no wider than its
# window. .ci/quickstart installs chromium and sets HFR_REQUIRE_BROWSER=1, so CI fails without
# it; run elsewhere without chromium, the test is skipped (exit 77, ctest SKIP_RETURN_CODE).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)

BROWSER=$(command -v chromium || true)
if [ -z "$BROWSER" ]; then
    [ "${HFR_REQUIRE_BROWSER:-0}" = 1 ] && fail "chromium is not installed (apt-get install chromium)"
    note "no chromium (apt-get install chromium): skipped"
    exit 77
fi

check "a small compare with images, and its report"
run "$HFR" compare "$SCENE" --techniques steep,pom --steps 16,4 --refine none,secant:1 --angles 30,60 \
    --width 32 --height 24 --images -q -o study
expect_rc 0
if /usr/bin/python3 -c 'import matplotlib, numpy' >/dev/null 2>&1; then
    run /usr/bin/python3 "$SRC/bench/accuracy/plot.py" study
    expect_rc 0
else
    cp -r "$SRC/tests/data/results/plots" study/plots # plot.py needs matplotlib
fi
run "$HFR" report study
expect_rc 0
expect_file study/report.html

# The probe: two views of the page (one as it opens, one opened #sort=fetches_mean:desc) in
# 1000-px frames; it clicks and types as a reader would and writes what it saw into #out.
cat >probe.html <<'HTML'
<!DOCTYPE html><html><body>
<iframe id="a" src="study/report.html" width="1000" height="800"></iframe>
<iframe id="b" src="study/report.html#sort=fetches_mean:desc" width="1000" height="800"></iframe>
<pre id="out">the probe did not run</pre>
<script>
var loaded = 0;
function column(d, name) {
  var heads = d.querySelectorAll('#results-table thead th'), i = 0;
  for (; i < heads.length; i++) if (heads[i].getAttribute('data-column') === name) break;
  return {head: heads[i], values: Array.prototype.filter.call(
      d.querySelectorAll('#results-table tbody tr'), function (r) { return !r.hidden; })
      .map(function (r) { return r.cells[i].textContent; })};
}
function probe() {
  var a = document.getElementById('a').contentDocument, b = document.getElementById('b').contentDocument;
  var out = [];
  a.querySelectorAll('figure img').forEach(function (img) {
    out.push('img ' + img.closest('figure').className + ' ' + img.naturalWidth + ' ' + img.naturalHeight +
             ' ' + img.clientWidth + ' ' + img.clientHeight);
  });
  a.querySelectorAll('figure.case figcaption').forEach(function (c) { out.push('caption ' + c.textContent); });
  out.push('file ' + column(a, 'rms_uv_texels').values.join(' '));
  column(a, 'rms_uv_texels').head.click();
  out.push('click1 ' + column(a, 'rms_uv_texels').values.join(' '));
  column(a, 'rms_uv_texels').head.click();
  out.push('click2 ' + column(a, 'rms_uv_texels').values.join(' '));
  out.push('hash ' + column(b, 'fetches_mean').values.join(' '));
  var box = a.getElementById('results-filter');
  box.value = 'steep';
  box.dispatchEvent(new Event('input'));
  out.push('filter ' + column(a, 'technique').values.join(' '));
  out.push('shown ' + a.getElementById('results-shown').textContent);
  out.push('page ' + a.documentElement.scrollWidth + ' ' + a.documentElement.clientWidth);
  document.getElementById('out').textContent = out.join('\n');
}
['a', 'b'].forEach(function (id) {
  document.getElementById(id).addEventListener('load', function () { if (++loaded === 2) probe(); });
});
</script></body></html>
HTML

check "headless chromium opens the page"
# file:// frames are other origins unless --allow-file-access-from-files; --virtual-time-budget
# lets the page load and the probe run before the DOM is dumped.
run timeout 120 "$BROWSER" --headless --disable-gpu --no-sandbox --allow-file-access-from-files \
    --virtual-time-budget=10000 --dump-dom "file://$SCRATCH/probe.html"
expect_rc 0
sed -n '/<pre id="out">/,/<\/pre>/p' "$OUT_FILE" | sed 's/^<pre id="out">//; s/<\/pre>$//' >seen.txt
grep -q '^page ' seen.txt || fail "the probe did not run: $(head -c 300 seen.txt)"
values() { grep "^$1 " seen.txt | cut -d' ' -f2- | tr ' ' '\n'; }

check "every plot and image decodes and shows; heat maps zoomed with square pixels"
[ "$(grep -c '^img plot ' seen.txt)" -ge 1 ] || fail "no plot in the page"
[ "$(grep -c '^img case ' seen.txt)" -eq 18 ] ||
    fail "expected 18 worst-case images (6 configurations x error, layer, render): $(grep -c '^img case ' seen.txt)"
while read -r _ cls nw nh cw ch; do
    [ "$nw" -gt 0 ] && [ "$nh" -gt 0 ] && [ "$cw" -gt 0 ] && [ "$ch" -gt 0 ] ||
        fail "a $cls image does not show: natural ${nw}x$nh, shown ${cw}x$ch"
    if [ "$cls" = case ]; then
        [ $((cw % nw)) -eq 0 ] && [ $((cw / nw)) -ge 2 ] || fail "a heat map is not zoomed by a whole factor: $nw -> $cw px"
    fi
done < <(grep '^img ' seen.txt)
grep -q '^caption uv error (texels); colour bar clipped at \(p99 = [0-9.e+-]*\|1 (p99 = [0-9.e+-]* is under it)\); max = [0-9.e+-]*$' seen.txt ||
    fail "no heat-map caption with the colour bar's clip and the max: $(grep '^caption' seen.txt | head -2)"
grep -q '^caption layer errors' seen.txt || fail "no layer mask shown"

check "a header click sorts the table by its numbers, a second click descending"
[ "$(values file | wc -l)" -eq 16 ] || fail "expected 16 rows (2 angles x 2 techniques x 2 steps x 2 refinements): $(values file | wc -l)"
values file | sort -g -c 2>/dev/null && values file | sort -g -r -c 2>/dev/null &&
    fail "the file's rows are already in order: the sort would not be tested"
values click1 | sort -g -c || fail "not ascending after one click: $(values click1 | tr '\n' ' ')"
values click2 | sort -g -r -c || fail "not descending after a second click: $(values click2 | tr '\n' ' ')"
[ "$(values click1 | sort -g)" = "$(values file | sort -g)" ] || fail "sorting lost or changed rows"

check "#sort=COLUMN:desc sorts on load"
values hash | sort -g -r -c || fail "#sort=fetches_mean:desc did not sort: $(values hash | tr '\n' ' ')"
[ "$(values hash | sort -g | uniq | wc -l)" -gt 1 ] || fail "fetches_mean has one value: the check means nothing"

check "the filter box keeps only the rows holding its words"
[ "$(values filter | sort -u)" = steep ] || fail "filter 'steep' left: $(values filter | sort -u | tr '\n' ' ')"
grep -qx 'shown 8 of 16 rows' seen.txt || fail "the row count is not said: $(grep '^shown' seen.txt)"

check "the page is no wider than its 1000-px window (the table scrolls in its own box)"
read -r _ scroll client < <(grep '^page ' seen.txt)
[ "$scroll" -le "$client" ] || fail "the page is ${scroll} px wide in a ${client}-px window"
pass
