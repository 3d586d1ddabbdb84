#!/usr/bin/env python3
"""make report: build/report/REPORT.md and its plots (PNG, matplotlib from the build venv).

    scripts/report.py [--build build] [--rows 20000]

Sections, each measured by this run unless it says where its numbers come from:
  1. the seed tables side by side: scripts/report_cores.py, report_biped.py, report_dh.py,
     report_fp.py (each runs the C models, the cosimulations and the CLI it quotes);
     the synthesis table of every core and variant (report_synth.py, which places the quick set
     and shows kept results for the rest, marked) and the cosimulation counts (report_cosim.py);
  2. make bench's results (build/bench/BENCH.md, written by the make bench that make report runs);
  3. plots:
     - biped_errors.png: the C model's error per angle, kinhls ik --backend model minus
       --backend ref (long double), on --rows random two-leg inputs of the seed's workspace;
     - cordic_accuracy.png: the CORDIC cores' largest error against word width
       (test_cordic_accuracy, >= 1e6 inputs per core);
     - throughput.png: results/s of the C models, the double-precision references and the
       Verilated cores (make bench);
     - latency_fmax.png: latency in cycles and in ns against Fmax, every placed core;
     - cordic_iterations.png, cordic_pareto.png: the design-space sweep of scripts/sweep_cordic.py
       (rtl_gen writes every point; accuracy of the C model, area of the pipelined core);
     - pareto_<core>.png and a table per core: the area-throughput fronts of make pareto kept in
       results/pareto/, the points whose fingerprints match (report_pareto.py).
On stderr: the step that runs, k of N, and the time so far, again every minute.
"""
import argparse
import json
import os
import random
import shutil
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

import progress  # noqa: E402
import report_cores  # noqa: E402
import report_pareto  # noqa: E402
import report_run  # noqa: E402


def run_script(name, build):
    """A section script's Markdown (its stdout); its stderr, progress included, goes through."""
    r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", name), "--build", build],
                       stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit("report: %s failed (%d; its messages above)" % (name, r.returncode))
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


# ---- plots 4, 5: the CORDIC design-space sweep (scripts/sweep_cordic.py, through rtl_gen) --------

