#!/usr/bin/env python3
"""make pareto: the area-throughput front of one core, over its kernel's variants at their IIs.

    scripts/pareto.py --core fp24 [--points 36,5 | --points fk5_ii36,fk5_ii5] [--scheduler ADDRESS]
                      [--freq 150] [--seed 1] [--speed 8] [--router router1] [--no-generic]
                      [--fit-first] [--one-yosys] [--build build]

Points. By default every variant of the core's kernel (synth.kernel_variants: the variants that
compute the same item, each at the II its manifest gives), the largest II first, which is the
smallest and quickest synthesis first. --points names a subset: variant names, or IIs, an II
choosing its variant as `synth.py --ii` does.

Each point is one scripts/synth.py run (Yosys generic gates, synth_ecp5, nextpnr-ecp5). Its
fingerprint (synth.fingerprint: the Verilog's code, the wrapper, the options, the tools'
versions) is computed first, and a point with a stored result of the same fingerprint
(build/synth, results/pareto/<core>.json, results/synth; synth_results.by_fingerprint) is not
synthesized again; stderr names each such point and where its numbers come from.

The remaining points run as tasks of Dask distributed: on a LocalCluster of this machine, sized
to its memory (one large synthesis takes about 20 GB: max(1, min(cpus, GiB // 20)) worker
processes of one thread each), or with --scheduler ADDRESS on a Dask scheduler whose workers
may be other machines. A worker runs synth.py from the checkout at the same path as here with
`make rtl` done (or a shared file system): each result carries its fingerprint, and one that
differs from the fingerprint computed here is refused, never mixed into the front.

Writes results/pareto/<core>.json and .csv: per point GE, LUT4 slots (LUT4 + 2 CCU2C), FF,
MULT18, Fmax, results/s = Fmax / II, results/s per 1,000 LUT4 slots, latency in cycles and in
ns, whether it is on the front, placer seed, date and fingerprint. A point is on the front
when no other point has at most its LUT4 slots and at least its results/s, and is better in
one of the two (points without a place-and-route result have neither and are not compared).
Points of an earlier sweep of the same core whose variants this run does not measure are kept
while their fingerprints still stand. Exit status 2 for a bad --points (an II no variant has, a
name the core lacks), 1 when a synthesis failed (the file then holds the points that did not).
"""
import argparse
import csv
import datetime
import json
import os
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCRIPTS = os.path.join(TOP, "scripts")
sys.path.insert(0, SCRIPTS)
import progress  # noqa: E402
import synth  # noqa: E402
import synth_results  # noqa: E402

OUT = os.path.join(TOP, "results", "pareto")
GB_PER_SYNTHESIS = 20  # the memory of one large synthesis (Yosys on a floating-point kernel)
TOPIC = "kinhls-synth"  # the workers' progress lines, relayed to this script's stderr
STARTED = "kinhls-started"  # a worker began a point: (variant, worker address)
COLUMNS = ["core", "variant", "ii", "latency_cycles", "latency_ns", "ge", "lut4", "ff", "mult18", "fmax_mhz",
           "results_per_s", "results_per_s_per_klut4", "on_front", "seed", "measured", "fingerprint"]


class Refused(Exception):
    """A request this script cannot honour: exit status 2 with the message."""


