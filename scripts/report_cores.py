#!/usr/bin/env python3
"""Measured report of the CORDIC cores: accuracy (C model vs long double), cosimulation (RTL vs C
model), latency / II, and synthesis results where `make synth` has produced them.

    scripts/report_cores.py [--build build] [--vectors N] [--gain-table FILE]

Every number printed comes from a run made by this script (or, under make report, by another
section's identical run: scripts/report_run.py) or from build/synth/*.json. The cosimulations
run at their programs' default vectors unless --vectors is given.
--gain-table writes the gain-compensation comparison (cv32 with none / binomial / csd / mult).
"""
import argparse
import glob
import json
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import synth_results  # noqa: E402
import report_cosim  # noqa: E402
from report_run import run  # noqa: E402
GAINS = [("cv32_none", "none"), ("cv32_binomial", "binomial (seed 000)"), ("cv32", "csd constant"),
         ("cv32_mult", "multiplier")]


def accuracy(build):
    exe = os.path.join(build, "bin", "test_cordic_accuracy")
    out = run([exe]).stdout
    acc = {}
    for m in re.finditer(r"\[accuracy\] (\S+) (.+?)\s+n=(\d+)\s+max ([\d.]+) LSB \((\S+) (\S+)\)\s+"
                         r"mean ([\d.]+) LSB\s+max/bound ([\d.]+)", out):
        core, what = m.group(1), m.group(2).strip()
        acc.setdefault(core, {})[what] = {
            "n": int(m.group(3)), "max_lsb": float(m.group(4)), "max_abs": float(m.group(5)),
            "unit": m.group(6), "mean_lsb": float(m.group(7)), "max_over_bound": float(m.group(8))}
    m = re.search(r"cv32 angle max over r >= 2\^24: ([\d.]+) LSB", out)
    if m:
        acc.setdefault("cv32", {})["angle r>=2^24"] = {"max_lsb": float(m.group(1))}
    return acc


def cosim(build, vectors):
    res = {}
    for exe in sorted(glob.glob(os.path.join(build, "bin", "cosim_cordic_*"))):
        name = os.path.basename(exe)[len("cosim_cordic_"):]
        core, variant = name.rsplit("_", 1)
        p = run([exe] + (["--vectors", str(vectors)] if vectors else []))
        c = report_cosim.parse(p.stdout)
        res[(core, variant)] = dict(c, passed=p.returncode == 0,
                                    ii=c["ii"] if p.returncode == 0 else None)
    return res


def synth(build, cores):
    """The synthesis results that stand for each (core, variant)'s sources as they are."""
    out = {cv: synth_results.current(os.path.abspath(build), *cv) for cv in cores}
    s6 = synth_results.current(os.path.abspath(build), "cv32", "pipe", speed=6)
    if s6["ecp5"]:
        out[("cv32", "pipe_s6")] = s6
    return {cv: {k: v for k, v in r.items() if v is not None} for cv, r in out.items() if r["from"]}