def sweep(build, out_dir):
    # the project's Python (rtl_gen reads robot files with PyYAML, which the plotting venv lacks)
    r = subprocess.run(["python3", os.path.join(TOP, "scripts", "sweep_cordic.py"), "--build", build],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("report: sweep_cordic.py failed:\n%s" % (r.stdout + r.stderr)[-2000:])
    pts = json.load(open(os.path.join(build, "sweep", "sweep.json")))
    widths = sorted({p["width"] for p in pts})
    colors = dict(zip(widths, ["#3b6ea5", "#c0602a", "#5a8f5a", "#8a5aa5", "#a58a3b", "#444444"]))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for w in widths:
        row = sorted((p for p in pts if p["width"] == w), key=lambda p: p["iterations"])
        n = [p["iterations"] for p in row]
        a1.semilogy(n, [p["max_angle_rad"] for p in row], marker="o", color=colors[w], label="W = %d" % w)
        a1.axhline(row[0]["angle_lsb_rad"], color=colors[w], linestyle=":", linewidth=1)
        a2.semilogy(n, [p["max_mag_lsb"] for p in row], marker="s", color=colors[w], label="W = %d" % w)
    a1.set_ylabel("largest angle error (rad)")
    a1.set_title("angle, |(x, y)| >= 2^(W-2) (dotted: 1 angle LSB)")
    a2.axhline(1.0, color="grey", linestyle="--", linewidth=1)
    a2.set_ylabel("largest magnitude error (output LSB)")
    a2.set_title("magnitude (dashed: 1 LSB)")
    for a in (a1, a2):
        a.set_xlabel("iterations N")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("CORDIC vectoring against iterations and word width W: C model vs long double, "
                 "%d random inputs per point" % pts[0]["inputs"])
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "cordic_iterations.png"), dpi=110)
    plt.close(fig)
    # area-accuracy: a point is on the front when no other is both smaller and more accurate
    front = [p for p in pts if not any(q["ge"] <= p["ge"] and q["max_angle_rad"] < p["max_angle_rad"] or
                                       q["ge"] < p["ge"] and q["max_angle_rad"] <= p["max_angle_rad"] for q in pts)]
    front.sort(key=lambda p: p["ge"])
    fig, ax = plt.subplots(figsize=(8, 4.6))
    for w in widths:
        row = [p for p in pts if p["width"] == w]
        ax.scatter([p["ge"] for p in row], [p["max_angle_rad"] for p in row], color=colors[w], s=18,
                   label="W = %d" % w)
    ax.plot([p["ge"] for p in front], [p["max_angle_rad"] for p in front], color="black", linewidth=1,
            drawstyle="steps-post", label="Pareto front")
    for p in front:
        ax.annotate("%d/%d" % (p["width"], p["iterations"]), (p["ge"], p["max_angle_rad"]), fontsize=7,
                    xytext=(3, 3), textcoords="offset points")
    ax.set_yscale("log")
    ax.set_xlabel("area of the pipelined core (gate equivalents, Yosys NAND/NOT/DFF)")
    ax.set_ylabel("largest angle error (rad)")
    ax.set_title("CORDIC vectoring design space (labels on the front: W/N)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "cordic_pareto.png"), dpi=110)
    plt.close(fig)
    return pts, front


# ---- plot 6: latency against Fmax (the synthesis table) --------------------------------------

def latency_fmax(build, out_dir):
    rows = [r for r in json.load(open(os.path.join(build, "report", "synth_table.json")))
            if r["ecp5"] and r["ecp5"].get("fmax_mhz")]
    if not rows:
        sys.exit("report: no placed core in the synthesis table")
    kinds = sorted({r["kind"] for r in rows})
    colors = dict(zip(kinds, ["#3b6ea5", "#c0602a", "#5a8f5a", "#8a5aa5", "#a58a3b", "#444444"]))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4))
    for k in kinds:
        rr = [r for r in rows if r["kind"] == k]
        f = [r["ecp5"]["fmax_mhz"] for r in rr]
        a1.scatter(f, [r["latency_cycles"] for r in rr], color=colors[k], s=20, label=k)
        a2.scatter(f, [r["latency_cycles"] * 1e3 / r["ecp5"]["fmax_mhz"] for r in rr], color=colors[k], s=20,
                   label=k)
        for r, x in zip(rr, f):
            a2.annotate("%s %s" % (r["core"], r["variant"]), (x, r["latency_cycles"] * 1e3 / x), fontsize=6,
                        xytext=(2, 2), textcoords="offset points")
    a1.set_ylabel("latency (cycles)")
    a2.set_ylabel("latency (ns) = cycles / Fmax")
    for a in (a1, a2):
        a.set_yscale("log")
        a.set_xlabel("Fmax on the ECP5 LFE5U-85F-8 (MHz, nextpnr)")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("Latency against clock, every placed core of the synthesis table")
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "latency_fmax.png"), dpi=110)
    plt.close(fig)
    return len(rows)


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
    runs = os.path.join(out_dir, "runs")  # one run of each program for every section (report_run.py)
    shutil.rmtree(runs, ignore_errors=True)
    os.makedirs(runs)
    os.environ[report_run.ENV] = runs
    parts = ["# kinhls: the measured report\n",
             "Written by `make report` (scripts/report.py). Every number of ours below was measured "
             "by that run; the seeds' and the peers' numbers are quoted from the papers, as each "
             "table says.\n"]
    prog = progress.Progress("report", 12)
    # the synthesis runs first: the seed tables show its results (build/synth) in their own
    # columns, and before it a clean build has none to show
    with prog.step("synthesis of the quick set, report_synth.py"):
        synth_table = run_script("report_synth.py", build)
    for s in ("report_cores.py", "report_biped.py", "report_dh.py", "report_fp.py"):
        with prog.step(s):
            parts.append(run_script(s, build))
    parts.append(synth_table)
    with prog.step("cosimulation counts, report_cosim.py"):
        parts.append(run_script("report_cosim.py", build))
    bench = os.path.join(build, "bench", "BENCH.md")
    if os.path.exists(bench):
        parts.append(open(bench).read().replace("# make bench", "## make bench", 1))
    with prog.step("plot of the biped IK's errors"):
        stats = biped_errors(build, a.rows, out_dir)
    parts.append("## Plots\n")
    parts.append("![biped errors](biped_errors.png)\n")
    parts.append("| angles | n | largest error (rad) |\n|---|---|---|")
    parts.extend("| %s | %d | %.3g |" % s for s in stats)
    parts.append("")
    with prog.step("plot of the CORDIC accuracy"):
        cordic_accuracy(build, out_dir)
    parts.append("![CORDIC accuracy](cordic_accuracy.png)\n")
    with prog.step("plot of the throughput"):
        throughput(build, out_dir)
    parts.append("![throughput](throughput.png)\n")
    with prog.step("plot of latency against Fmax"):
        n = latency_fmax(build, out_dir)
    parts.append("![latency against Fmax](latency_fmax.png)\n")
    parts.append("(%d placed cores from the synthesis table above.)\n" % n)
    with prog.step("the CORDIC design-space sweep, sweep_cordic.py"):
        pts, front = sweep(build, out_dir)
    parts.append("### CORDIC design space\n")
    parts.append("scripts/sweep_cordic.py generated %d circular vectoring cores with rtl_gen (word width W "
                 "%s, iterations 4 to W + 2) and measured each: the C model against long double, and the "
                 "pipelined core's area (Yosys generic gates).\n" % (len(pts), ", ".join(sorted({str(p["width"]) for p in pts}, key=int))))
    parts.append("![CORDIC accuracy against iterations](cordic_iterations.png)\n")
    parts.append("![CORDIC area against accuracy](cordic_pareto.png)\n")
    parts.append("| W | N | GE | latency (cycles) | largest angle error (rad) | largest magnitude error (LSB) |")
    parts.append("|---|---|---|---|---|---|")
    parts.extend("| %d | %d | %.0f | %d | %.3g | %.3g |" % (p["width"], p["iterations"], p["ge"], p["latency_cycles"],
                                                         p["max_angle_rad"], p["max_mag_lsb"]) for p in front)
    parts.append("\nThe Pareto front above: no other point of the sweep is both smaller and more accurate.\n")
    with prog.step("the area-throughput fronts, report_pareto.py"):
        parts.append(report_pareto.section(build, out_dir))
    with open(os.path.join(out_dir, "REPORT.md"), "w") as f:
        f.write("\n".join(parts) + "\n")
    print("report: %s" % os.path.join(out_dir, "REPORT.md"))
    prog.done()


if __name__ == "__main__":
    main()
