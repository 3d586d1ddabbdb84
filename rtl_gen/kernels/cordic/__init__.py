"""CORDIC cores (circular vectoring and rotation, hyperbolic vectoring): one per spec, each with a
pipelined (II = 1) and a folded variant.

    DIR/<name>/kh_cordic_<name>.h        constants for the C model (hls/primitives/kh_cordic.h)
    DIR/<name>/kh_cordic_<name>_pipe.v   pipelined core
    DIR/<name>/kh_cordic_<name>_fold.v   folded core, one iteration stage
    DIR/<name>/kh_cordic_<name>_ii<N>.v  the dataflow graph at II N (graph.py), for each N of the
                                         spec's "ii", with kh_cordic_<name>_ii<N>_core.v
    DIR/<name>/manifest.json             rtl_gen/manifest.py"""
from __future__ import annotations

import os

from ... import emit, manifest
from . import c_header, graph, spec, verilog

HELP = "CORDIC cores from JSON specs"
SPECS = ["specs/cordic/*.json"]


def build(c: spec.Cordic, d: str, banner: str) -> manifest.CoreDesc:
    pipe, lat = verilog.emit_pipelined(c, banner)
    fold, cyc = verilog.emit_folded(c, banner)
    emit.write(os.path.join(d, manifest.header_name("cordic", c.name)), c_header.emit_header(c, banner, lat, cyc))
    variants = {}
    # the folded core takes one vector at a time: the next is accepted once the result is taken
    for v, text, latency, ii in (("pipe", pipe, lat, 1), ("fold", fold, cyc, cyc)):
        emit.write(os.path.join(d, f"kh_cordic_{c.name}_{v}.v"), text)
        lay = verilog.Ports.layout(c)
        variants[v] = manifest.Variant(f"kh_cordic_{c.name}_{v}", [f"kh_cordic_{c.name}_{v}.v"], latency, ii,
                                       manifest.layout_ports(lay, verilog.Ports.params(c)), layout=lay.name)
    if c.ii and not graph.supported(c):
        raise spec.SpecError(f"{c.name}: key 'ii': a {c.mode} core with gain '{c.gain}' has no dataflow description")
    lay = verilog.Ports.layout(c)
    facts = {"ports": manifest.layout_ports(lay, verilog.Ports.params(c)), "layout": lay.name}
    variants.update(emit.graph_variants(d, graph.graph(c) if c.ii else None, f"kh_cordic_{c.name}", banner,
                                        verilog.Ports.inputs(c), verilog.Ports.outputs(c), c.ii,
                                        f"CORDIC {c.name}", facts))
    params = {"mode": c.mode, "width": c.W, "iterations": c.N, "guard": c.G, "angle_frac": c.AF,
              "angle_guard": c.AG, "gain": c.gain, "rounding": c.rounding, "internal_width": c.IW,
              "out_width": c.out_width, "csd_digits": len(c.csd)}
    return manifest.CoreDesc(kind="cordic", name=c.name, params=params, generated_by=banner, variants=variants)


generate = emit.per_spec(spec.from_file, build)


def hls_item(desc, variant: str) -> tuple[list[str], str]:
    """The HLS top's declarations and item call (hls/top/kh_items.h) for this core."""
    return [], f"kh_item_cordic(&{desc.symbol}, in, out)"
