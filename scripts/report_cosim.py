#!/usr/bin/env python3
"""make report's cosimulation counts: every Verilated core against its C model.

    scripts/report_cosim.py [--build build] [--jobs 2]

Runs every build/release/bin/cosim_* at its default number of vectors (each is a GoogleTest
program of tests/cosim/: random vectors with random input gaps and output stalls, a run whose
sink stalls longer than the output buffer, corners, and the measured latency and II) and
prints one row per program: its tests, the vectors it compared, the mismatches, latency and II.
"""
import argparse
import concurrent.futures
import glob
import os
import re
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
from report_run import run as run_once  # noqa: E402
VEC = re.compile(r"^\[cosim\] .*?(\d+) (?:vectors|transactions), \d+ cycles, (\d+) mismatches", re.M)
LAT = re.compile(r"measured latency (\d+) cycles.*?\(II = ([\d.]+)\)")
AXI = re.compile(r"^\[axi\] .*?(\d+) (?:results|words) equal", re.M)
GT = re.compile(r"^\[==========\] (\d+) tests? from .* ran", re.M)


def run(exe):
    p = run_once([exe])
    vec = VEC.findall(p.stdout) + [(n, "0") for n in AXI.findall(p.stdout)]  # a bus mismatch fails its test
    lat = LAT.search(p.stdout)
    n = GT.search(p.stdout)
    return {"name": os.path.basename(exe)[len("cosim_"):], "ok": p.returncode == 0,
            "tests": int(n.group(1)) if n else 0, "runs": len(vec),
            "vectors": sum(int(v) for v, _ in vec), "mismatches": sum(int(m) for _, m in vec),
            "latency": int(lat.group(1)) if lat else None, "ii": lat.group(2) if lat else None}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    exes = sorted(glob.glob(os.path.join(os.path.abspath(a.build), "release", "bin", "cosim_*")))
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        res = list(ex.map(run, exes))
    print("## Cosimulation: every Verilated core against its C model\n")
    print("Each program of tests/cosim/ at its default vectors, run by this report (Verilator 5.006). "
          "Vectors: inputs compared bit for bit, over the program's random runs (30% input gaps, 30% "
          "output stalls; a sink stalling longer than the output buffer) and corner runs; the axi_ "
          "programs drive a core through its AXI4-Lite wrapper (there: results and words read back equal to "
          "the model's; a difference fails the test). Latency and II as measured.\n")
    print("| core | tests | passed | vectors compared | mismatches | latency (cycles) | II |")
    print("|---|---|---|---|---|---|---|")
    for r in res:
        print(f"| {r['name']} | {r['tests']} | {'yes' if r['ok'] else '**no**'} | {r['vectors']:,} | "
              f"{r['mismatches']} | {r['latency'] if r['latency'] is not None else '-'} | {r['ii'] or '-'} |")
    tot = sum(r["vectors"] for r in res)
    bad = sum(r["mismatches"] for r in res)
    print(f"\n{len(res)} programs, {sum(r['ok'] for r in res)} passed; {tot:,} vectors compared, {bad} mismatches.\n")


if __name__ == "__main__":
    main()