def local_workers(cpus, mem_bytes):
    """Workers of a LocalCluster here: one synthesis each, as many as the memory holds and no
    more than the cores."""
    return max(1, min(cpus, mem_bytes // 2**30 // GB_PER_SYNTHESIS))


def select(desc, points=None):
    """The variants to measure, largest II first (ties in the manifest's order). points: variant
    names and IIs (ints or their text); None: the kernel's variants (synth.kernel_variants)."""
    if points is None:
        names = synth.kernel_variants(desc)
        if names is None:
            layouts = {}
            for v, x in desc.variants.items():
                layouts.setdefault(x.layout, []).append(v)
            raise Refused(f"'{desc.name}' has variants of several kernels (item layouts: "
                          + "; ".join(f"{k or '-'}: {', '.join(vs)}" for k, vs in layouts.items())
                          + "); name the points with --points (POINTS=)")
    else:
        names = []
        for p in points:
            p = str(p).strip()
            if p.isdigit():
                try:
                    v, note = synth.variant_for_ii(desc, int(p))
                except LookupError as e:
                    raise Refused(str(e)) from None
                if note:
                    progress.say(f"pareto: {note}")
            elif p in desc.variants:
                v = p
            else:
                raise Refused(f"'{desc.name}' has no variant '{p}' (it has {', '.join(desc.variants)}; "
                              f"its IIs: {synth.iis(desc)})")
            if v not in names:
                names.append(v)
        if not names:
            raise Refused("--points names no point")
    order = list(desc.variants)
    return sorted(names, key=lambda v: (-desc.variants[v].ii, order.index(v)))


def front(points):
    """The indices of the points on the area-throughput front: no other point has at most its
    LUT4 slots and at least its results/s and is strictly better in one of them. Points without
    either number are not on it and are not compared."""
    have = [i for i, p in enumerate(points) if p.get("lut4") is not None and p.get("results_per_s")]
    out = set()
    for i in have:
        a, r = points[i]["lut4"], points[i]["results_per_s"]
        if not any(points[j]["lut4"] <= a and points[j]["results_per_s"] >= r
                   and (points[j]["lut4"] < a or points[j]["results_per_s"] > r) for j in have if j != i):
            out.add(i)
    return out


def mark_front(points):
    """Each point's on_front: True, False, or None for a point without both numbers."""
    on = front(points)
    for i, p in enumerate(points):
        p["on_front"] = (i in on) if p.get("lut4") is not None and p.get("results_per_s") else None
    return points


def summary(res, variant):
    """The point of variant from its synth.py result (the result itself kept under "synth"; its
    own "variant" has synth.py's --tag, a point's has not)."""
    g, e = res.get("generic") or {}, res.get("ecp5") or {}
    fmax, ii, lat, lut = e.get("fmax_mhz"), res["ii_cycles"], res["latency_cycles"], e.get("lut4_total")
    rps = fmax * 1e6 / ii if fmax else None
    return {"core": res["core"], "variant": variant, "module": res["module"], "ii": ii,
            "latency_cycles": lat, "latency_ns": round(lat * 1e3 / fmax, 2) if fmax else None,
            "ge": g.get("ge"), "lut4": lut, "ff": e.get("ff"), "mult18": e.get("mult18"), "fmax_mhz": fmax,
            **({"fmax_note": synth_results.fmax_cell(e)} if e and not fmax else {}),
            "results_per_s": round(rps) if rps else None,
            "results_per_s_per_klut4": round(rps * 1000 / lut) if rps and lut else None,
            "on_front": None, "seed": res["options"].get("seed"), "measured": res["measured"],
            "fingerprint": res["fingerprint"], "synth": res}


def synth_argv(args):
    """synth.py's options for these (the fingerprint's options, and how to run)."""
    a = ["--freq", str(args.freq), "--seed", str(args.seed), "--speed", str(args.speed), "--router", args.router,
         "--wrap", args.wrap]
    a += [f for f, on in (("--no-generic", args.no_generic), ("--no-ecp5", args.no_ecp5),
                          ("--fit-first", args.fit_first), ("--one-yosys", args.one_yosys)) if on]
    return a + (["--tag", f"_s{args.seed}"] if args.seed != 1 else [])


def plan(build, core, names, opts, argv):
    """One job per point: what a worker needs to run it, the file synth.py writes its result to
    and the fingerprint that result must have."""
    tag = argv[argv.index("--tag") + 1] if "--tag" in argv else ""
    jobs = []
    for v in names:
        meta, top, verilog = synth.sources(build, core, v)
        jobs.append({"top": TOP, "build": build, "core": core, "variant": v, "ii": meta["ii"], "module": top,
                     "argv": argv, "out": os.path.join(build, "synth", f"{core}_{v}{tag}.json"),
                     "fingerprint": synth.fingerprint(verilog, meta, top, opts)})
    return jobs


def synth_job(job):
    """A point on a Dask worker: scripts/synth.py in a process of its own, its progress lines
    relayed to the client; the result it wrote."""
    import subprocess  # a worker imports this function's needs itself
    try:
        from distributed import get_worker
        worker = get_worker()
    except (ImportError, ValueError):
        worker = None
    cmd = [sys.executable, os.path.join(job["top"], "scripts", "synth.py"), "--core", job["core"],
           "--variant", job["variant"], "--build", job["build"], *job["argv"]]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    tail = []
    for line in p.stdout:
        tail = (tail + [line.rstrip()])[-20:]
        if worker:
            worker.log_event(TOPIC, line.rstrip())
    if p.wait() != 0:
        raise RuntimeError(f"synth.py {job['core']} {job['variant']} failed ({p.returncode}):\n" + "\n".join(tail))
    with open(job["out"]) as f:
        return json.load(f)


def task(synthesize, job):
    """What a worker runs for a point: it says that it began (a point waiting for a worker is not
    running yet), then synthesize(job)."""
    from distributed import get_worker
    w = get_worker()
    w.log_event(STARTED, [job["variant"], w.address])
    return synthesize(job)


def run_jobs(client, jobs, synthesize, label, every=progress.EVERY):
    """Every job as a Dask task on client: ({variant: result}, {variant: error}); progress on
    stderr (each point as it begins and ends, k of N, and which run, at least every `every`
    seconds)."""
    from distributed import wait
    t0 = time.monotonic()
    running = {}

    def began(ev):
        v, where = ev[1]
        running[v] = where
        progress.say(f"{label}: {v} began on {where}, {progress.elapsed(time.monotonic() - t0)}")
    client.subscribe_topic(TOPIC, lambda ev: progress.say(f"  {ev[1]}"))
    client.subscribe_topic(STARTED, began)
    futs = {client.submit(task, synthesize, j, pure=False, priority=len(jobs) - i,
                          key=f"synth-{j['core']}-{j['variant']}-{j['fingerprint'][:16]}"): j
            for i, j in enumerate(jobs)}
    results, errors, pending = {}, {}, set(futs)
    while pending:
        try:
            done = wait(list(pending), timeout=every, return_when="FIRST_COMPLETED").done
        except TimeoutError:
            done = set()
        for f in done:
            pending.discard(f)
            j = futs[f]
            running.pop(j["variant"], None)
            try:
                res = f.result()
                if res.get("fingerprint") != j["fingerprint"]:
                    raise RuntimeError("the worker's result has another fingerprint: its sources, tools or "
                                       "options differ from this tree's")
                results[j["variant"]] = res
                ec = res.get("ecp5") or {}
                progress.say(f"{label}: {j['variant']} (II {j['ii']}) measured: LUT4 slots {ec.get('lut4_total')}, "
                             f"Fmax {ec.get('fmax_mhz')} MHz, {progress.elapsed(time.monotonic() - t0)}")
            except Exception as e:  # a failed point: reported, the others go on
                errors[j["variant"]] = str(e)
                progress.say(f"{label}: {j['variant']} (II {j['ii']}) failed, "
                             f"{progress.elapsed(time.monotonic() - t0)}")
        names = [futs[f]["variant"] for f in pending if futs[f]["variant"] in running]
        progress.say(f"{label}: {len(futs) - len(pending)} of {len(futs)} points done"
                     + (f", running: {', '.join(names)}" if names else "")
                     + (f", waiting: {len(pending) - len(names)}" if len(pending) > len(names) else "")
                     + f", {progress.elapsed(time.monotonic() - t0)}")
    client.unsubscribe_topic(TOPIC)
    client.unsubscribe_topic(STARTED)
    return results, errors


def connect(scheduler):
    """(client, cluster): of the scheduler at that address, or of a LocalCluster sized here."""
    from distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler), None
    # a worker process imports this script's modules (the task's function) from scripts/
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [SCRIPTS, os.environ.get("PYTHONPATH")]))
    n = local_workers(os.cpu_count() or 1, os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    progress.say(f"pareto: a LocalCluster of {n} worker process{'es' if n > 1 else ''}, one thread each")
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                           dashboard_address=None, memory_limit=0)
    return Client(cluster), cluster


