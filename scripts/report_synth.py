#!/usr/bin/env python3
"""make report's synthesis table: every generated core and variant, with the place-and-route
results that stand for its sources as they are (scripts/synth_results.py).

    scripts/report_synth.py [--build build] [--jobs 2] [--no-run]

It first synthesizes, --jobs at a time and the longest first, every core of the quick set (the
CORDIC cores, both variants, but for the three pipelined gain-compensation alternatives) that has
no current result in build/synth, so a clean build measures them in this run. The kernels take
from ten minutes to two hours each (the fp32 kernel's place and route alone 96 minutes), past
make report's budget; their rows show the result kept under results/synth/ when its
fingerprint still matches, with its date, and say so. So do the three gain-compensation
pipelines (cv32_none, cv32_mult, cv32_binomial): with them the report took 29m45s after a clean
build on 2 cores (their synthesis 250 to 380 s each), at the 30 minutes it must stay under;
without them about 8 minutes less.
Prints the Markdown table; writes build/report/synth_table.json for the plots.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "scripts"))
import progress  # noqa: E402
import synth  # noqa: E402
import synth_results  # noqa: E402

QUICK = ("cordic",)
# quick-set cores shown from results/synth/ instead (the docstring says why)
KEPT_ONLY = {("cv32_none", "pipe"), ("cv32_mult", "pipe"), ("cv32_binomial", "pipe")}


def longest_first(build):
    """Order of the quick set: pipelined and wider cores take longest (32-bit pipelines 3 to 6
    minutes, the folded and narrow ones under one), so they start first and the two jobs end
    together. The width is the generator's (the core's description)."""
    def key(cv):
        core, variant = cv
        return (variant != "pipe", -synth.find_core(build, core)[1].params.get("width", 0), core)
    return key


def run_one(build, core, variant, prog):
    """synth.py on one core; its progress (stderr) goes through, its summary line (stdout) is kept
    for a failure's message."""
    prog.begin(f"{core} {variant}")
    r = subprocess.run([sys.executable, os.path.join(TOP, "scripts", "synth.py"), "--core", core, "--variant",
                        variant, "--build", build], stdout=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"report_synth: synth.py {core} {variant} failed ({r.returncode}; its messages above)")


class Started(progress.Progress):
    """k of N for jobs that run side by side: each says when it begins; synth.py reports its steps."""

    def begin(self, what):
        with progress._LOCK:
            self.k += 1
            k = self.k
        self.say(f"synthesis {k} of {self.total} begins ({what})")


def placed_here(build, core, variant):
    """Whether build/synth has a current result with both parts (gates and ECP5)."""
    r = synth_results.current(build, core, variant)
    return bool(r["generic"] and r["ecp5"] and r["from"]["ecp5"][0].startswith(os.path.join(build, "synth")))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-run", action="store_true", help="only read the results there are")
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    cores = synth_results.every_core(build)
    if not a.no_run:
        todo = sorted(((c, v) for k, c, v in cores if k in QUICK and (c, v) not in KEPT_ONLY
                       and not placed_here(build, c, v)), key=longest_first(build))
        prog = Started("report_synth", len(todo))
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
            list(ex.map(lambda cv: run_one(build, *cv, prog), todo))
        if todo:
            prog.done(f"{len(todo)} syntheses")
    rows, kept, missing = [], set(), []
    print("## Synthesis: every core and variant\n")
    print("Yosys 0.23 generic gates (GE = NAND + 0.5 NOT + 6 FF, flip-flops included) and the ECP5 "
          "LFE5U-85F-8 through nextpnr-ecp5 (LUT4 slots = LUT4 + 2 CCU2C, core inside an "
          "out-of-context register wrapper, placer seed 1; scripts/synth.py). Results/s = Fmax / II. "
          "A row marked * was not placed by this run: it shows a result kept in results/synth/ or results/pareto/ "
          "(its date), whose fingerprint shows that the sources, the tools and the options are "
          "the same as now.\n")
    print("| kind | core | variant | GE | LUT4 slots | FF | MULT18 | Fmax (MHz) | target | latency (cycles) "
          "| II | results/s | measured |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for kind, core, variant in cores:
        r = synth_results.current(build, core, variant)
        g, e = r["generic"], r["ecp5"]
        if not e:
            # place and route is what every row needs (the kernels have no generic count); a
            # row with only its gate count so far is shown, and listed below as not placed
            missing.append((kind, core, variant))
            if not g:
                continue
        when = sorted({t for _, t in r["from"].values()})
        star = any(not p.startswith(os.path.join(build, "synth")) for p, _ in r["from"].values())
        if star:
            kept.add(core)
        fmax, ii = (e or {}).get("fmax_mhz"), r["ii_cycles"]
        rate = "%.3g" % (fmax * 1e6 / ii) if fmax else "-"
        cell = lambda d, k, f="%s": (f % d[k]) if d and d.get(k) is not None else "-"  # noqa: E731
        print(f"| {kind} | {core} | {variant} | {cell(g, 'ge', '%.0f')} | {cell(e, 'lut4_total')} | "
              f"{cell(e, 'ff')} | {cell(e, 'mult18')} | {synth_results.fmax_cell(e)} | "
              f"{cell(e, 'target_mhz', '%.0f')} | {r['latency_cycles']} | {ii} | {rate} | "
              f"{'* ' if star else ''}{', '.join(when)} |")
        rows.append({"kind": kind, "core": core, "variant": variant, "generic": g, "ecp5": e,
                     "latency_cycles": r["latency_cycles"], "ii_cycles": ii, "kept": star})
    others = [(kind, core, variant, seed) for kind, core, variant in cores
              for seed in synth_results.seeds(build, core, variant) if seed != 1]
    if others:
        print("\nThe same netlists placed again with other placer seeds (kept results whose fingerprints "
              "match; the table above is seed 1 throughout, and the spread between seeds is the "
              "placer's, not the design's):\n")
        print("| core | variant | placer seed | Fmax (MHz) | target | LUT4 slots | seed 1's Fmax | measured |")
        print("|---|---|---|---|---|---|---|---|")
        for kind, core, variant, seed in others:
            r = synth_results.current(build, core, variant, seed=seed)
            e, e1 = r["ecp5"], synth_results.current(build, core, variant)["ecp5"] or {}
            fm, f1 = synth_results.fmax_cell(e), synth_results.fmax_cell(e1)
            print(f"| {core} | {variant} | {seed} | {fm} | {e.get('target_mhz', 0):.0f} | {e.get('lut4_total')} | "
                  f"{f1} | {r['from']['ecp5'][1]} |")
    if missing:
        print(f"\nNot placed by this run and no current kept result ({len(missing)} of {len(cores)}; each is "
              "`make synth CORE=<core> VARIANT=<variant>`, ten minutes to two hours; the floating-point "
              "rows were measured at a 100 MHz target, `python3 scripts/synth.py --core <core> --variant "
              "<variant> --freq 100`, and the kernels (fk5_pipe, fk5_sched, the fp32 DH chains) without "
              "the generic count (`--no-generic`)):\n")
        by = {}
        for kind, core, variant in missing:
            by.setdefault((kind, core), []).append(variant)
        print(", ".join(f"{c} ({'/'.join(v)})" for (k, c), v in by.items()) + "\n")
    os.makedirs(os.path.join(build, "report"), exist_ok=True)
    with open(os.path.join(build, "report", "synth_table.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
