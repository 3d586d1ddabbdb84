#!/usr/bin/env python3
"""make lint's RTL half: `verilator --lint-only -Wall` on every variant of every generated core and
on every bus wrapper, as the manifests name them (build/gen/cores.json and axi/wrappers.json, which
`python3 -m rtl_gen all` writes); then Yosys's `read_verilog` (the synthesis flow's parser, which
refuses some forms Verilator takes, e.g. a bit-select of a part-select) on every file those name.
Exit 1 at the first core that is not clean.

    scripts/lint_rtl.py [--build build | --gen build/gen] [--yosys-only]"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, TOP)
from rtl_gen.manifest import read_cores  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--gen", help="the generated tree (default: <build>/gen)")
    ap.add_argument("--yosys-only", action="store_true", help="only the Yosys read of every file")
    ap.add_argument("--yosys", default="yosys")
    a = ap.parse_args()
    gen = a.gen or os.path.join(a.build, "gen")
    cores = read_cores(gen)
    if not cores:
        print(f"lint: nothing generated in {gen}; run make rtl", file=sys.stderr)
        return 2
    jobs, count = [], {}
    core_dir = {}  # each variant's module -> its core's directory, for the wrappers' -y
    for name, (d, desc) in cores.items():
        for v, var in desc.variants.items():
            core_dir[var.module] = d
            jobs.append((f"{desc.kind} {name} {v}", desc.kind,
                         ["--top-module", var.module, *(os.path.join(d, s) for s in var.sources)]))
    axi = os.path.join(gen, "axi")
    for mod, w in sorted(json.load(open(os.path.join(axi, "wrappers.json"))).items()):
        jobs.append((f"bus wrapper {w['name']}", "bus wrapper",
                     ["--top-module", w["name"], "-y", core_dir[mod], os.path.join(axi, w["dir"], w["name"] + ".v")]))
    if not a.yosys_only:
        if verilator_lint(jobs, count) != 0:
            return 1
    files = sorted({arg for _, _, args in jobs for arg in args if arg.endswith(".v")})
    return yosys_read(a.yosys, files)


def yosys_read(yosys: str, files: list[str]) -> int:
    """Yosys parses and elaborates each file on its own (read_verilog without -defer), one per
    CPU at a time: about 40 s for the whole tree on 2 cores."""
    t0 = time.time()

    def one(f: str):
        r = subprocess.run([yosys, "-q", "-p", f"read_verilog {f}"], capture_output=True, text=True)
        return f, r.returncode, r.stdout + r.stderr

    bad = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as ex:
        for k, (f, rc, out) in enumerate(ex.map(one, files), 1):
            if rc != 0:
                bad.append((f, out))
            if k % 100 == 0 or k == len(files):
                print(f"lint: yosys read {k} of {len(files)}, {time.time() - t0:.0f} s", file=sys.stderr)
    for f, out in bad:
        print(f"lint: Yosys refuses {f}:\n{out}", file=sys.stderr)
    if bad:
        return 1
    print(f"lint: {len(files)} generated Verilog files read by Yosys (read_verilog)")
    return 0


def verilator_lint(jobs: list, count: dict) -> int:
    t0 = time.time()
    for k, (what, kind, args) in enumerate(jobs, 1):
        if k % 50 == 0 or k == len(jobs):
            print(f"lint: {k} of {len(jobs)}, {time.time() - t0:.0f} s", file=sys.stderr)
        r = subprocess.run(["verilator", "--lint-only", "-Wall", *args], capture_output=True, text=True)
        if r.returncode != 0:
            print(f"lint: {what} is not clean:\n{r.stdout}{r.stderr}", file=sys.stderr)
            return 1
        count[kind] = count.get(kind, 0) + 1
    for kind, n in count.items():
        print(f"lint: {n} {kind} top modules clean (verilator --lint-only -Wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
