# hfr compare with tessellation: --tess-level / --tess-pixels give one row each, keyed and
# labelled by the item; the schema-2 cost columns are filled; the uv error against the exact
# reference falls from level 8 to level 64 on the sine map (linear facets: ~4x per doubling).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
VIEW=(--width 48 --height 36 --maps sine --angles 45)

# field JSONL_FILE KEY_PART NAME: a field of the JSONL row whose config contains KEY_PART
field()
{
    grep -F "$2" "$1" | sed -n "s/.*\"$3\":\"\{0,1\}\([^,\"}]*\)\"\{0,1\}[,}].*/\1/p"
}

check "bad tessellation lists: one-line errors, exit status 2, nothing created"
for bad in "--tess-level 0" "--tess-level 8,,64" "--tess-pixels 0" "--tess-pixels x"; do
    # shellcheck disable=SC2086 # the option and its value are two words
    run "$HFR" compare "$SCENE" --techniques tessellation $bad -o out
    expect_rc 2
    expect_one_line_stderr "${bad%% *}"
    expect_no_file out
done
run "$HFR" compare "$SCENE" --techniques pom --tess-level 8 -o out
expect_rc 2
expect_one_line_stderr "--tess-level has no effect on --techniques pom: it applies to tessellation only"
expect_no_file out

check "two levels, one pixel target and pom: one row each, keys and the tess column"
run "$HFR" compare "$SCENE" "${VIEW[@]}" --techniques tessellation,pom --tess-level 8,64 \
    --tess-pixels 2 --steps 8 -o out
expect_rc 0
expect_stdout_exactly out/results.csv out/results.jsonl
expect_stderr_contains "[1/4]" "[4/4]" "|45|tessellation|||level:64|48x36: rms"
[ "$(wc -l <out/results.csv)" -eq 5 ] || fail "expected a header and 4 rows: $(cat out/results.csv)"
[ "$(wc -l <out/results.jsonl)" -eq 4 ] || fail "expected 4 JSONL rows"
for item in level:8 level:64 pixels:2; do
    grep -qF "$SCENE|sine|45|tessellation|||$item|48x36,$SCENE,sine,45,tessellation,,,48,36," out/results.csv ||
        fail "no $item row: $(cat out/results.csv)"
    [ "$(field out/results.jsonl "|$item|" tess)" = "$item" ] || fail "$item: tess field"
    [ "$(field out/results.jsonl "|$item|" triangles)" -gt 0 ] || fail "$item: no micro-triangles"
done
[ "$(field out/results.jsonl "|level:8|" triangles)" -le 128 ] || fail "level 8 has more than 8 x 8 x 2 triangles"
grep -qF "$SCENE|sine|45|pom|8|secant:1||48x36," out/results.csv || fail "pom row missing"
[ "$(field out/results.jsonl "|pom|" tess)" = "" ] || fail "pom's tess field is not empty"
[ "$(field out/results.jsonl "|pom|" triangles)" = "0" ] || fail "pom has triangles"
# cost columns: memory above zero, the frame's kernels at least the technique's own
for part in level:64 pom; do
    awk -v mb="$(field out/results.jsonl "|$part|" device_mb)" -v k="$(field out/results.jsonl "|$part|" kernel_ms)" \
        -v f="$(field out/results.jsonl "|$part|" frame_ms)" 'BEGIN { exit !(mb > 0 && f >= k && k > 0) }' ||
        fail "$part: device_mb, kernel_ms, frame_ms out of order: $(grep -F "|$part|" out/results.jsonl)"
done

check "the error falls from level 8 to level 64"
rms8=$(field out/results.jsonl "|level:8|" rms_uv_texels)
rms64=$(field out/results.jsonl "|level:64|" rms_uv_texels)
note "rms: level 8 $rms8 texels, level 64 $rms64 texels"
awk -v a="$rms8" -v b="$rms64" 'BEGIN { exit !(b > 0 && b * 4 < a) }' ||
    fail "level 64 ($rms64 texels) is not well below level 8 ($rms8 texels)"

check "a schema-1 results.csv (no tess columns) is refused, untouched"
mkdir old
head -n 1 out/results.csv | sed 's/,tess,triangles,device_mb,frame_ms$//' >old/results.csv
cp old/results.csv old.csv
run "$HFR" compare "$SCENE" "${VIEW[@]}" --techniques tessellation --tess-level 8 -o old
expect_rc 2
expect_one_line_stderr "columns differ" "schema 2"
cmp -s old.csv old/results.csv || fail "the old results.csv was changed"

pass
