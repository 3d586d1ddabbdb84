#!/usr/bin/env bash
# The generator's floating-point spec (rtl_gen/verilog_fp.py from_file): a bad value is refused
# with exit status 2 and a message naming the key, and nothing is written; round_stages = 2 makes
# each of add, sub and mul one cycle longer than round_stages = 1 and leaves sin, cos and atan
# as they are (the latencies the generator records for the kernels' schedules).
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
[ $fails -eq 0 ] || { echo "$fails failed"; exit 1; }
