"""A generated tree of two small cores for the sweep's tests, and synthesis functions that stand
in for scripts/synth.py (a real one takes minutes): importable by Dask's worker processes, which
is why they live in a module of their own.

Every call of a fake synthesis appends a line to <build>/calls.txt (the worker may be another
process), so a test counts the syntheses that really ran.
"""
import datetime
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, TOP)
from rtl_gen.manifest import CoreDesc, Port, Variant  # noqa: E402

TOOLS = {"yosys": "fake yosys", "nextpnr": "fake nextpnr"}  # no tool is asked in these tests


def _module(name, ii):
    return (f"module {name} (input wire clk, input wire rst, input wire s_valid, output wire s_ready,\n"
            f"    input wire [7:0] s_x, output reg m_valid, input wire m_ready, output reg [7:0] m_y);\n"
            f"    // one result per {ii} cycles\n"
            f"    assign s_ready = m_ready;\n"
            f"    always @(posedge clk) begin m_valid <= s_valid; m_y <= s_x + 8'd{ii}; end\nendmodule\n")


def make_tree(build, cores):
    """build/gen with cores {name: [(variant, ii, layout), ...]} as rtl_gen all would index them."""
    gen = os.path.join(build, "gen")
    index = {}
    for core, variants in cores.items():
        d = os.path.join(gen, core)
        os.makedirs(d, exist_ok=True)
        vs = {}
        for v, ii, layout in variants:
            mod = f"kh_{core}_{v}"
            with open(os.path.join(d, mod + ".v"), "w") as f:
                f.write(_module(mod, ii))
            vs[v] = Variant(mod, [mod + ".v"], 2 * ii + 3, ii, [Port("s_x", "in", 8), Port("m_y", "out", 8)],
                            layout=layout)
        desc = CoreDesc(kind="cordic", name=core, variants=vs)
        with open(os.path.join(d, "manifest.json"), "w") as f:
            f.write(desc.to_json())
        index[core] = {"kind": "cordic", "dir": core}
    with open(os.path.join(gen, "cores.json"), "w") as f:
        json.dump(index, f)
    return gen


def calls(build):
    p = os.path.join(build, "calls.txt")
    if not os.path.exists(p):
        return []
    with open(p) as f:
        return f.read().split()


def result(job, lut4, fmax, fingerprint=None):
    """A result as synth.py writes one, with these numbers (its variant with synth.py's --tag)."""
    argv = job.get("argv", [])
    tag = argv[argv.index("--tag") + 1] if "--tag" in argv else ""
    return {"core": job["core"], "variant": job["variant"] + tag, "module": job["module"],
            "latency_cycles": 2 * job["ii"] + 3, "ii_cycles": job["ii"],
            "options": {"generic": True, "ecp5": True, "freq": 150.0, "seed": 1, "speed": 8, "router": "router1",
                        **TOOLS},
            "fingerprint": fingerprint or job["fingerprint"], "generic": {"ge": 10.0 * lut4},
            "ecp5": {"lut4_total": lut4, "ff": lut4 // 2, "mult18": 0, "fmax_mhz": fmax},
            "measured": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def synthesize(job):
    """A fake synthesis: area falls and Fmax rises with the II (1000 / II LUT4 slots, 100 + II
    MHz); records the call and the process it ran in."""
    with open(os.path.join(job["build"], "calls.txt"), "a") as f:
        f.write(f"{job['variant']}@{os.getpid()}\n")
    return result(job, 1000 // job["ii"], 100.0 + job["ii"])


def synthesize_wrong(job):
    """A worker whose tree differs: its result has another fingerprint."""
    return result(job, 10, 100.0, fingerprint="0" * 64)


def synthesize_failing(job):
    """A synthesis that fails for the II-3 point and works for the others."""
    if job["ii"] == 3:
        raise RuntimeError("synth.py tiny ii3 failed (1): yosys: out of memory")
    return synthesize(job)
