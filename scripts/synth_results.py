"""Synthesis results that stand for the sources as they are now.

A result is a build/synth/*.json written by scripts/synth.py, or a kept copy of one under
results/synth/ (place and route of the large kernels takes up to two hours, longer than make
report may run), or a point of a sweep in results/pareto/<core>.json (scripts/pareto.py keeps each
point's synth.py result there). A result counts only while its fingerprint (synth.py: the
sources' code, the wrapper, the tools' versions and options) equals the one the current sources
give.

    current(build, core, variant) -> {"generic": {...} | None, "ecp5": {...} | None,
                                      "from": {"generic": (path, measured), "ecp5": (...)}}
    seeds(build, core, variant) -> [1, 2, ...]: the placer seeds with a current ECP5 result
    stands(build, core, variant, result) -> whether that result stands for the sources now
    by_fingerprint(build, core, fingerprint) -> (path, result) of the newest with it, or None
"""
import glob
import json
import os

import synth

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KEPT = os.path.join(TOP, "results", "synth")
PARETO = os.path.join(TOP, "results", "pareto")


def _load(p):
    try:
        return json.load(open(p))
    except (OSError, json.JSONDecodeError):
        return None


def _candidates(build, core):
    for d in (os.path.join(build, "synth"), KEPT):
        for p in glob.glob(os.path.join(d, f"{core}_*.json")):
            j = _load(p)
            if j and j.get("core") == core and "fingerprint" in j:
                yield p, j
    p = os.path.join(PARETO, f"{core}.json")
    for pt in (_load(p) or {}).get("points", []):
        j = pt.get("synth") or {}
        if j.get("core") == core and "fingerprint" in j:
            yield p, j


_TOOLS = {}


def tools(build):
    """The versions of Yosys and nextpnr installed now, asked once (a result of other versions is stale)."""
    if not _TOOLS:
        _TOOLS.update(synth.tools(build))
    return _TOOLS


def current(build, core, variant, speed=8, seed=1):
    """The newest results for the ECP5 speed grade and placer seed asked for (any target
    frequency and router: the table shows the target)."""
    meta, top, verilog = synth.sources(build, core, variant)
    best = {"generic": None, "ecp5": None, "from": {}}
    for p, j in _candidates(build, core):
        if j.get("module") != top or j["options"].get("speed") != speed or j["options"].get("seed") != seed:
            continue
        if synth.fingerprint(verilog, meta, top, {**j["options"], **tools(build)}) != j["fingerprint"]:
            continue
        for part in ("generic", "ecp5", "operators"):
            if part in j and (best.get(part) is None or j["measured"] > best["from"][part][1]):
                best[part] = j[part]
                best["from"][part] = (p, j["measured"])
                best["latency_cycles"], best["ii_cycles"] = j["latency_cycles"], j["ii_cycles"]
    return best


def stands(build, core, variant, j):
    """Whether result j of core/variant stands for the sources as they are now, with its own
    options and the tools installed now (False when the core has no such variant any more)."""
    cores = synth.read_cores(os.path.join(build, "gen"))
    if core not in cores or variant not in cores[core][1].variants:
        return False
    meta, top, verilog = synth.sources(build, core, variant)
    return j.get("module") == top and \
        synth.fingerprint(verilog, meta, top, {**j["options"], **tools(build)}) == j.get("fingerprint")


def by_fingerprint(build, core, fingerprint):
    """(path, result) of the newest stored result of core with this fingerprint, or None: the
    same fingerprint is the same sources, wrapper, options and tools, so its numbers are what a
    new run would measure."""
    hits = [(p, j) for p, j in _candidates(build, core) if j["fingerprint"] == fingerprint]
    return max(hits, key=lambda pj: pj[1].get("measured", "")) if hits else None


def seeds(build, core, variant, speed=8):
    """The placer seeds that have a current ECP5 result for this core, in order (seed 1 is what
    the tables show; another seed places the same netlist again, and its Fmax says how much of a
    result is the placer's luck)."""
    top = synth.sources(build, core, variant)[1]
    found = {j["options"].get("seed") for _, j in _candidates(build, core)
             if j.get("module") == top and j["options"].get("speed") == speed and "ecp5" in j}
    return sorted(s for s in found if s is not None and current(build, core, variant, speed, s)["ecp5"])


_BLOCK = {"MULT18X18D": "MULT18 blocks", "DP16KD": "block RAMs", "ALU54B": "ALU54 blocks",
          "TRELLIS_FF": "flip-flops", "TRELLIS_IO": "pins"}


def fmax_cell(e, f="%.2f"):
    """A table's Fmax cell: the achieved MHz, or why there is none (a core larger than the
    device is a result too: its cell counts stand, nextpnr's refusal is quoted in the JSON)."""
    if not e:
        return "-"
    if e.get("fmax_mhz"):
        return f % e["fmax_mhz"]
    err = e.get("error", "")
    used, avail = e.get("placed_comb"), e.get("comb_available")
    over = dict(e.get("overflow") or {})
    if "TRELLIS_COMB" in over and not used:
        # found from synth_ecp5's counts (synth.py --fit-first): a lower bound of the logic cells
        used, avail = over["TRELLIS_COMB"]["used"], over["TRELLIS_COMB"]["available"]
    over.pop("TRELLIS_COMB", None)
    if over or e.get("checked_by"):
        # a hard block the device has too few of (fp43 kernel: MULT18X18D), or counts from Yosys
        return "does not fit the LFE5U-85F (" + "; ".join(
            [f"{u['used']:,} {_BLOCK.get(t, t)} of its {u['available']:,}" for t, u in sorted(over.items())]
            + ([f"{'at least ' if e.get('checked_by') else ''}{100 * used // avail}% of its logic cells"]
               if used and avail else [])) + ")"
    if "no BELs remaining" in err or "exceeds" in err or (used and avail and used > avail):
        return "does not fit the LFE5U-85F" + (f" ({100 * used // avail}% of its logic cells)" if used and avail else "")
    return "no legal placement at this seed" if "legal placement" in err else "not placed"


def where(r, build):
    """Where a result's numbers come from, for a table's note."""
    out = []
    for p, t in sorted(set(r["from"].values())):
        out.append(f"{origin(p, build)}, {t}")
    return "; ".join(out)


def origin(path, build):
    """Which store a result's path is in: build/synth, results/synth or results/pareto."""
    if path.startswith(os.path.join(build, "synth")):
        return "build/synth"
    return "kept in results/pareto" if path.startswith(PARETO) else "kept in results/synth"


def every_core(build):
    """(kind, core, variant) of every generated core and kernel, in synth.py --all's order."""
    out = []
    for core, (_, m) in synth.read_cores(os.path.join(build, "gen")).items():
        out.extend((m.kind, core, v) for v in m.variants)
    return out
