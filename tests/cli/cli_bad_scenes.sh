#!/usr/bin/env bash
# Every bad scene in tests/data/scenes/bad/cases.tsv, and bad command lines: exit status 2, one
# line on stderr naming the problem, nothing on stdout, no output written anywhere.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"

BAD=$SRC/tests/data/scenes/bad
CASES=$BAD/cases.tsv
[ -s "$CASES" ] || fail "$CASES is missing or empty"

# The bad scenes' own output blocks point at out.png/out.exr next to the scene files.
expect_no_source_outputs()
{
    expect_no_file "$BAD/out.png"
    expect_no_file "$BAD/out.exr"
}
if [ -e "$BAD/out.png" ] || [ -e "$BAD/out.exr" ]; then
    fail "$BAD/out.png or out.exr exists before the test (left over by an earlier run?)"
fi

n=0
while IFS=$'\t' read -r file expected || [ -n "$file" ]; do
    [ -n "$file" ] || continue
    case $file in \#*) continue ;; esac
    [ -n "$expected" ] || fail "cases.tsv: no expected message for $file"
    [ -e "$BAD/$file" ] || fail "cases.tsv names $file, which does not exist in $BAD"
    check "bad scene $file -> exit 2, one line containing: $expected"
    run "$HFR" render "$BAD/$file" -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
    expect_rc 2
    expect_stdout_empty
    expect_one_line_stderr "$expected" "$file"
    expect_no_file "$SCRATCH/out.png"
    expect_no_file "$SCRATCH/out.exr"
    expect_no_temps "$SCRATCH"
    expect_no_source_outputs
    n=$((n + 1))
done <"$CASES"
[ "$n" -ge 1 ] || fail "cases.tsv held no cases"
echo "checked $n bad scenes"

# Without -o/--exr the scene's own output block (next to the scene) would be used.
for file in bad_technique.json missing_texture.json width_zero.json malformed_json.json; do
    check "bad scene $file without -o/--exr writes nothing next to the scene"
    run "$HFR" render "$BAD/$file"
    expect_rc 2
    expect_stdout_empty
    expect_one_line_stderr "$file"
    expect_no_source_outputs
    expect_no_temps "$BAD"
    [ -z "$(find "$SCRATCH" -maxdepth 1 \( -name '*.png' -o -name '*.exr' \))" ] ||
        fail "bad scene $file wrote an image into the current folder"
done

# Bad command lines. A good scene, so only the command line is at fault.
SCENE=$(default_scene)
bad_cli()
{
    local what=$1
    shift
    local -a expect=()
    while [ "$1" != "--" ]; do
        expect+=("$1")
        shift
    done
    shift
    check "$what -> exit 2, one line"
    run "$HFR" "$@"
    expect_rc 2
    expect_stdout_empty
    expect_one_line_stderr "${expect[@]}"
    expect_no_file "$SCRATCH/out.png"
    expect_no_file "$SCRATCH/out.exr"
}
bad_cli "--set camera.width=0" "camera.width" "(from the command line)" -- \
    render "$SCENE" --set camera.width=0 -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "--width followed by an option" "--width needs a value, got the option -o" -- \
    render "$(default_scene)" --width -o "$SCRATCH/out.png"
bad_cli "--set nonsense" "--set nonsense" -- \
    render "$SCENE" --set nonsense -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "--set =3 (empty key)" "--set =3" -- \
    render "$SCENE" --set =3 -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "--set camra.width=64 (unknown key)" "camra" -- \
    render "$SCENE" --set camra.width=64 -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "unknown option --bogus" "--bogus" -- \
    render "$SCENE" --bogus -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "option without its value (--width at the end)" "--width" -- \
    render "$SCENE" -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr" --width
bad_cli "missing scene argument" "no scene" -- \
    render -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "two scene arguments" "unexpected argument" -- \
    render "$SCENE" "$SCENE" -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "scene that does not exist" "$SCRATCH/no-such-scene.json" "No such file" -- \
    render "$SCRATCH/no-such-scene.json" -o "$SCRATCH/out.png" --exr "$SCRATCH/out.exr"
bad_cli "devices with an argument" "devices" -- devices extra

check "a scene that is a FIFO nobody writes, or a pipe (<(cat scene)): exit 2 at once, 'not a regular file'"
mkfifo "$SCRATCH/scene.fifo"
run timeout 20 "$HFR" render "$SCRATCH/scene.fifo" -o "$SCRATCH/out.png"
expect_rc 2
expect_one_line_stderr
expect_stderr_contains "a FIFO, not a regular file"
run timeout 20 bash -c 'exec "$0" render <(cat "$1") -o "$2"' "$HFR" "$(shipped_scene)" "$SCRATCH/out.png"
expect_rc 2
expect_stderr_contains "not a regular file"

check "a scene file over 4 MiB: exit 2, one line naming the limit, before parsing"
head -c $((4 * 1048576 + 1)) /dev/zero | tr '\0' ' ' >"$SCRATCH/big.json"
run "$HFR" render "$SCRATCH/big.json" -o "$SCRATCH/out.png"
expect_rc 2
expect_one_line_stderr
expect_stderr_contains "4194305 bytes, over the 4194304 bytes"

# Permission denied is the system refusing, not a bad file: exit 3 and the OS's words (a
# texture used to say "not an image file OpenImageIO can read", exit 2). root reads anything,
# so as root the commands run as nobody (setpriv), from a folder nobody may enter.
as_reader() { "$@"; }
if [ "$(id -u)" -eq 0 ]; then
    as_reader() { setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; }
fi
mkdir -p "$SCRATCH/denied"
cp "$(shipped_scene)" "$SCRATCH/denied/scene.json"
head -c 64 /dev/urandom >"$SCRATCH/denied/h.png"
chmod 000 "$SCRATCH/denied/scene.json" "$SCRATCH/denied/h.png"
chmod 777 "$SCRATCH/denied"
cat >"$SCRATCH/denied/ok.json" <<JSON
{"camera": {"position": [0, 2, 3], "look_at": [0, 0, 0], "width": 8, "height": 6},
 "material": {"height_map": "h.png"}}
JSON
chmod 644 "$SCRATCH/denied/ok.json"
if as_reader test -x "$HFR" && as_reader test -r "$SCRATCH/denied/ok.json"; then
    check "an unreadable scene: exit 3, one line, 'Permission denied'"
    run as_reader "$HFR" render "$SCRATCH/denied/scene.json" -o "$SCRATCH/denied/out.png"
    expect_rc 3
    expect_one_line_stderr "scene.json: cannot read scene: Permission denied"
    check "an unreadable texture: exit 3, one line naming the field, 'Permission denied'"
    run as_reader "$HFR" render "$SCRATCH/denied/ok.json" -o "$SCRATCH/denied/out.png"
    expect_rc 3
    expect_one_line_stderr "material.height_map: cannot read \"h.png\": Permission denied"
    expect_no_file "$SCRATCH/denied/out.png"
else
    note "skipped the permission checks: nobody cannot run $HFR or read the scratch folder"
fi
chmod 644 "$SCRATCH/denied/scene.json" "$SCRATCH/denied/h.png"

expect_no_source_outputs
expect_no_temps "$SCRATCH"
pass
