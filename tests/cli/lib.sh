# Shared helpers for the tests/cli/*.sh scripts (sourced, not run).
# Each script is called as: bash SCRIPT <hfr binary> <source root> <scratch dir>
# and starts with:   source "$(dirname "$0")/lib.sh"; cli_init "$@"
# After cli_init: $HFR, $SRC, $SCRATCH (emptied and created), cwd is $SCRATCH.
# run CMD... stores the exit status in $RC, stdout in $OUT_FILE, stderr in $ERR_FILE.

cli_init()
{
    if [ $# -ne 3 ]; then
        echo "usage: $0 <hfr binary> <source root> <scratch dir>" >&2
        exit 1
    fi
    HFR=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
    SRC=$(cd "$2" && pwd)
    SCRATCH=$3
    [ -x "$HFR" ] || { echo "FAIL: hfr binary $HFR is not executable" >&2; exit 1; }
    rm -rf "$SCRATCH"
    mkdir -p "$SCRATCH"
    SCRATCH=$(cd "$SCRATCH" && pwd)
    OUT_FILE=$SCRATCH/.stdout
    ERR_FILE=$SCRATCH/.stderr
    cd "$SCRATCH"
    # The tests see a plain pipe on stderr; a user's HFR_DEVICE/HFR_KERNEL_DIR must not leak in.
    unset HFR_DEVICE HFR_KERNEL_DIR
    # In an ASan build (-DHFR_SANITIZE=ON), PoCL's pthread device leaks LLVM state when it
    # compiles a kernel variant for a new work-group size (seen with PoCL 3.1 / LLVM 15, all
    # stacks inside libpocl/libLLVM worker threads). Suppress those, not hfr's own leaks.
    # OpenImageIO 2.4 also leaks one std::string (31 bytes) when libpng longjmps out of a
    # truncated PNG (docs/hardening.md); with fast unwinding only the string's own frames show,
    # and hfr's C code makes no std::string, so that frame names it.
    # Harmless in other builds; a caller's own LSAN_OPTIONS wins.
    if [ -z "${LSAN_OPTIONS:-}" ]; then
        printf '%s\n' 'leak:libpocl.so' 'leak:libpocl-devices-' 'leak:libLLVM' 'leak:libclang' \
            'leak:std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >::_M_assign' \
            >"$SCRATCH/.lsan.supp"
        export LSAN_OPTIONS="suppressions=$SCRATCH/.lsan.supp:print_suppressions=0"
    fi
}

check() { echo "check: $*"; }
note() { echo "note: $*"; }

fail()
{
    echo "FAIL: $*" >&2
    if [ -n "${LAST_CMD:-}" ]; then
        echo "  command: $LAST_CMD" >&2
        echo "  exit status: ${RC:-?}" >&2
        echo "  --- stdout ---" >&2
        sed 's/^/  | /' "$OUT_FILE" >&2 2>/dev/null || true
        echo "  --- stderr ---" >&2
        sed 's/^/  | /' "$ERR_FILE" >&2 2>/dev/null || true
    fi
    exit 1
}

# run CMD...: never aborts the script; sets RC.
run()
{
    LAST_CMD="$*"
    RC=0
    "$@" >"$OUT_FILE" 2>"$ERR_FILE" || RC=$?
}

expect_rc()
{
    [ "$RC" -eq "$1" ] || fail "expected exit status $1, got $RC"
}

expect_rc_nonzero()
{
    [ "$RC" -ne 0 ] || fail "expected a non-zero exit status, got 0"
}

expect_stdout_empty()
{
    [ ! -s "$OUT_FILE" ] || fail "expected empty stdout"
}

expect_stderr_empty()
{
    [ ! -s "$ERR_FILE" ] || fail "expected empty stderr"
}

# expect_one_line_stderr SUBSTRING...: stderr is exactly one newline-terminated line holding
# every SUBSTRING (fixed strings).
expect_one_line_stderr()
{
    local lines
    lines=$(wc -l <"$ERR_FILE")
    [ "$lines" -eq 1 ] || fail "expected exactly one line on stderr, got $lines"
    [ "$(tail -c 1 "$ERR_FILE" | od -An -c | tr -d ' ')" = '\n' ] ||
        fail "stderr line does not end in a newline"
    local s
    for s in "$@"; do
        grep -qF -- "$s" "$ERR_FILE" || fail "stderr does not contain: $s"
    done
}

expect_stderr_contains()
{
    local s
    for s in "$@"; do
        grep -qF -- "$s" "$ERR_FILE" || fail "stderr does not contain: $s"
    done
}

expect_stdout_exactly()
{
    local want
    want=$(printf '%s\n' "$@")
    [ "$(cat "$OUT_FILE")" = "$want" ] || fail "stdout is not exactly: $(printf '%s | ' "$@")"
    [ "$(wc -l <"$OUT_FILE")" -eq $# ] || fail "stdout has extra or missing newlines"
}

expect_file() { [ -f "$1" ] && [ -s "$1" ] || fail "expected file $1 to exist and be non-empty"; }
expect_no_file() { [ ! -e "$1" ] || fail "did not expect $1 to exist"; }

# expect_no_temps DIR: no atomic-write leftovers (.name.tmp-*) in DIR.
expect_no_temps()
{
    local left
    left=$(find "$1" -maxdepth 1 -name '.*.tmp-*' -print)
    [ -z "$left" ] || fail "leftover temp files in $1: $left"
}

# image_size FILE -> "WxH"
image_size()
{
    oiiotool --info "$1" | sed -n 's/^.*: *\([0-9][0-9]*\) x *\([0-9][0-9]*\),.*$/\1x\2/p' | head -n 1
}

expect_image_size()
{
    local got
    got=$(image_size "$1")
    [ "$got" = "$2" ] || fail "$1: expected size $2, got '${got}'"
}

# The scene most tests render: the frozen copy of the default scene with its own small textures
# (tests/data/reference/), so that regenerating assets/ does not break or slow unrelated tests.
default_scene() { echo "$SRC/tests/data/reference/default_scene.json"; }
# The scene shipped to users (smoke-tested in cli_render_default.sh).
shipped_scene() { echo "$SRC/assets/scenes/default.json"; }

pass() { echo "PASS: $(basename "$0")"; }
