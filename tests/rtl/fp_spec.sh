#!/usr/bin/env bash
# The generator's floating-point spec (rtl_gen/kernels/fp/units.py from_file): a bad value is refused
# with exit status 2 and a message naming the key, and nothing is written; round_stages = 2 makes
# each of add, sub and mul one cycle longer than round_stages = 1, each one more with subnormals
# (their leading zeros registered before the exponent's test or subtraction), and leaves sin, cos
# and atan as they are (the latencies the generator records for the kernels' schedules);
# sincos_sum_stages = 2 makes sin and cos of (8,23) four cycles longer and leaves the rest; the
# shipped fp32 specs' pipelined seed-002 kernels take at most the seed's 67 cycles
# (docs/contracts.md).
# usage: fp_spec.sh PYTHON SOURCE_DIR
set -euo pipefail
py=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fails=0
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1"; fails=$((fails + 1)); }

# refuse SPEC_JSON KEY: exit 2, the key in the message, no output directory
refuse() {
    printf '%s\n' "$1" > "$work/t_$3.json"
    local rc=0
    (cd "$src" && "$py" -m rtl_gen fp "$work/t_$3.json" --out "$work/out_$3") > "$work/log" 2>&1 || rc=$?
    if [ $rc -eq 2 ] && grep -q "'$2'" "$work/log" && [ ! -e "$work/out_$3/t_$3" ]; then
        pass "refused: $1"
    else
        fail "not refused (rc $rc): $1"; cat "$work/log"
    fi
}
refuse '{"name": "t_a", "e": 8, "m": 23, "round_stages": 3}' round_stages a
refuse '{"name": "t_b", "e": 8, "m": 23, "round_stages": true}' round_stages b
refuse '{"name": "t_c", "e": 8, "m": 23, "round_stages": "2"}' round_stages c
refuse '{"name": "t_d", "e": 8, "m": 23, "round_stages": 0}' round_stages d
refuse '{"name": "t_g", "e": 8, "m": 23, "sincos_sum_stages": 3}' sincos_sum_stages g
refuse '{"name": "t_h", "e": 8, "m": 23, "sincos_sum_stages": true}' sincos_sum_stages h
refuse '{"name": "t_i", "e": 8, "m": 23, "operand_copies": 1}' operand_copies i
refuse '{"name": "t_j", "e": 8, "m": 23, "operand_copies": "yes"}' operand_copies j
refuse '{"name": "t_e", "e": 1, "m": 23}' e e
refuse '{"name": "t_f", "e": 8, "m": 53}' m f

# option OPT VALUE E M FTZ [TAG]: generate format t_OPT with OPT = VALUE into $work/OPT[TAG]_VALUE
option() {
    printf '{"name": "t_%s", "e": %s, "m": %s, "ftz": %s, "%s": %s}\n' $1 $3 $4 $5 $1 $2 > "$work/t_$1.json"
    (cd "$src" && "$py" -m rtl_gen fp "$work/t_$1.json" --out "$work/$1${6:-}_$2") > "$work/log" 2>&1 ||
        { fail "$1 $2: generator failed"; cat "$work/log"; }
}
# lat OPT VALUE OP: OP's core latency in that format, from its manifest
lat() { (cd "$src" && "$py" -m rtl_gen query "$work/$1_$2" "params.core_latency.$3"); }
# longer OPT CYCLES OP...: with OPT = 2 each OP is CYCLES longer than with OPT = 1
longer() {
    local o=$1 d=$2 op a b
    shift 2
    for op in "$@"; do
        a=$(lat $o 1 $op); b=$(lat $o 2 $op)
        [ $((b - a)) -eq $d ] && pass "$o 2: $op $d cycles longer ($a -> $b)" || fail "$o: $op $a -> $b"
    done
}

# round_stages, in a format with subnormals and in one without
option round_stages 1 6 9 false
option round_stages 2 6 9 false
longer round_stages 2 add sub mul
longer round_stages 0 sin cos atan
option round_stages 1 6 9 true _ftz
option round_stages 2 6 9 true _ftz
longer round_stages_ftz 1 add sub mul
longer round_stages_ftz 0 sin cos atan
# sincos_sum_stages: in (8,23) sin/cos (q = 33 bits) three Horner steps multiply operands wider
# than one 18-bit block (the accumulator has 21..33 bits there) and r S is 34 x 34 bits: four
# products of several partial products, a stage more each; the other units have no such sum
option sincos_sum_stages 1 8 23 true
option sincos_sum_stages 2 8 23 true
longer sincos_sum_stages 4 sin cos
longer sincos_sum_stages 0 add sub mul atan

# the shipped fp32 formats: the pipelined kernel within the seed's 67 cycles
for name in fp32 fp32ftz; do
    (cd "$src" && "$py" -m rtl_gen fp "specs/fp/$name.json" --out "$work/ship_$name") > "$work/log" 2>&1 ||
        { fail "$name: generator failed"; cat "$work/log"; }
    l=$(cd "$src" && "$py" -m rtl_gen query "$work/ship_$name" variants.fk5_pipe.latency)
    [ "$l" -le 67 ] && pass "$name: fk5_pipe $l cycles <= 67" || fail "$name: fk5_pipe $l cycles > 67"
done
[ $fails -eq 0 ] || { echo "$fails failed"; exit 1; }
