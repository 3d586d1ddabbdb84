#!/usr/bin/env bash
# The generator's floating-point spec (rtl_gen/verilog_fp.py from_file): a bad value is refused
# with exit status 2 and a message naming the key, and nothing is written; round_stages = 2 makes
# each of add, sub and mul one cycle longer than round_stages = 1 and leaves sin, cos and atan
# as they are (the latencies the generator records for the kernels' schedules);
# sincos_sum_stages = 2 makes sin and cos of (8,23) four cycles longer and leaves the rest; the
# shipped fp32 specs' pipelined seed-002 kernels take at most 67 cycles (issue 5, the seed's 67).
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
refuse '{"name": "t_e", "e": 1, "m": 23}' e e
refuse '{"name": "t_f", "e": 8, "m": 53}' m f

# latencies: one format, generated with round_stages 1 and 2
for rs in 1 2; do
    printf '{"name": "t_rs", "e": 6, "m": 9, "ftz": false, "round_stages": %s}\n' $rs > "$work/t_rs.json"
    (cd "$src" && "$py" -m rtl_gen fp "$work/t_rs.json" --out "$work/rs$rs") > "$work/log" 2>&1 ||
        { fail "round_stages $rs: generator failed"; cat "$work/log"; }
done
lat() { "$py" -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2] + '_core_latency'])" \
          "$work/rs$1/t_rs/kh_fp_t_rs.json" "$2"; }
for op in add sub mul; do
    a=$(lat 1 $op); b=$(lat 2 $op)
    [ $((b - a)) -eq 1 ] && pass "round_stages 2: $op one cycle longer ($a -> $b)" || fail "$op: $a -> $b"
done
for op in sin cos atan; do
    a=$(lat 1 $op); b=$(lat 2 $op)
    [ "$a" = "$b" ] && pass "round_stages 2: $op unchanged ($a)" || fail "$op: $a -> $b"
done
# sincos_sum_stages: in (8,23) sin/cos (q = 33 bits) three Horner steps multiply operands wider
# than one 18-bit block (the accumulator has 21..33 bits there) and r S is 34 x 34 bits: four
# products of several partial products, a stage more each; the other units have no such sum
for ss in 1 2; do
    printf '{"name": "t_ss", "e": 8, "m": 23, "ftz": true, "sincos_sum_stages": %s}\n' $ss > "$work/t_ss.json"
    (cd "$src" && "$py" -m rtl_gen fp "$work/t_ss.json" --out "$work/ss$ss") > "$work/log" 2>&1 ||
        { fail "sincos_sum_stages $ss: generator failed"; cat "$work/log"; }
done
lss() { "$py" -c "import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2] + '_core_latency'])" \
          "$work/ss$1/t_ss/kh_fp_t_ss.json" "$2"; }
for op in sin cos; do
    a=$(lss 1 $op); b=$(lss 2 $op)
    [ $((b - a)) -eq 4 ] && pass "sincos_sum_stages 2: $op four cycles longer ($a -> $b)" || fail "$op: $a -> $b"
done
for op in add sub mul atan; do
    a=$(lss 1 $op); b=$(lss 2 $op)
    [ "$a" = "$b" ] && pass "sincos_sum_stages 2: $op unchanged ($a)" || fail "$op: $a -> $b"
done

# the shipped fp32 formats: the pipelined kernel within the seed's 67 cycles
for name in fp32 fp32ftz; do
    (cd "$src" && "$py" -m rtl_gen fp "specs/fp/$name.json" --out "$work/ship") > "$work/log" 2>&1 ||
        { fail "$name: generator failed"; cat "$work/log"; }
    l=$("$py" -c "import json,sys; print(json.load(open(sys.argv[1]))['fk5_pipe_latency'])" "$work/ship/$name/kh_fp_$name.json")
    [ "$l" -le 67 ] && pass "$name: fk5_pipe $l cycles <= 67" || fail "$name: fk5_pipe $l cycles > 67"
done
[ $fails -eq 0 ] || { echo "$fails failed"; exit 1; }
