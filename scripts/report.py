#!/usr/bin/env python3
"""make report: build/report/REPORT.md and its plots (PNG, matplotlib from the build venv).

    scripts/report.py [--build build] [--rows 20000]

Sections, each measured by this run unless it says where its numbers come from:
  1. the seed tables side by side: scripts/report_cores.py, report_biped.py, report_dh.py,
     report_fp.py (each runs the C models, the cosimulations and the CLI it quotes);
  2. make bench's results (build/bench/BENCH.md, written by the make bench that make report runs);
  3. plots:
     - biped_errors.png: the C model's error per angle, kinhls ik --backend model minus
       --backend ref (long double), on --rows random two-leg inputs of the seed's workspace;
     - cordic_accuracy.png: the CORDIC cores' largest error against word width
       (test_cordic_accuracy, >= 1e6 inputs per core);
     - throughput.png: results/s of the C models, the double-precision references and the
       Verilated cores (make bench).
"""
import argparse
import json
import os
import random
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

import report_cores  # noqa: E402


def run_script(name, build):
    r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", name), "--build", build],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("report: %s failed:\n%s" % (name, r.stderr[-2000:]))
    return r.stdout


def kinhls_rows(build, args, text):
    r = subprocess.run([os.path.join(build, "release", "bin", "kinhls")] + args, input=text,
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("report: kinhls %s failed: %s" % (" ".join(args), r.stderr[-500:]))
    return [line.split(",") for line in r.stdout.splitlines()[1:]]


# ---- plot 1: the biped IK's errors ----------------------------------------------------------

ANGLES = [("theta1, theta3", 0, 2), ("theta2, theta4", 1, 3), ("theta5, theta8", 4, 7),
          ("theta6, theta9", 5, 8), ("theta7, theta10", 6, 9)]


def biped_errors(build, rows, out_dir):
    g = random.Random(4)
    text = "".join("%d,%d,%d,%d,%d,%d\n" % (g.randint(-40, 40), g.randint(-40, 40), g.randint(-110, -20),
                                            g.randint(-40, 40), g.randint(-40, 40), g.randint(-110, -20))
                   for _ in range(rows))
    args = ["ik", "--l1", "60", "--l2", "60"]
    model = kinhls_rows(build, args, text)
    ref = kinhls_rows(build, args + ["--backend", "ref"], text)
    errs = {name: [] for name, _, _ in ANGLES}
    for m, r in zip(model, ref):
        for name, a, b in ANGLES:
            for col, ok in ((a, m[10] == "ok"), (b, m[11] == "ok")):
                if ok and m[col] != "nan" and r[col] != "nan":
                    errs[name].append(float(m[col]) - float(r[col]))
    fig, axes = plt.subplots(1, 5, figsize=(16, 3.4), sharey=True)
    stats = []
    for ax, (name, _, _) in zip(axes, ANGLES):
        e = [x * 1e9 for x in errs[name]]
        ax.hist(e, bins=60, color="#3b6ea5")
        ax.set_title(name)
        ax.set_xlabel("model - reference (1e-9 rad)")
        stats.append((name, len(e), max(abs(x) for x in e) * 1e-9 if e else float("nan")))
    axes[0].set_ylabel("angles")
    fig.suptitle("Biped IK ik8, C model against the long-double reference: %d random two-leg inputs "
                 "(l1 = l2 = 60), both legs" % rows)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "biped_errors.png"), dpi=110)
    plt.close(fig)
    return stats


# ---- plot 2: CORDIC accuracy against word width ---------------------------------------------

def cordic_accuracy(build, out_dir):
    acc = report_cores.accuracy(os.path.join(build, "release"))
    pts = []
    for core, w in (("cv8", 8), ("cv16", 16), ("cv32", 32)):
        for what, key in (("magnitude", "magnitude"), ("angle", "angle")):
            hit = [v for k, v in acc.get(core, {}).items() if k.startswith(key)]
            if hit:
                pts.append((what, w, hit[0]["max_lsb"], hit[0]["max_abs"]))
    if not pts:
        sys.exit("report: no accuracy lines from test_cordic_accuracy")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.6))
    mag = [p for p in pts if p[0] == "magnitude"]
    ang = [p for p in pts if p[0] == "angle"]
    a1.plot([p[1] for p in mag], [p[2] for p in mag], marker="o")
    a1.axhline(1.0, color="grey", linestyle="--", linewidth=1)
    a1.set_ylim(0, 1.2)
    a1.set_ylabel("largest magnitude error (LSB)")
    a1.set_title("magnitude (dashed: 1 LSB)")
    a2.semilogy([p[1] for p in ang], [p[3] for p in ang], marker="s", color="#c0602a")
    a2.set_ylabel("largest angle error (rad)")
    a2.set_title("angle, over all inputs (short vectors included)")
    for a in (a1, a2):
        a.set_xlabel("word width (bits)")
        a.set_xticks([8, 16, 32])
        a.grid(True, alpha=0.3)
    fig.suptitle("CORDIC vectoring cores cv8, cv16, cv32: C model against long double")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "cordic_accuracy.png"), dpi=110)
    plt.close(fig)
    return pts


# ---- plot 3: throughput ---------------------------------------------------------------------

def throughput(build, out_dir):
    bars = []
    for name in ("bench_dh", "bench_kernels", "bench_rtl"):
        p = os.path.join(build, "bench", name + ".json")
        if not os.path.exists(p):
            sys.exit("report: %s missing (make bench)" % p)
        for b in json.load(open(p))["benchmarks"]:
            if "/puma560/" in b["name"] or "/sanchez5/" in b["name"] or b["name"].startswith(("biped", "rtl")):
                bars.append((b["name"], b["items_per_second"]))
    fig, ax = plt.subplots(figsize=(9, 0.32 * len(bars) + 1.2))
    ax.barh([n for n, _ in bars], [v for _, v in bars], color="#5a8f5a")
    ax.set_xscale("log")
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("results per second, one thread of this CPU (log scale)")
    ax.invert_yaxis()
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_title("C models, double-precision references and Verilated cores (make bench)")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "throughput.png"), dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--rows", type=int, default=20000)
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    out_dir = os.path.join(build, "report")
    os.makedirs(out_dir, exist_ok=True)
    parts = ["# kinhls: the measured report\n",
             "Written by `make report` (scripts/report.py). Every number of ours below was measured "
             "by that run; the seeds' and the peers' numbers are quoted from the papers, as each "
             "table says.\n"]
    for s in ("report_cores.py", "report_biped.py", "report_dh.py", "report_fp.py"):
        parts.append(run_script(s, build))
    bench = os.path.join(build, "bench", "BENCH.md")
    if os.path.exists(bench):
        parts.append(open(bench).read().replace("# make bench", "## make bench", 1))
    stats = biped_errors(build, a.rows, out_dir)
    parts.append("## Plots\n")
    parts.append("![biped errors](biped_errors.png)\n")
    parts.append("| angles | n | largest error (rad) |\n|---|---|---|")
    parts.extend("| %s | %d | %.3g |" % s for s in stats)
    parts.append("")
    cordic_accuracy(build, out_dir)
    parts.append("![CORDIC accuracy](cordic_accuracy.png)\n")
    throughput(build, out_dir)
    parts.append("![throughput](throughput.png)\n")
    with open(os.path.join(out_dir, "REPORT.md"), "w") as f:
        f.write("\n".join(parts) + "\n")
    print("report: %s" % os.path.join(out_dir, "REPORT.md"))


if __name__ == "__main__":
    main()
