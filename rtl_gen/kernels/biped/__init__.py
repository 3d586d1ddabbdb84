"""Biped leg inverse kinematics (ten angles of two legs) on CORDIC: one kernel per spec, pipelined
and folded.

    DIR/<name>/kh_biped_<name>.h     constants for the C model (hls/kernels/kh_biped_ik.h)
    DIR/<name>/kh_biped_<name>_*.v   the two kernels and the cores they instantiate
    DIR/<name>/kh_biped_<name>_ii<N>.v  the dataflow graph at II N (graph.py), for each N of the
                                     spec's "ii", with kh_biped_<name>_ii<N>_core.v
    DIR/<name>/manifest.json         rtl_gen/manifest.py"""
from __future__ import annotations

import os

from ... import emit, manifest
from . import arith, graph, verilog

HELP = "biped leg IK kernels from JSON specs"
SPECS = ["specs/biped/*.json"]


def build(b: arith.Biped, d: str, banner: str) -> manifest.CoreDesc:
    pipe, fold, lat, cyc = verilog.emit_all(b, banner)
    emit.write_files(d, {**pipe, **fold})
    emit.write(os.path.join(d, manifest.header_name("biped", b.name)), b.header(banner, lat, cyc))
    ports, lay = manifest.layout_ports(verilog.LAYOUT, verilog.layout_params(b)), verilog.LAYOUT.name
    variants = {"pipe": manifest.Variant(f"kh_biped_{b.name}_pipe", sorted(pipe), lat, 1, ports, layout=lay),
                "fold": manifest.Variant(f"kh_biped_{b.name}_fold", sorted(fold), cyc, cyc, ports, layout=lay)}
    variants.update(emit.graph_variants(d, (lambda ii: graph.graph(b, ii)) if b.ii else None, f"kh_biped_{b.name}", banner,
                                        verilog.top_inputs(b), verilog.top_outputs(b), b.ii,
                                        f"biped IK {b.name}", {"ports": ports, "layout": lay}))
    return manifest.CoreDesc(
        kind="biped", name=b.name, generated_by=banner,
        params={"in_width": b.WI, "len_width": b.WL, "angle_frac": b.AF}, variants=variants)


generate = emit.per_spec(arith.from_file, build)


def hls_item(desc, variant: str) -> tuple[list[str], str]:
    """The HLS top's declarations and item call (hls/top/kh_items.h) for this kernel."""
    return [], f"kh_item_biped(&{desc.symbol}, in, out)"
