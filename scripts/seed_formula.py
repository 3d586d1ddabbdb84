#!/usr/bin/env python3
"""Seed 000's own resource count for the variants of a generated core: adders/subtractors x 171 +
multipliers x 1,773 NAND equivalents (the seed's section 5; its chip: 47 x 171 + 2 x 1,773 =
11.6K), with the clock each point needs for the seed's 12.69 M results/s (II x 12.69 MHz).

Adders and multipliers are Yosys's word-level cells after `proc; flatten; opt; wreduce`
(synth.py's operators(): comparators count as adders, since a comparison is a subtraction; logic
that drives nothing is gone). A dataflow-graph point is counted on its core (`<module>_core`: its
output FIFO's pointers are control, which the seed does not count; its phase counter, one adder,
is counted); a hand-written one on its top module, FIFO pointers included.

    scripts/seed_formula.py --core ik8s [--variants ii8 ii12] [--build build] [--json out.json]"""
import argparse
import json
import os
import sys
import tempfile
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import synth  # noqa: E402

SEED_ADDER, SEED_MULT = 171, 1773   # NAND equivalents per adder/subtractor and per multiplier
SEED_RATE_M = 12.69                 # the seed's results/s in millions, 1 / 0.0788 us


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--core", required=True)
    ap.add_argument("--variants", nargs="*", help="default: every variant of the core's manifest")
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--json", help="also write the rows here")
    a = ap.parse_args()
    desc = synth.core_manifest(a.build, a.core)
    if desc is None:
        print(f"seed_formula: no core '{a.core}' in {a.build}/gen (make rtl)", file=sys.stderr)
        return 2
    names = a.variants or list(desc.variants)
    rows, t0 = [], time.time()
    for k, v in enumerate(names, 1):
        print(f"seed_formula {a.core}: {v}, {k} of {len(names)}, {time.time() - t0:.0f} s", file=sys.stderr)
        meta, top, verilog = synth.sources(a.build, a.core, v)
        graph = any(f.endswith(f"/{top}_core.v") for f in verilog.split())
        counted = top + "_core" if graph else top
        with tempfile.TemporaryDirectory() as d:
            o = synth.operators(verilog, counted, d)
        add, mul = o["adders_subtractors"], o["multipliers"]
        rows.append({"variant": v, "module": counted, "ii": meta["ii"], "latency": meta["latency"],
                     "adders": add, "multipliers": mul, "formula": add * SEED_ADDER + mul * SEED_MULT,
                     "mhz_for_seed_rate": round(meta["ii"] * SEED_RATE_M, 2)})
    print(f"| {a.core} | II | latency | adders | multipliers | seed formula (NAND eq.) | MHz for 12.69 M/s |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['variant']} | {r['ii']} | {r['latency']} | {r['adders']} | {r['multipliers']} | "
              f"{r['formula']:,} | {r['mhz_for_seed_rate']:g} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"core": a.core, "rows": rows}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
