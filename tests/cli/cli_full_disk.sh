# A full disk (issue 17): every output is checked through its last write, fsync and close
# before the rename, so an output that runs out of room fails with exit 3 and one line naming
# it, leaves the previous file under its name and no temp file; compare appends a row only
# after its images, and a rerun redoes a configuration whose images are missing or cut short.
# The disk is a tmpfs sized from the files a first run makes, so the sizes follow the encoders.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
cli_init "$@"
SCENE=$(default_scene)
CMP=(compare "$SCENE" --techniques pom --steps 8,16 --width 96 --height 72 --images -q)

pages() { echo $(( ($(stat -c %s "$1") + 4095) / 4096 )); }
# images_of DIR STEPS NAMES...: the paths of one configuration's images in a results folder
images_of() { local d=$1 s=$2; shift 2; for n in "$@"; do ls "$d"/images/*-pom-secant1-s"$s"-*_"$n"; done; }
# same_images A B: both results folders hold the same image files, byte for byte
same_images()
{
    [ "$(ls "$1/images")" = "$(ls "$2/images")" ] || fail "other image files in $2: $(ls "$2/images")"
    for f in "$1"/images/*; do cmp -s "$f" "$2/images/$(basename "$f")" || fail "$2: $(basename "$f") differs"; done
}
rows() { echo $(($(wc -l <"$1/results.csv") - 1)) $(wc -l <"$1/results.jsonl"); }

check "the reference files: a render and a two-configuration compare with room to spare"
run "$HFR" render "$SCENE" --width 256 --height 192 -o ref.png --exr ref.exr -q
expect_rc 0
run "$HFR" "${CMP[@]}" -o ref_cmp
expect_rc 0
[ "$(rows ref_cmp)" = "2 2" ] || fail "reference compare rows: $(rows ref_cmp)"
[ "$(pages ref.png)" -ge 2 ] || fail "the reference PNG fits one page: nothing to cut short"

check "resume: a finished row whose images are cut short or gone gets them back, no new row"
cp -r ref_cmp cut
truncate -s 100 "$(images_of cut 8 error.png)"
rm "$(images_of cut 16 layer.png)"
run "$HFR" "${CMP[@]}" -o cut
expect_rc 0
[ "$(rows cut)" = "2 2" ] || fail "rows after the repair: $(rows cut)"
same_images ref_cmp cut

check "a file-size limit (ulimit -f) at half the PNG, no root needed: exit 3, the previous PNG kept"
mkdir -p fsz
run "$HFR" render "$SCENE" --width 32 --height 24 -o fsz/keep.png -q
expect_rc 0
before=$(md5sum <fsz/keep.png)
# env --default-signal: SIGXFSZ at its default (death) whatever the test's parent does with it
run bash -c 'ulimit -f "$1"; exec env --default-signal=XFSZ "$0" render "$2" --width 256 --height 192 -o fsz/keep.png -q' \
    "$HFR" $(( $(stat -c %s ref.png) / 2048 )) "$SCENE"
expect_rc 3
expect_one_line_stderr "fsz/keep.png: cannot write: File too large"
[ "$(md5sum <fsz/keep.png)" = "$before" ] || fail "the previous PNG changed"
expect_no_temps fsz

if ! { mkdir -p disk && mount -t tmpfs -o size=4m tmpfs disk 2>/dev/null; }; then
    note "skipped the full-disk checks: cannot mount a tmpfs here"
    pass
    exit 0
fi
trap 'umount "$SCRATCH/disk" 2>/dev/null || true' EXIT
# leave FREE_PAGES pages free on the tmpfs (a filler takes the rest)
leave_free() { rm -f disk/filler; head -c $(( ($(stat -f -c %a disk) - $1) * 4096 )) /dev/zero >disk/filler; }

check "room for the EXR, not the PNG: exit 3 naming the PNG, the previous PNG kept, no temp"
run "$HFR" render "$SCENE" --width 32 --height 24 -o disk/keep.png -q
expect_rc 0
before=$(md5sum <disk/keep.png)
leave_free $(( $(pages ref.exr) + $(pages ref.png) - 1 ))
run "$HFR" render "$SCENE" --width 256 --height 192 -o disk/keep.png --exr disk/big.exr -q
expect_rc 3
expect_one_line_stderr "disk/keep.png: cannot write: No space left on device"
[ "$(md5sum <disk/keep.png)" = "$before" ] || fail "the previous PNG changed"
expect_no_file disk/big.exr
expect_no_temps disk

check "no room for the EXR: exit 3 naming the EXR"
leave_free $(( $(pages ref.exr) - 1 ))
run "$HFR" render "$SCENE" --width 256 --height 192 -o disk/keep.png --exr disk/big.exr -q
expect_rc 3
expect_one_line_stderr "disk/big.exr" "No space left on device"
[ "$(md5sum <disk/keep.png)" = "$before" ] || fail "the previous PNG changed"
expect_no_file disk/big.exr
expect_no_temps disk

check "with room again the same render writes both, as on a roomy disk"
rm -f disk/filler
run "$HFR" render "$SCENE" --width 256 --height 192 -o disk/keep.png --exr disk/big.exr -q
expect_rc 0
cmp -s disk/keep.png ref.png || fail "the PNG differs from the reference"
expect_file disk/big.exr
rm -f disk/keep.png disk/big.exr

check "compare --images, room for the images and the CSV row, not the JSONL's: no row in either"
# the CSV's header page holds the row too; the empty JSONL needs a page of its own; the
# folder's lock file (.hfr-compare.lock, holding the PID) takes one more
free=2
for f in $(images_of ref_cmp 8 render.png error.exr error.png layer.png); do free=$((free + $(pages "$f"))); done
leave_free "$free"
run "$HFR" compare "$SCENE" --techniques pom --steps 8 --width 96 --height 72 --images -q -o disk/one
expect_rc 3
expect_one_line_stderr "disk/one/results.jsonl: cannot append: No space left on device"
[ "$(rows disk/one)" = "0 0" ] || fail "rows after the failure (csv, jsonl): $(rows disk/one)"
rm -rf disk/one

check "compare --images, no room for the second configuration's error.png: exit 3, its row not written"
# the results files and the lock file take a page each; the first configuration all four
# images, the second two
free=3
for f in $(images_of ref_cmp 8 render.png error.exr error.png layer.png) \
         $(images_of ref_cmp 16 render.png error.exr); do
    free=$((free + $(pages "$f")))
done
leave_free "$free"
run "$HFR" "${CMP[@]}" -o disk/cmp
expect_rc 3
expect_one_line_stderr "_error.png: cannot write: No space left on device"
[ "$(rows disk/cmp)" = "1 1" ] || fail "rows after the failure (csv, jsonl): $(rows disk/cmp)"
[ "$(ls disk/cmp/images | grep -c -- -pom-secant1-s16-)" -eq 2 ] || fail "images of the failed row: $(ls disk/cmp/images)"
expect_no_temps disk/cmp
expect_no_temps disk/cmp/images

check "compare rerun with room: the failed configuration redone, images whole, two rows"
rm -f disk/filler
run "$HFR" "${CMP[@]}" -o disk/cmp
expect_rc 0
[ "$(rows disk/cmp)" = "2 2" ] || fail "rows after the rerun: $(rows disk/cmp)"
[ "$(cut -d, -f1 disk/cmp/results.csv)" = "$(cut -d, -f1 ref_cmp/results.csv)" ] || fail "other rows"
same_images ref_cmp disk/cmp

pass