def sweep(build, core, names, opts, argv, connect_to=lambda: connect(None), synthesize=synth_job, out_dir=OUT):
    """Measures the points (cached ones read), writes <out_dir>/<core>.json and .csv; (points,
    errors). connect_to() gives (client, cluster) and is called only when a point must run."""
    label = f"pareto {core}"
    jobs = plan(build, core, names, opts, argv)
    results, todo = {}, []
    for j in jobs:
        hit = synth_results.by_fingerprint(build, core, j["fingerprint"])
        if hit:
            progress.say(f"{label}: {j['variant']} (II {j['ii']}) cached, fingerprint {j['fingerprint'][:12]}: "
                         f"{synth_results.origin(hit[0], build)} ({os.path.relpath(hit[0], TOP)}), "
                         f"measured {hit[1].get('measured')}")
            results[j["variant"]] = hit[1]
        else:
            todo.append(j)
    progress.say(f"{label}: {len(jobs)} points, {len(jobs) - len(todo)} cached, {len(todo)} to synthesize"
                 + (f" ({', '.join(j['variant'] for j in todo)})" if todo else ""))
    errors = {}
    if todo:
        client, cluster = connect_to()
        try:
            got, errors = run_jobs(client, todo, synthesize, label)
        finally:
            client.close()
            if cluster:
                cluster.close()
        for j in todo:
            if j["variant"] in got:
                # the worker may be another machine: this tree's build/synth gets the result too
                os.makedirs(os.path.dirname(j["out"]), exist_ok=True)
                with open(j["out"], "w") as f:
                    json.dump(got[j["variant"]], f, indent=2)
                results[j["variant"]] = got[j["variant"]]
    points = [summary(results[v], v) for v in names if v in results]
    points += kept_points(build, core, names, out_dir, label)
    points.sort(key=lambda p: -p["ii"])
    write(core, mark_front(points), out_dir)
    return points, errors


