#!/usr/bin/env python3
"""make bench's summary: results per second from the Google Benchmark runs (build/bench/bench_*.json)
and instructions per item (build/bench/insn_count.json), as Markdown in build/bench/BENCH.md and
on stdout. Every number comes from those files, written by the same make bench run.

    scripts/bench_summary.py [--build build]
"""
import argparse
import json
import os

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUNS = [("bench_dh", "DH forward kinematics (one full pose per item)"),
        ("bench_kernels", "Biped IK (both legs per item) and floating-point kinematics (one pose per item)"),
        ("bench_rtl", "Verilator: the pipelined cores streaming at II = 1 (one result per item)")]


def si(v):
    for div, unit in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if v >= div:
            return "%.3g %s" % (v / div, unit)
    return "%.3g" % v


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    a = ap.parse_args()
    d = os.path.join(a.build, "bench")
    out = []
    for name, title in RUNS:
        p = os.path.join(d, name + ".json")
        if not os.path.exists(p):
            continue
        j = json.load(open(p))
        ctx = j["context"]
        if not out:
            out.append("# make bench (%s)\n" % ctx.get("date", ""))
            out.append("Host: %s, %d CPUs at %s MHz; library build type %s. Single-threaded runs.\n" % (
                ctx.get("host_name", "?"), ctx.get("num_cpus", 0), ctx.get("mhz_per_cpu", "?"),
                ctx.get("library_build_type", "?")))
        out.append("## %s\n" % title)
        out.append("| benchmark | results/s | ns per result |")
        out.append("|---|---:|---:|")
        for b in j["benchmarks"]:
            ips = b.get("items_per_second", 0)
            out.append("| %s | %s | %.0f |" % (b["name"], si(ips), 1e9 / ips if ips else float("nan")))
        out.append("")
    p = os.path.join(d, "insn_count.json")
    if os.path.exists(p):
        out.append("## Instructions per item (valgrind callgrind, x86-64 build of this machine)\n")
        out.append("| kernel | implementation | instructions per item |")
        out.append("|---|---|---:|")
        for r in json.load(open(p)):
            out.append("| %s | %s | %.0f |" % (r["kernel"], r["implementation"], r["per_item"]))
        out.append("")
    text = "\n".join(out)
    with open(os.path.join(d, "BENCH.md"), "w") as f:
        f.write(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
