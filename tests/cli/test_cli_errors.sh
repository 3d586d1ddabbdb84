#!/usr/bin/env bash
# test_cli_errors.sh - the kinhls error paths of docs/errors.md that no command's own script
# checks: each bad invocation exits 2 with its message on stderr and prints nothing on stdout
# (SPEC 3.2). One line per check, stop at the first failure.
# Usage: tests/cli/test_cli_errors.sh path/to/kinhls
set -u
K=${1:?usage: $0 path/to/kinhls}
. "$(dirname "$0")/lib.sh"

# refused TEXT ARGS...: exit 2, TEXT (a fixed string) on stderr, stdout empty
refused() {
    local text=$1
    shift
    run "0 0 0 0 0 0
" "$@"
    [ $rc -eq 2 ] && grep -qF -- "$text" "$T/err" && [ ! -s "$T/out" ] \
        && pass "kinhls $*: exit 2, '$text'" || fail "kinhls $* (rc $rc)"
}

# every command
refused "no command given"
refused "unknown command 'bogus'" bogus
refused "unknown option '--in' before the command" --in x ik
refused "option '--units' given twice" ik --units rad --units rad
refused "option '--help' takes no value" ik --help=1
refused "option '--units' needs a value" ik --units=
refused "unexpected argument 'extra'" ik extra
refused "unknown backend 'gpu'" ik --backend gpu
mkdir -p "$T/dir"
refused "it is a directory" ik --in "$T/dir"
refused "unknown command 'bogus'" bogus --help

# ik options and specs
refused "--units 'deg': expected rad or 1e-7" ik --units deg
refused "--l1 and --l2 go together" ik --l1 100
refused "--l1 'x' is not a finite decimal number" ik --l1 x --l2 100
refused "not a compiled configuration" ik --config /nonexistent/spec.json
printf '{"in_width": 8}\n' > "$T/noname.json"
refused 'the spec has no string "name"' ik --config "$T/noname.json"
printf '{"name": "ik8", "wat": 1}\n' > "$T/ik8.json"
refused "unknown key 'wat'" ik --config "$T/ik8.json"

# fk and fp options
refused "--robot FILE|NAME is required" fk
refused "--arith 'bogus'" fk --robot puma560 --arith bogus
# fp operands that are no bit pattern: malformed lines (exit 2, their line numbers, header only)
run "0x00000000000000001
0x
" fp --op sin --fmt 8,23
[ $rc -eq 2 ] && [ "$(cat "$T/out")" = result ] \
    && grep -qF "line 1: operand 1 '0x00000000000000001' is not a hexadecimal bit pattern of at most 64 bits" "$T/err" \
    && grep -qF "line 2: operand 1 '0x' is not a hexadecimal bit pattern" "$T/err" \
    && pass "fp: 17 hex digits and a bare 0x are malformed lines" || fail "fp long or bare operand (rc $rc)"
echo "all $n checks passed"
