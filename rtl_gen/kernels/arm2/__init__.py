"""A planar two-link arm's forward kinematics on CORDIC (arith.py): one kernel per spec,
pipelined.

    DIR/<name>/kh_arm2_<name>.h        constants for the C model (hls/kernels/kh_arm2.h)
    DIR/<name>/kh_arm2_<name>_pipe.v   the kernel, and the two CORDIC cores it instantiates
    DIR/<name>/manifest.json           rtl_gen/manifest.py"""
from __future__ import annotations

import os

from ... import emit, manifest
from . import arith, verilog

HELP = "planar two-link arm forward kinematics from JSON specs"
SPECS = ["specs/arm2/*.json"]


def build(a: arith.Arm2, d: str, banner: str) -> manifest.CoreDesc:
    files, lat = verilog.emit_pipe(a, banner)
    emit.write_files(d, files)
    emit.write(os.path.join(d, manifest.header_name("arm2", a.name)), a.header(banner, lat))
    return manifest.CoreDesc(
        kind="arm2", name=a.name, generated_by=banner,
        params={"angle_frac": a.AF, "frac": a.F, "l1_lsb": a.L1, "l2_lsb": a.L2, "out_width": a.out_width,
                "rot2_width": a.rot2.W, "rot1_width": a.rot1.W},
        variants={"pipe": manifest.Variant(f"kh_arm2_{a.name}_pipe", sorted(files), lat, 1,
                                           manifest.layout_ports(verilog.LAYOUT, verilog.layout_params(a)),
                                           layout=verilog.LAYOUT.name)})


generate = emit.per_spec(arith.from_file, build)
