#!/usr/bin/env python3
"""make report's area-throughput fronts: the sweeps of `make pareto` (scripts/pareto.py) kept in
results/pareto/<core>.json, a table and a plot per core.

    scripts/report_pareto.py [--build build] [--plots DIR]

A kept point is shown only while its fingerprint matches the sources as they are now, its own
options and the tools installed now (synth_results.stands), as the synthesis table does for
results/synth; the front is taken again over the points shown. A point that no longer stands
is listed under its table with the command that measures it again.
Prints the Markdown; with --plots, writes pareto_<core>.png there (matplotlib, the build venv).
"""
import argparse
import glob
import json
import os
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import pareto  # noqa: E402
import synth_results  # noqa: E402


def fronts(build, kept=synth_results.PARETO):
    """[(core, the points that stand, with the front over them, the points that do not)], one per
    kept sweep, by core name."""
    out = []
    for p in sorted(glob.glob(os.path.join(kept, "*.json"))):
        with open(p) as f:
            doc = json.load(f)
        core, stand, stale = doc["core"], [], []
        for pt in doc.get("points", []):
            (stand if synth_results.stands(build, core, pt["variant"], pt.get("synth") or {}) else stale).append(
                dict(pt))
        out.append((core, pareto.mark_front(stand), stale))
    return out


def plot(core, points, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    placed = [p for p in points if p["on_front"] is not None]
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    ax.scatter([p["lut4"] for p in placed], [p["results_per_s"] for p in placed], color="#3b6ea5", s=24,
               label="measured point", zorder=3)
    on = sorted((p for p in placed if p["on_front"]), key=lambda p: p["lut4"])
    ax.plot([p["lut4"] for p in on], [p["results_per_s"] for p in on], color="black", linewidth=1,
            drawstyle="steps-post", label="front: no other point is as small and as fast, and better in one")
    seen = {}
    for p in sorted(placed, key=lambda p: -p["results_per_s"]):
        # points of one area (cv8's pipe and ii1) get their labels one under the other
        k = seen[p["lut4"]] = seen.get(p["lut4"], -1) + 1
        ax.annotate(f"{p['variant']} (II {p['ii']})", (p["lut4"], p["results_per_s"]), fontsize=7,
                    xytext=(3, 3 - 10 * k), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("area: ECP5 LUT4 slots (LUT4 + 2 CCU2C, synth_ecp5)")
    ax.set_ylabel("throughput: results/s = Fmax / II (nextpnr)")
    ax.set_title(f"{core}: area against throughput, one point per II (make pareto CORE={core})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def section(build, plots=None, kept=synth_results.PARETO):
    """The report's Markdown; plots: the directory of the PNGs, or None for none."""
    found = fronts(build, kept)
    parts = ["## Area against throughput: the sweeps over II\n",
             "`make pareto CORE=<core>` (scripts/pareto.py) synthesizes a core's kernel at each II its "
             "manifest has, through Dask distributed, and keeps the points in results/pareto/<core>.json. "
             "Shown here: the points whose fingerprints match the sources, options and tools as they "
             "are now; the front is taken over them (no other point has at most its LUT4 slots and at least "
             "its results/s, better in one). LUT4 slots = LUT4 + 2 CCU2C, results/s = Fmax / II, ECP5 "
             "LFE5U-85F-8 through nextpnr-ecp5, core in the out-of-context wrapper (as the synthesis table).\n"]
    if not found:
        parts.append("No sweep is kept in results/pareto/ (`make pareto CORE=<core>`).\n")
    for core, stand, stale in found:
        parts.append(f"### {core}\n")
        if stand:
            if plots and any(p["on_front"] is not None for p in stand):
                plot(core, stand, os.path.join(plots, f"pareto_{core}.png"))
                parts.append(f"![{core}: area against throughput](pareto_{core}.png)\n")
            parts.append(pareto.table(stand) + "\n")
        if stale:
            parts.append(f"Not shown, their fingerprints no longer match ({len(stale)} of {len(stand) + len(stale)}): "
                         + ", ".join(f"{p['variant']} (II {p['ii']}, measured {p['measured']})" for p in stale)
                         + f"; `make pareto CORE={core} POINTS={','.join(p['variant'] for p in stale)}` measures "
                         "them again.\n")
    return "\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--plots", help="directory for pareto_<core>.png")
    a = ap.parse_args()
    print(section(os.path.abspath(a.build), a.plots))


if __name__ == "__main__":
    main()
