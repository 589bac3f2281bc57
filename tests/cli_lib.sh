# tests/cli_lib.sh - what the command-line tests share; sourced (". FILE")
# by tests/test_cli.sh, test_validate_cli.sh, test_sweep_cli.sh,
# test_report_cli.sh and test_report_render.sh, each from its own directory:
# . "$(dirname "$0")/cli_lib.sh"
#
# The tests run arwalloc ($BIN) with its stdout in $T/out, its stderr in
# $T/err and its exit status in $status, count the checks that pass and
# fail, and end with finish (the summary line and the exit status).

SCRIPT=$(basename "$0")

# args_bin "$@": the script's one argument, /path/to/arwalloc, as $BIN
# (made absolute, and it must be executable); python3 must be there.
# args_bin_src "$@": its two, /path/to/arwalloc /path/to/source, as $BIN and
# $SRC (made absolute); python3 must be there.  Otherwise: exit 2, with the
# usage line or what is missing on stderr.
args_bin() {
    usage_unless 1 "/path/to/arwalloc" $#
    BIN=$1
    case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
    if [ ! -x "$BIN" ]; then
        echo "$SCRIPT: '$BIN' is not an executable" >&2
        exit 2
    fi
    need_python
}
# shellcheck disable=SC2034 # SRC is for the sourcing script
args_bin_src() {
    usage_unless 2 "/path/to/arwalloc /path/to/source" $#
    BIN=$1
    SRC=$2
    case $BIN in /*) ;; *) BIN=$(pwd)/$BIN ;; esac
    case $SRC in /*) ;; *) SRC=$(pwd)/$SRC ;; esac
    need_python
}
usage_unless() { # COUNT USAGE N
    if [ "$3" -ne "$1" ]; then
        echo "usage: sh tests/$SCRIPT $2" >&2
        exit 2
    fi
}
need_python() {
    command -v python3 >/dev/null 2>&1 || { echo "$SCRIPT: python3 not found" >&2; exit 2; }
}

# temp_dir NAME: a new temporary directory $T (removed at exit, read-only
# parts too); a signal ends the script with status 2.
temp_dir() {
    T=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || exit 2
    trap 'chmod -R u+w "$T" 2>/dev/null; rm -rf "$T"' EXIT
    trap 'exit 2' HUP INT TERM
}

passed=0
failed=0

# pass; fail WHAT [DETAIL...]: one check passed / failed (the failure and
# its details are printed).
pass() { passed=$((passed + 1)); }
fail() {
    failed=$((failed + 1))
    printf 'FAIL: %s\n' "$1"
    shift
    for line in "$@"; do
        printf '      %s\n' "$line"
    done
}

# run_in DIR ARGS...: runs arwalloc in DIR; stdout in $T/out, stderr in
# $T/err, exit status in $status.
run_in() {
    run_dir=$1
    shift
    (cd "$run_dir" && exec "$BIN" "$@") >"$T/out" 2>"$T/err"
    status=$?
}

# fresh_dir: an empty working directory $W.
fresh_dir() {
    W=$T/work
    rm -rf "$W"
    mkdir "$W"
}

# failed_as NAME STATUS MESSAGE: true when the last run exited with STATUS,
# with exactly MESSAGE on stderr and nothing on stdout; else the check fails.
failed_as() {
    printf '%s\n' "$3" >"$T/want_err"
    if [ "$status" -ne "$2" ]; then
        fail "$1: exit status $status, expected $2" "stderr: $(cat "$T/err")"
    elif ! cmp -s "$T/err" "$T/want_err"; then
        fail "$1: wrong stderr" "got:      $(cat "$T/err")" "expected: $3"
    elif [ -s "$T/out" ]; then
        fail "$1: stdout is not empty" "$(head -c 200 "$T/out")"
    else
        return 0
    fi
    return 1
}

# expect_err NAME STATUS MESSAGE: the last run failed as failed_as says.
expect_err() {
    if failed_as "$@"; then
        pass
    fi
}

# check_failure NAME STATUS MESSAGE: that, and nothing was left in $W.
check_failure() {
    if ! failed_as "$@"; then
        return
    fi
    if [ -n "$(ls -A "$W")" ]; then
        fail "$1: files were left behind" "$(ls -A "$W")"
    else
        pass
    fi
}

# refuse CMD NAME STATUS MESSAGE ARGS...: 'arwalloc CMD ARGS' fails as
# check_failure says, with exactly "arwalloc CMD: MESSAGE", in a fresh $W:
# once as given and once with -o out.txt in front.
refuse() {
    refuse_cmd=$1
    refuse_name=$2
    refuse_status=$3
    refuse_msg="arwalloc $1: $4"
    shift 4
    fresh_dir
    run_in "$W" "$refuse_cmd" "$@"
    check_failure "$refuse_name" "$refuse_status" "$refuse_msg"
    fresh_dir
    run_in "$W" "$refuse_cmd" -o out.txt "$@"
    check_failure "$refuse_name (with -o)" "$refuse_status" "$refuse_msg"
}

# ok NAME ARGS...: arwalloc ARGS succeeds in a fresh $W with an empty stderr.
ok() {
    ok_name=$1
    shift
    fresh_dir
    run_in "$W" "$@"
    if [ "$status" -ne 0 ]; then
        fail "$ok_name: exit status $status" "stderr: $(cat "$T/err")"
        return 1
    elif [ -s "$T/err" ]; then
        fail "$ok_name: stderr is not empty" "$(cat "$T/err")"
        return 1
    fi
    pass
    return 0
}

# listing DIR: every name under DIR, hidden ones too (a temporary file or
# directory left behind shows), each file with its checksum; one a line.
listing() {
    (cd "$1" && find . -print | LC_ALL=C sort | while IFS= read -r f; do
        if [ -f "$f" ] && [ ! -L "$f" ]; then
            printf '%s %s\n' "$f" "$(cksum <"$f")"
        else
            printf '%s\n' "$f"
        fi
    done)
}

# unchanged NAME DIR BEFORE: the listing of DIR is still the one in the file
# BEFORE (made with listing before the run); else the check fails.
unchanged() {
    listing "$2" >"$T/listing_now"
    if cmp -s "$3" "$T/listing_now"; then
        pass
    else
        fail "$1: $2 changed" "$(diff "$3" "$T/listing_now" | head -6)"
    fi
}

# py_check NAME SCRIPT ARGS...: a python3 check; a non-zero exit is a
# failure, with its output ($T/py).
py_check() {
    py_name=$1
    shift
    if python3 -c "$@" >"$T/py" 2>&1; then
        pass
    else
        fail "$py_name" "$(cat "$T/py")"
    fi
}

# finish: the summary line; its status is the script's (0: no check failed).
finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}