def kept_points(build, core, names, out_dir, label):
    """The points of an earlier sweep of core whose variants are not among names and whose
    fingerprints still stand."""
    p = os.path.join(out_dir, f"{core}.json")
    if not os.path.exists(p):
        return []
    out = []
    with open(p) as f:
        earlier = json.load(f).get("points", [])
    for pt in earlier:
        if pt["variant"] in names:
            continue
        if synth_results.stands(build, core, pt["variant"], pt["synth"]):
            out.append(pt)
        else:
            progress.say(f"{label}: dropped the earlier point {pt['variant']} (measured {pt['measured']}): its "
                         "fingerprint no longer matches the sources, tools or options")
    return out


def write(core, points, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    doc = {"schema": "kinhls-pareto/1", "core": core,
           "front": "non-dominated in lut4 (LUT4 slots = LUT4 + 2 CCU2C, fewer is better) against "
                    "results_per_s (Fmax / II, more is better)",
           "written": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
           "points": points}
    with open(os.path.join(out_dir, f"{core}.json"), "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    with open(os.path.join(out_dir, f"{core}.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for p in points:
            w.writerow(["" if p.get(c) is None else p[c] for c in COLUMNS])


def table(points):
    """The points as a Markdown table."""
    num = lambda v, f="%s": "-" if v is None else f % v  # noqa: E731
    rows = ["| variant | II | GE | LUT4 slots | FF | MULT18 | Fmax (MHz) | results/s | results/s per 1k LUT4 "
            "| latency (cycles) | latency (ns) | on the front | seed | measured |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in points:
        rows.append(f"| {p['variant']} | {p['ii']} | {num(p['ge'], '%.0f')} | {num(p['lut4'])} | {num(p['ff'])} | "
                    f"{num(p['mult18'])} | {p.get('fmax_note') or num(p['fmax_mhz'], '%.2f')} | "
                    f"{num(p['results_per_s'], '%.4g')} | {num(p['results_per_s_per_klut4'], '%.4g')} | "
                    f"{p['latency_cycles']} | {num(p['latency_ns'], '%.1f')} | "
                    f"{ {True: 'yes', False: 'no', None: '-'}[p['on_front']] } | {p['seed']} | {p['measured']} |")
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--core", required=True)
    ap.add_argument("--points", help="variant names and IIs, separated by commas or spaces (default: every "
                                     "variant of the core's kernel)")
    ap.add_argument("--scheduler", help="address of a Dask scheduler (default: a LocalCluster here)")
    ap.add_argument("--build", default=os.path.join(TOP, "build"))
    ap.add_argument("--out", default=OUT, help="where <core>.json and .csv go (default results/pareto)")
    ap.add_argument("--freq", type=float, default=150.0, help="nextpnr target in MHz")
    ap.add_argument("--seed", type=int, default=1, help="placer seed")
    ap.add_argument("--speed", type=int, choices=(6, 7, 8), default=8, help="ECP5 speed grade")
    ap.add_argument("--router", choices=("router1", "router2"), default="router1")
    ap.add_argument("--wrap", choices=synth.WRAPS, default="tree", help="synth.py --wrap for each point")
    ap.add_argument("--no-generic", action="store_true", help="no Yosys generic gate count (no GE)")
    ap.add_argument("--no-ecp5", action="store_true",
                    help="gate counts only (no LUT4, Fmax or front: a quick look at each point's size)")
    ap.add_argument("--fit-first", action="store_true", help="synth.py --fit-first for each point")
    ap.add_argument("--one-yosys", action="store_true", help="synth.py --one-yosys for each point")
    args = ap.parse_args()
    build = os.path.abspath(args.build)
    t0 = time.monotonic()
    try:
        desc = synth.find_core(build, args.core)[1]
        names = select(desc, args.points.replace(",", " ").split() if args.points is not None else None)
    except Refused as e:
        print(f"pareto: {e}", file=sys.stderr)
        sys.exit(2)
    args.reuse_netlist = False  # synth.options reads it
    opts = synth.options(args, build)
    progress.say(f"pareto {args.core}: points " + ", ".join(f"{v} (II {desc.variants[v].ii})" for v in names))
    points, errors = sweep(build, args.core, names, opts, synth_argv(args),
                           connect_to=lambda: connect(args.scheduler), out_dir=os.path.abspath(args.out))
    print(f"## {args.core}: area against throughput\n")
    print(table(points))
    print(f"\n-> {os.path.join(args.out, args.core)}.json, .csv")
    for v, e in errors.items():
        print(f"pareto: {args.core} {v}: {e}", file=sys.stderr)
    progress.say(f"pareto {args.core}: {len(points)} points written, {len(errors)} failed, "
                 f"{progress.elapsed(time.monotonic() - t0)}")
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
