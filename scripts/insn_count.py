#!/usr/bin/env python3
"""Instructions per item of the fixed-point C models and of the same kinematics in double and libm,
counted by valgrind's callgrind (make bench): build/release/bin/insn_count runs N items inside one function
per case, and callgrind collects only inside it (--toggle-collect), so the count leaves out the
set-up. Writes build/bench/insn_count.json and prints a table.

    scripts/insn_count.py [--build build] [--items 2000]

The counts are x86-64 instructions of this machine's build (gcc -O3): a proxy for the work on an
embedded core, where the double column would be soft floating point and cost more.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import progress  # noqa: E402
CASES = [("biped_model", "kh_count_biped_model", "biped IK (both legs)", "C model ik8 (fixed point)"),
         ("biped_double", "kh_count_biped_double", "biped IK (both legs)", "double + libm (seed 000 formulas)"),
         ("dh_model", "kh_count_dh_model", "DH FK, ur5 (full pose)", "C model d32 (fixed point)"),
         ("dh_double", "kh_count_dh_double", "DH FK, ur5 (full pose)", "Eigen double chain + libm")]


def count(exe, case, fn, items):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--toggle-collect=" + fn, "--callgrind-out-file=" + out,
                            exe, case, str(items)], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("insn_count: %s failed: %s" % (case, r.stderr[-500:]))
        text = open(out).read()
    m = re.search(r"^(?:summary|totals): (\d+)", text, re.M)
    if not m:
        sys.exit("insn_count: no totals in callgrind's output for " + case)
    return int(m.group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--items", type=int, default=2000)
    a = ap.parse_args()
    exe = os.path.join(a.build, "release", "bin", "insn_count")
    rows = []
    prog = progress.Progress("insn_count", len(CASES))
    for case, fn, kernel, what in CASES:
        with prog.step(f"{case} under callgrind"):
            ir = count(exe, case, fn, a.items)
        rows.append({"case": case, "kernel": kernel, "implementation": what, "items": a.items,
                     "instructions": ir, "per_item": ir / a.items})
    os.makedirs(os.path.join(a.build, "bench"), exist_ok=True)
    with open(os.path.join(a.build, "bench", "insn_count.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print("| kernel | implementation | instructions per item |")
    print("|---|---|---:|")
    for r in rows:
        print("| %s | %s | %.0f |" % (r["kernel"], r["implementation"], r["per_item"]))
    print("\n(valgrind callgrind, %d items each, x86-64 instructions of this build)" % a.items)


if __name__ == "__main__":
    main()