def fmt(v, nd=0):
    if v is None:
        return "-"
    # nd places for a measured float; nextpnr reports a round Fmax (160 MHz) as an integer
    return f"{float(v):,.{nd}f}" if nd or isinstance(v, float) else f"{v:,}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--vectors", type=int, help="random vectors per cosimulation run (default: the program's)")
    ap.add_argument("--gain-table")
    args = ap.parse_args()
    acc, cs = accuracy(args.build), cosim(args.build, args.vectors)
    sy = synth(args.build, [(c, v) for c, _ in GAINS for v in ("pipe", "fold")] + list(cs))

    print("# kinhls CORDIC cores: measured\n")
    print("## Accuracy, C model vs long double (>= 1e6 random + sweeps + corners per core)\n")
    print("| core | output | n | max err (LSB) | max err (abs) | mean err (LSB) | max / written bound |")
    print("|---|---|---|---|---|---|---|")
    for core in sorted(acc):
        for what, a in acc[core].items():
            if "n" not in a:
                continue
            print(f"| {core} | {what} | {a['n']:,} | {a['max_lsb']:.4f} | {a['max_abs']:.3e} {a['unit']} "
                  f"| {a['mean_lsb']:.4f} | {a['max_over_bound']:.3f} |")
    if "angle r>=2^24" in acc.get("cv32", {}):
        print(f"\ncv32 angle over inputs of magnitude >= 2^24 LSB: max "
              f"{acc['cv32']['angle r>=2^24']['max_lsb']:.4f} LSB of 2^-29 rad.")
    per = f"{args.vectors:,} random vectors a run" if args.vectors else "each program's default vectors"
    print(f"\n## RTL vs C model, Verilator ({per}, 30% input gaps, 30% output stalls, plus corners)\n")
    print("Vectors: compared over every run of the program; vectors/s: its first random run.\n")
    print("| core | variant | result | vectors | mismatches | latency (cycles) | II (cycles) | vectors/s |"
          " GE | LUT4 | FF (ECP5) | MULT18 | Fmax ECP5 (MHz) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    bad = 0
    for (core, variant), r in sorted(cs.items()):
        s = sy.get((core, variant), {})
        g, e = s.get("generic", {}), s.get("ecp5", {})
        bad += 0 if r["passed"] else 1
        print(f"| {core} | {variant} | {'bit-exact' if r['passed'] else 'FAILED'} | {fmt(r['vectors'])} "
              f"| {fmt(r['mismatches'])} "
              f"| {fmt(r['latency'])} | {fmt(r['ii'], 2) if r['ii'] is not None else '-'} | {fmt(r['rate'])} "
              f"| {fmt(g.get('ge'))} | {fmt(e.get('lut4_total'))} | {fmt(e.get('ff'))} | {fmt(e.get('mult18'))} "
              f"| {fmt(e.get('fmax_mhz'), 1)} |")
    if not sy:
        print("\n(no synthesis results yet: `make synth CORE=cv32` or `make synth-all`)")

    if args.gain_table:
        L = ["# Gain compensation of 32-bit circular vectoring, side by side", "",
             "Measured by `scripts/report_cores.py --gain-table docs/gain_compensation.md` from the",
             "accuracy test (C model vs long double, >= 1e6 random inputs + sweeps + corners) and",
             "`make synth CORE=<core> VARIANT=<variant>` (Yosys 0.23 `synth; abc -g NAND`, GE = NAND +",
             "0.5 NOT + 6 FF after mapping enable flops to plain ones; ECP5 LFE5U-85F-8 through Yosys",
             "`synth_ecp5` and nextpnr-ecp5, placer seed 1, core in an out-of-context register",
             "wrapper). All four cores share width 32, 32 iterations, 12 guard bits, Q2.29 angle;",
             "only the gain differs, and so only the magnitude's error (the angle path is the same).",
             "",
             "Reading: at this precision the binomial method needs a full-precision correction",
             "constant anyway (the first iterations' approximation is poor), so its per-iteration",
             "shift-subtracts are pure extra cost in area and in the critical path; one CSD constant",
             "at the end is the cheapest shift-add form, and a multiplier trades LUTs for MULT18s.",
             "",
             "| gain compensation | variant | magnitude max err (LSB) | mean (LSB) | GE | LUT4 | FF | MULT18 "
             "| Fmax (MHz) | latency / II (cycles) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
        for core, label in GAINS:
            a = acc.get(core, {}).get("magnitude", {})
            for variant in ("pipe", "fold"):
                s = sy.get((core, variant), {})
                g, e = s.get("generic", {}), s.get("ecp5", {})
                r = cs.get((core, variant), {})
                L.append(f"| {label} | {variant} | {a.get('max_lsb', float('nan')):.4f} | "
                         f"{a.get('mean_lsb', float('nan')):.4f} | {fmt(g.get('ge'))} | {fmt(e.get('lut4_total'))} "
                         f"| {fmt(e.get('ff'))} | {fmt(e.get('mult18'))} | {fmt(e.get('fmax_mhz'), 1)} "
                         f"| {fmt(r.get('latency'))} / {fmt(r.get('ii'), 0) if r.get('ii') else '-'} |")
        s6 = sy.get(("cv32", "pipe_s6"), {}).get("ecp5")
        if s6:
            L += ["", f"Speed grade: the table is for the LFE5U-85F-8. The same csd pipelined core on the "
                  f"slowest grade (-6) reaches {s6['fmax_mhz']:.1f} MHz "
                  "(`scripts/synth.py --core cv32 --speed 6 --tag _s6`)."]
        L += ["", "'none' leaves the magnitude multiplied by 1/K = 1.6468 (its error is measured against",
              "that scaled value). LUT4 counts carry cells as two LUT4 each. The folded cores run one",
              "micro-rotation per cycle through barrel shifters; their Fmax was not a design goal."]
        with open(args.gain_table, "w") as f:
            f.write("\n".join(L) + "\n")
        print(f"\nwrote {args.gain_table}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
