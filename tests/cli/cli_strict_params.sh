# No silent substitution (issue 19): a render warns, once and in one line, about a parameter its
# technique does not read and about a refinement that overrides the named preset's own (the
# image is what the parameters say); --quiet silences both. compare sweeps the cross product of
# the listed searching techniques and refinements, and refuses a list no technique reads.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
TINY=(--width 32 --height 24)

check "render: --steps on parallax warns in one line; --quiet silences it"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique parallax --steps 64 -o a.png
expect_rc 0
expect_one_line_stderr "hfr: warning: --steps has no effect on parallax (it applies to steep, pom, relief only)"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique parallax --steps 64 --quiet -o b.png
expect_rc 0
expect_stderr_empty
run "$HFR" render "$SCENE" "${TINY[@]}" --technique pom --tess-level 4 -o c.png
expect_rc 0
expect_one_line_stderr "--tess-level has no effect on pom (it applies to tessellation only)"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique pom --steps 16 --refine secant:3 -o d.png
expect_rc 0
expect_stderr_empty

check "render: steep --refine secant:3 is steep's search refined by secant:3, said and recorded"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique steep --refine secant:3 -o steep.png --exr steep.exr
expect_rc 0
expect_one_line_stderr "--refine secant:3 overrides steep's own refinement (none): this is pom's search, recorded as steep with refine secant:3"
grep -qa "technique=steep steps=8:32 refine=secant:3" steep.exr || fail "the EXR does not record steep with secant:3"
"$HFR" render "$SCENE" "${TINY[@]}" --technique pom --refine secant:3 -o pom.png >/dev/null
cmp -s steep.png pom.png || fail "steep with secant:3 differs from pom with secant:3"
run "$HFR" render "$SCENE" "${TINY[@]}" --technique steep --refine secant:3 --quiet -o steep2.png
expect_stderr_empty

check "compare: 2 techniques x 2 refinements x 2 steps x 2 angles = 16 rows"
run "$HFR" compare "$SCENE" "${TINY[@]}" --techniques pom,relief --refine secant:1,binary:4 \
    --steps 8,16 --angles 30,60 --quiet -o sweep
expect_rc 0
[ "$(tail -n +2 sweep/results.csv | wc -l)" -eq 16 ] || fail "expected 16 rows: $(cat sweep/results.csv)"
for t in pom relief; do
    for r in secant:1 binary:4; do
        for s in 8 16; do
            for a in 30 60; do
                grep -qF "|$a|$t|$s|$r||32x24," sweep/results.csv || fail "row $t $r $s $a missing"
            done
        done
    done
done
# pom with binary:4 renders relief's search: the same errors as relief with binary:4
pom=$(grep -F '|30|pom|8|binary:4||' sweep/results.csv | cut -d, -f13-21)
relief=$(grep -F '|30|relief|8|binary:4||' sweep/results.csv | cut -d, -f13-21)
[ "$pom" = "$relief" ] || fail "pom binary:4 ($pom) is not relief binary:4 ($relief)"

check "compare: a list no listed technique reads is a one-line error, nothing created"
run "$HFR" compare "$SCENE" "${TINY[@]}" --techniques parallax --refine binary:4 -o bad
expect_rc 2
expect_one_line_stderr "compare: --refine has no effect on --techniques parallax: it applies to steep, pom, relief only"
expect_no_file bad
run "$HFR" compare "$SCENE" "${TINY[@]}" --techniques exact --steps 8 -o bad
expect_rc 2
expect_one_line_stderr "--steps has no effect on --techniques exact"
expect_no_file bad
pass
