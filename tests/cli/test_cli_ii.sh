#!/usr/bin/env bash
# test_cli_ii.sh - `kinhls fk|ik --ii N` and `kinhls fk --kernel chain|closed` against their
# contract (docs/contracts.md, README "Command-line tool"): one line per check, stop at the first
# failure. Usage: tests/cli/test_cli_ii.sh path/to/kinhls rtl|nortl GEN_DIR
# (GEN_DIR: the build's rtl_gen output, whose manifests state each core's variants and IIs.)
set -u
K=${1:?usage: $0 path/to/kinhls rtl|nortl GEN_DIR}
RTL=${2:?rtl or nortl}
GEN=${3:?the gen directory of the build tree}
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
. "$(dirname "$0")/lib.sh"

# iis CORE_DIR LAYOUT: the IIs of the core's variants of that item layout, as the manifest states
# them (read here with Python's json, not with kinhls's reader), ascending: "1, 2, 5"
iis() {
    python3 -c 'import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
print(", ".join(str(i) for i in sorted({v["ii"] for v in m["variants"].values() if v["layout"] == sys.argv[2]})))' "$1" "$2"
}
# verilated MODULE DIR...: a simulated device of MODULE was built in one of the cache's DIRs (its
# generated source names the module; the executable beside it)
verilated() {
    local mod=$1 d f
    shift
    for d in "$@"; do
        for f in "$d"/*.cpp; do
            grep -q "the simulated device of $mod\$" "$f" 2>/dev/null && [ -x "${f%.cpp}" ] && return 0
        done
    done
    return 1
}
# differs A B: the data rows of files A and B are not all equal (two kernels really were compared)
differs() { ! cmp -s "$1" "$2"; }

# a robot the cache has not seen (a comment unique to this run: the cache is keyed by contents)
cat >"$T/arm.yaml" <<YAML
# run $$-$RANDOM-$(date +%s%N)
name: arm
links:
  - {joint: revolute, a: 1, limits: [-3, 3]}
  - {joint: revolute, a: 0.5, alpha: 0.4, limits: [-3, 3]}
YAML
ARM_ROWS="0 0
0.5 -0.25
-1.2 2.5
2.9 -3
"

# --- --ii on the floating-point DH chain: generated at any II, bit-exact with the default ------
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17
cp "$T/out" "$T/chain"
[ $rc -eq 0 ] && [ "$(rows)" -eq 4 ] || fail "the chain's default rows (rc $rc)"
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --ii 3
[ $rc -eq 0 ] && cmp -s "$T/out" "$T/chain" && grep -q "generating the (6,17) floating-point DH chain of .* at II 3" "$T/err" \
    && pass "fk --ii 3 on the chain: the variant generated on first use (stderr says so), the model's rows unchanged" \
    || fail "chain --ii 3, model (rc $rc)"
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --ii 3
[ $rc -eq 0 ] && cmp -s "$T/out" "$T/chain" && ! grep -q generating "$T/err" \
    && pass "fk --ii 3 again: taken from the cache, nothing generated" || fail "chain --ii 3 cached (rc $rc)"
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --ii 1
[ $rc -eq 0 ] && cmp -s "$T/out" "$T/chain" && [ ! -s "$T/err" ] \
    && pass "fk --ii 1 is the pipeline, the default" || fail "chain --ii 1 (rc $rc)"
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --ii 4 --backend ref
cp "$T/out" "$T/ref_ii"
run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --backend ref
[ $rc -eq 0 ] && cmp -s "$T/out" "$T/ref_ii" && pass "fk --ii 4 --backend ref: checked (and generated), the same rows" \
    || fail "chain --ii 4 ref (rc $rc)"
if [ "$RTL" = rtl ]; then
    run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --backend rtl
    cp "$T/out" "$T/chain_rtl"
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/chain" || fail "the chain's pipeline in Verilator (rc $rc)"
    run "$ARM_ROWS" fk --robot "$T/arm.yaml" --arith fp:6,17 --backend rtl --ii 3
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/chain_rtl" && grep -q "building the floating-point DH core .*(II 3)" "$T/err" \
        && pass "fk --ii 3 --backend rtl: the II-3 chain verilated, its rows bit for bit the pipeline's" \
        || fail "chain --ii 3 rtl (rc $rc)"
fi

# --- bad --ii values: exit 2, a message, nothing on stdout -----------------------------------
for bad in 0 -1 +2 abc 1.5 1000001 99999999999; do
    run "" fk --robot puma560 --arith fp32 --ii "$bad"
    [ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "expected an initiation interval, an integer from 1 to 1000000" "$T/err" \
        || fail "--ii $bad (rc $rc)"
    run "" ik --ii "$bad"
    [ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "expected an initiation interval" "$T/err" || fail "ik --ii $bad (rc $rc)"
done
pass "--ii 0, -1, +2, abc, 1.5, 1000001, 99999999999: exit 2 with a message, fk and ik"

# --- a II the core has no variant for, and the generator cannot make: the IIs it has ---------
FP24=$(iis "$GEN/fp/fp24" fk5)
run "0 0 200 0 0
" fk --robot sanchez5 --arith fp:6,17 --kernel closed --ii 7
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && [ "$(cat "$T/err")" = "kinhls: fk: --ii 7: the closed form in fp24 has no variant at II 7 (its IIs: $FP24)" ] \
    && [ "$FP24" != 1 ] \
    && pass "fk --kernel closed --ii 7: exit 2, no output, the manifest's IIs listed ($FP24)" || fail "closed --ii 7 (rc $rc)"
IK8=$(iis "$GEN/biped/ik8" biped)
for b in model rtl ref; do
    run "" ik --ii 7 --backend $b
    [ $rc -eq 2 ] && [ ! -s "$T/out" ] && [ "$(cat "$T/err")" = "kinhls: ik: --ii 7: the biped core ik8 has no variant at II 7 (its IIs: $IK8)" ] \
        || fail "ik --ii 7, backend $b (rc $rc)"
done
pass "ik --ii 7: exit 2 on every backend, no output, the manifest's IIs listed ($IK8)"
run "0 0
" fk --robot "$T/arm.yaml" --ii 7
# the kernel was generated for that check (the message names the cache directory)
ARM_DH=$(iis "$(sed -n 's/.*cached in \(.*\))$/\1/p' "$T/err")/gen/arm_d32" dh)
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "^kinhls: fk: --ii 7: the DH core arm_d32 has no variant at II 7 (its IIs: $ARM_DH)$" "$T/err" \
    && [ "$ARM_DH" != 1 ] && pass "fk --ii 7 on the CORDIC chain: exit 2, its IIs listed ($ARM_DH)" || fail "cordic --ii 7 (rc $rc)"

# --- --ii picks a variant by the II its manifest states: bit-exact rows ---------------------
IK_ROWS="18 55 -63 18 55 -63
0 0 0 10 20 -90
"
run "$IK_ROWS" ik --l1 60 --l2 60
cp "$T/out" "$T/ik"
for ii in ${IK8//,/}; do
    run "$IK_ROWS" ik --l1 60 --l2 60 --ii "$ii"
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/ik" || fail "ik --ii $ii (rc $rc)"
done
pass "ik --ii at each of ik8's IIs ($IK8), model: the default's rows"
if [ "$RTL" = rtl ]; then
    # the largest II is a variant that is not compiled in (the folded core): verilated on use
    run "$IK_ROWS" ik --l1 60 --l2 60 --backend rtl --ii "${IK8##*, }"
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/ik" && { [ ! -s "$T/err" ] || grep -q "building the biped core ik8, variant .* (II ${IK8##*, })" "$T/err"; } \
        && pass "ik --ii ${IK8##*, } --backend rtl: that variant in Verilator, the model's rows bit for bit" \
        || fail "ik --ii ${IK8##*, } rtl (rc $rc)"
    # the CORDIC chain of the new robot at its largest II (the folded core)
    run "$ARM_ROWS" fk --robot "$T/arm.yaml"
    cp "$T/out" "$T/dh"
    run "$ARM_ROWS" fk --robot "$T/arm.yaml" --backend rtl --ii "${ARM_DH##*, }"
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/dh" && grep -q "building the RTL core of .*(II ${ARM_DH##*, })" "$T/err" \
        && pass "fk --ii ${ARM_DH##*, } --backend rtl on the CORDIC chain: that variant, the model's rows bit for bit" \
        || fail "cordic --ii ${ARM_DH##*, } rtl (rc $rc)"
fi

CLOSED_ROWS="0 0 200 0 0
0.3 -0.2 450 -0.7 1.1
-1.2 0.25 700 1.4 -0.9
1.5 -0.6 160 0.1 0.2
"
run "$CLOSED_ROWS" fk --robot sanchez5 --arith fp:6,17 --kernel closed
cp "$T/out" "$T/closed24"
[ $rc -eq 0 ] && [ "$(rows)" -eq 4 ] || fail "closed fp24 (rc $rc)"
for ii in ${FP24//,/}; do
    run "$CLOSED_ROWS" fk --robot sanchez5 --arith fp:6,17 --kernel closed --ii "$ii"
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/closed24" || fail "closed --ii $ii, model (rc $rc)"
done
pass "fk --kernel closed --ii at each of fp24's IIs ($FP24), model: the default's rows"
if [ "$RTL" = rtl ]; then
    # the modulo-scheduled kernel at the spec's largest II: the fewest units, the quickest to
    # verilate. The model's rows are the pipelined core's (the fk5 cosimulations), the default's.
    LAST=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["fk5_ii"][-1])' "$ROOT/specs/fp/fp24.json")
    MOD=$(python3 -c 'import json, sys
m = json.load(open(sys.argv[1] + "/manifest.json"))
print(*[v["module"] for v in m["variants"].values() if v["layout"] == "fk5" and v["ii"] == int(sys.argv[2])])' "$GEN/fp/fp24" "$LAST")
    run "$CLOSED_ROWS" fk --robot sanchez5 --arith fp:6,17 --kernel closed --backend rtl --ii "$LAST"
    # the message comes on the first run only; the simulated device of that module is in the
    # cache (build/<tree>/cache, beside gen/) either way: its source names the module (a
    # device built by an earlier server's sources may be there too)
    [ $rc -eq 0 ] && cmp -s "$T/out" "$T/closed24" && { [ ! -s "$T/err" ] || grep -q "building the closed form in fp24, variant .* (II $LAST)" "$T/err"; } \
        && verilated "$MOD" "$GEN"/../cache/fp/fp24-*/rtl \
        && pass "fk --kernel closed --ii $LAST --backend rtl: $MOD verilated, rows bit for bit the default's" \
        || fail "closed --ii $LAST rtl (rc $rc)"
fi

# --- --kernel closed against --kernel chain on sanchez5, fp32 --------------------------------
# Both round the joints alike, so both approximate the same exact pose P(q~), and
# |closed - chain| <= |closed - P| + |P - chain|:
# - chain: docs/fp.md's bound, every R entry and p / reach within (16 n + T) u of the double chain,
#   n = 5 links, T = 2 >= the largest |theta| of these rows (theta2 = q2 + pi/2 <= 1.92), u = 2^-24:
#   82 u; the double chain's own error (below 1e-12, relative) on top.
# - closed (hls/kernels/kh_fp_fk5.h's order): each sin/cos is faithful (relative error below
#   2u), each product and sum rounds once (u). An R entry is a sum of at most 3 products of
#   sin/cos values (each term at most 1 in magnitude), the longest path through 4 sin/cos, 3
#   products and 2 sums: 13 u per term (exp(13u) - 1 < 13.0001 u), 3 terms: 39.0003 u. A p entry:
#   at most 8 u per term (a sin/cos pair, 2 products, 2 sums), terms summing at most to the
#   reach: 8.0001 u x reach. sanchez5's reach is 106 + 130 + 760 = 996 mm.
# So R: (39.0003 + 82) u + 1e-12 = 7.2125e-6, p: (8.0001 + 82) u x 996 + 1e-9 = 5.3431e-3 mm.
run "$CLOSED_ROWS" fk --robot sanchez5 --arith fp32 --kernel closed
cp "$T/out" "$T/closed"
run "$CLOSED_ROWS" fk --robot sanchez5 --arith fp32
cp "$T/out" "$T/chain32"
within() {  # every p column within $3, every R column within $4, over all rows of A and B
    awk -F, -v tp="$3" -v tr="$4" 'NR == FNR { for (i = 1; i <= 13; i++) a[FNR, i] = $i; next }
        FNR > 1 { for (i = 1; i <= 12; i++) { d = a[FNR, i] - $i; if (d < 0) d = -d; if (!(d <= (i <= 3 ? tp : tr))) exit 1 }
                  if ($13 != "ok" || a[FNR, 13] != "ok") exit 1 }' "$1" "$2"
}
[ "$(rows)" -eq 4 ] && within "$T/closed" "$T/chain32" 5.3431e-3 7.2125e-6 && differs "$T/closed" "$T/chain32" \
    && pass "fk --kernel closed vs chain on sanchez5 (fp32): not the same bits, within the derived bound" \
    || fail "closed vs chain"
# the closed form's robot named by its file is the same robot
run "$CLOSED_ROWS" fk --robot "$ROOT/specs/robots/sanchez5.yaml" --arith fp32 --kernel closed
[ $rc -eq 0 ] && cmp -s "$T/out" "$T/closed" && pass "fk --kernel closed --robot specs/robots/sanchez5.yaml: the same kernel" \
    || fail "closed by file (rc $rc)"
# ... and with other limits (the CLI applies them; the closed form holds for any joint value)
sed 's/limits: \[-90, 90\]}$/limits: [-80, 80]}/' "$ROOT/specs/robots/sanchez5.yaml" >"$T/s5_limits.yaml"
run "0 0 200 0 0
1.5 -0.6 160 0.1 0.2
" fk --robot "$T/s5_limits.yaml" --arith fp32 --kernel closed
[ $rc -eq 0 ] && [ "$(field 1 13)" = ok ] && [ "$(field 2 13)" = out_of_range ] \
    && pass "fk --kernel closed on sanchez5 with narrower limits: taken, those limits applied" || fail "closed limits (rc $rc)"

# --- --kernel closed refused: another robot, another arithmetic, a format without it ---------
sed 's/d: 130, offset: 90/d: 131, offset: 90/' "$ROOT/specs/robots/sanchez5.yaml" >"$T/s5_other.yaml"
for r in puma560 "$T/s5_other.yaml"; do
    run "0 0 0 0 0 0
" fk --robot "$r" --arith fp32 --kernel closed
    [ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "^kinhls: fk: --kernel closed is seed 002's closed form of sanchez5 (.*sanchez5.yaml); --robot .* has other DH parameters (--kernel chain runs any robot)$" "$T/err" \
        || fail "closed on $r (rc $rc)"
done
pass "fk --kernel closed on puma560 and on sanchez5 with one length changed: exit 2, no output"
run "" fk --robot sanchez5 --kernel closed
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "^kinhls: fk: --kernel closed is seed 002's floating-point closed form: give --arith" "$T/err" \
    && pass "fk --kernel closed with the CORDIC arithmetic: exit 2" || fail "closed cordic (rc $rc)"
run "" fk --robot sanchez5 --arith fp:5,10 --kernel closed
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "^kinhls: fk: --kernel closed: this build has no closed form in (5,10); it has .*fp24 (6,17)" "$T/err" \
    && pass "fk --kernel closed in (5,10): exit 2, the formats that have it listed" || fail "closed fp:5,10 (rc $rc)"
run "" fk --robot sanchez5 --arith fp32 --kernel bogus
[ $rc -eq 2 ] && [ ! -s "$T/out" ] && grep -q "^kinhls: fk: --kernel 'bogus': expected chain or closed$" "$T/err" \
    && pass "fk --kernel bogus: exit 2" || fail "kernel bogus (rc $rc)"
echo "all $n checks passed"
