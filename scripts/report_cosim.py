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
# The lines tests/cosim/cosim.h and the programs print; every report table that shows cosimulation
# counts reads them through parse() alone.
VEC = re.compile(r"^\[cosim\] .*?(\d+) vectors, \d+ cycles, (\d+) mismatches, (\d+) vectors/s", re.M)
LAT = re.compile(r"^\[cosim\] measured latency (\d+) cycles, (?:.*\(II = ([\d.]+)\)|II ([\d.]+) cycles per)", re.M)
AXI = re.compile(r"^\[axi\] .*?(\d+) (?:results|words) equal", re.M)
GT = re.compile(r"^\[==========\] (\d+) tests? from .* ran", re.M)


def parse(stdout):
    """Counts from one cosimulation program's output: vectors and mismatches summed over its runs,
    the first random run's vectors/s, the measured latency and II (None where not printed)."""
    runs = VEC.findall(stdout)
    axi = AXI.findall(stdout)  # a bus mismatch fails its test, so equal words are the vectors
    lat = LAT.search(stdout)
    n = GT.search(stdout)
    return {"tests": int(n.group(1)) if n else 0, "runs": len(runs) + len(axi),
            "vectors": sum(int(v) for v, _, _ in runs) + sum(int(v) for v in axi),
            "mismatches": sum(int(m) for _, m, _ in runs),
            "rate": int(runs[0][2]) if runs else None,
            "latency": int(lat.group(1)) if lat else None,
            "ii": float(lat.group(2) or lat.group(3)) if lat else None}


def run(exe):
    p = run_once([exe])
    return dict(parse(p.stdout), name=os.path.basename(exe)[len("cosim_"):], ok=p.returncode == 0)


def fmt_ii(ii):
    return "-" if ii is None else f"{ii:g}"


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
              f"{r['mismatches']} | {r['latency'] if r['latency'] is not None else '-'} | {fmt_ii(r['ii'])} |")
    tot = sum(r["vectors"] for r in res)
    bad = sum(r["mismatches"] for r in res)
    print(f"\n{len(res)} programs, {sum(r['ok'] for r in res)} passed; {tot:,} vectors compared, {bad} mismatches.\n")


if __name__ == "__main__":
    main()
