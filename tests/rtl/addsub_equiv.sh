#!/usr/bin/env bash
# Proves, with Yosys's SAT solver, that the two bodies of every generated add/subtract module are
# the same function (rtl_gen/hdl/addsub.py): the plain Verilog that Verilator simulates (and the
# cosimulations check bit-exact against the C model) and the $alu cell that scripts/synth.py
# synthesizes (-DKH_YOSYS_ALU). Every width that the module's core instantiates is proved. A
# broken body (carry-in tied to 0) must fail the same proof, so the harness is known to be live.
# usage: addsub_equiv.sh GEN_DH_DIR
set -euo pipefail
gen=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# prove FILE MODULE WIDTH [GATE_FILE]: exit status 0 when gold (plain) == gate (KH_YOSYS_ALU)
prove() {
    local f=$1 m=$2 w=$3 gf=${4:-$1}
    yosys -q -p "read_verilog $f; chparam -set W $w $m; rename $m gold;
                 read_verilog -icells -DKH_YOSYS_ALU $gf; chparam -set W $w $m; rename $m gate;
                 proc; techmap; opt -fast;
                 miter -equiv -flatten -make_assert gold gate miter;
                 sat -verify -prove-asserts miter" > "$work/log" 2>&1
}

# A module whose text, its name aside, is one already proved at a width is that proof's function
# at that width: each (body, width) pair is proved once (the cores' modules differ in name only).
declare -A proved
n=0
for d in "$gen"/*/; do
    k=$(basename "$d")
    f=$d/kh_dh_${k}_addsub.v
    [ -f "$f" ] || continue
    m=kh_dh_${k}_addsub
    body=$(sed "s/$m/MODULE/g" "$f" | grep -v '^ *//' | sha1sum | cut -c1-16)
    widths=$(grep -o "${m} #(.W([0-9]*))" "$d/kh_dh_${k}_pipe.v" | grep -o '[0-9]*))' | tr -d ')' | sort -un)
    [ -n "$widths" ] || { echo "FAIL $k: no add/subtract instances found"; exit 1; }
    for w in $widths; do
        if [ -z "${proved[$body.$w]:-}" ]; then
            if ! prove "$f" "$m" "$w"; then
                echo "FAIL $k W=$w: the two bodies differ"; cat "$work/log"; exit 1
            fi
            proved[$body.$w]=$k
            n=$((n + 1))
        fi
    done
    echo "ok $k: widths $(echo $widths | tr ' ' ',')"
done
[ "$n" -gt 0 ] || { echo "FAIL: no add/subtract modules under $gen"; exit 1; }

# negative control: the carry-in of the $alu body tied to 0 is a different function
any=$(ls "$gen"/*/kh_dh_*_addsub.v | head -1)
m=$(basename "$any" .v)
sed 's/\.CI(sub)/.CI(1'"'"'b0)/' "$any" > "$work/broken.v"
grep -q "CI(1'b0)" "$work/broken.v" || { echo "FAIL: could not build the broken control"; exit 1; }
if prove "$any" "$m" 8 "$work/broken.v"; then
    echo "FAIL: the proof accepts a broken body"; exit 1
fi
echo "addsub_equiv: $n (module body, width) pairs proved equal, every core's among them; the broken control is rejected"
