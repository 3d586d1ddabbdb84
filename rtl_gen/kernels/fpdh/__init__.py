"""The floating-point DH chain of any robot (hls/kernels/kh_fp_dh.h): one per (robot, format)
pair, its operation program for the C model and, with --rtl, its pipeline.

    DIR/<robot>_<fmt>/kh_fpdh_<robot>_<fmt>.h   the program (hls/kernels/kh_fp_dh.h)
    DIR/<robot>_<fmt>/kh_fpdh_*.v, kh_fp_*.v    with --rtl: the pipeline and the unit cores it uses
    DIR/<robot>_<fmt>/manifest.json             rtl_gen/manifest.py; params: the program, for hosts
                                                that load robots at run time"""
from __future__ import annotations

import json
import os

from ... import emit, manifest, robot
from ...layout import layout as item_layout
from ..dh import core_name
from ..fp import flow, modulo, units, write_cores
from . import program

HELP = "floating-point DH chains: robots x format specs"
SPECS = ["--rtl", "--fmt", "specs/fp/fp32.json", "specs/fp/fp32p.json", "--robot", "specs/robots/*.yaml"]


def add_arguments(p) -> None:
    p.add_argument("--fmt", nargs="+", required=True, help="format specs (specs/fp/*.json)")
    p.add_argument("--robot", dest="robots", nargs="+", required=True, help="robot files or built-in names")
    p.add_argument("--rtl", action="store_true", help="also the pipelined chain (Verilog) and its unit cores")
    p.add_argument("--ii", type=int, nargs="+", default=[], metavar="II",
                   help="with --rtl, also the chain at these initiation intervals (2 and up) on shared "
                        "units: variants ii<II> (kernels/fp/modulo.py)")


def _fpdh_rtl(f, prog: dict, tag: str, d: str, banner: str) -> dict:
    """The DH chain's pipeline (kernels/fp/flow.py) and the unit cores it instantiates, into d;
    returns its module, sources, ports, latencies and operator counts."""
    cores = write_cores(f, banner, d)
    lat = {k: cl for k, (_, cl, _) in cores.items()}
    files = [fn for fn, _, _ in cores.values()]
    fl = program.dataflow(prog)
    core, cl = flow.emit_core(f, f"kh_fpdh_{tag}_pipe_core", banner, fl, lat)
    top, tl = flow.emit_top(f, f"kh_fpdh_{tag}_pipe", f"kh_fpdh_{tag}_pipe_core", banner, fl, cl,
                            "the robot's floating-point DH chain, pipelined")
    emit.write(os.path.join(d, f"kh_fpdh_{tag}_pipe_core.v"), core)
    emit.write(os.path.join(d, f"kh_fpdh_{tag}_pipe.v"), top)
    return {"module": f"kh_fpdh_{tag}_pipe",
            "sources": [f"kh_fpdh_{tag}_pipe.v", f"kh_fpdh_{tag}_pipe_core.v"] + files,
            "ports": manifest.layout_ports(item_layout(fl.layout), units.layout_params(f, n_joints=len(fl.inputs))),
            "layout": fl.layout, "latency": tl, "core_latency": cl, "operators": fl.counts, "unit_latency": lat}


def _fpdh_modulo(f, prog: dict, tag: str, d: str, banner: str, ii: int, rtl: dict) -> manifest.Variant:
    """The DH chain at interval ii on shared units (kernels/fp/modulo.py), into d, beside the
    pipeline rtl (whose unit cores it uses)."""
    module = f"kh_fpdh_{tag}_ii{ii}"
    # a phase-counter copy per unit: PUMA 560's fp32p chain at II 6 (26 units, 45,669 logic
    # cells) placed at 74.88 MHz with one counter, whose wait while idle and fan-out to every
    # multiplexer crossed the die (11.83 ns of routing). A register per source before each
    # unit's multiplexers (transit): with the copies, the critical path was a shared
    # multiplier's six-way operand multiplexer, its sources across the die (87.09 MHz: 1.12 ns
    # of logic, 10.37 ns of routing)
    files, sources, (_, tl), used, wait = modulo.emit(f, module, banner, program.dataflow(prog), rtl["unit_latency"], ii,
                                           f"the robot's floating-point DH chain at II {ii}", phase_copies=True,
                                           transit=True)
    emit.write_files(d, files)
    return manifest.Variant(module, sources, tl, ii, rtl["ports"], operators=used, layout=rtl["layout"],
                            take_wait=wait)


def generate(args) -> int:
    if args.ii and not args.rtl:
        raise emit.GenError("fpdh: --ii needs --rtl")
    if any(ii < 2 for ii in args.ii):
        raise emit.GenError(f"fpdh: --ii takes intervals of 2 and up (II 1 is the pipeline), not {args.ii}")
    for sp, f in emit.specs(args.fmt, units.from_file):
        dh_ii = dict(f.dh_ii)
        built = 0
        for rb in args.robots:
            try:
                r = robot.load_any(rb)
                if dh_ii and r.name not in dh_ii:
                    continue  # the format's dh_ii names the robots it is built for
                prog = program.build(f, r)
            except (robot.RobotError, ValueError) as e:
                raise emit.GenError(str(e)) from None
            built += 1
            tag = core_name(r.name, f.name)
            d = emit.core_dir(args.out, tag)
            banner = emit.banner(os.path.relpath(sp), units.spec_dict(f)) + \
                f"\nrobot: {os.path.relpath(r.path)}"
            emit.write(os.path.join(d, manifest.header_name("fpdh", tag)),
                       program.header(f, prog, banner, manifest.c_symbol("fpdh", tag)))
            config = f"kh_fpdh_{tag}.json"
            # the program alone, for hosts that load a robot at run time (host/dh/kh_fp_dh_config.hpp)
            cfg = program.to_json(f, prog, r, banner)
            emit.write(os.path.join(d, config), json.dumps(cfg, indent=1) + "\n")
            variants = {}
            if args.rtl:
                rtl = _fpdh_rtl(f, prog, tag, d, banner)
                variants["pipe"] = manifest.Variant(rtl["module"], rtl["sources"], rtl["latency"], 1, rtl["ports"],
                                                    operators=dict(rtl["operators"]), layout=rtl["layout"])
                for ii in sorted(set(args.ii) | set(dh_ii.get(r.name, ()))):
                    variants[f"ii{ii}"] = _fpdh_modulo(f, prog, tag, d, banner, ii, rtl)
            params = {k: v for k, v in cfg.items() if k not in ("name", "kind", "generated_by")}
            params["robot"] = r.name
            if args.rtl:
                params["pipe_core_latency"] = rtl["core_latency"]
            manifest.write(manifest.CoreDesc(kind="fpdh", name=tag, params=params, config=config,
                                             generated_by=banner, variants=variants), d, emit.write)
        if dh_ii and not built:
            raise emit.GenError(f"fpdh: {os.path.relpath(sp)} builds the DH chains of {', '.join(dh_ii)} only "
                                f"(its dh_ii), none of which is among the robots given")
    return 0


def hls_item(desc, variant: str) -> tuple[list[str], str]:
    """The HLS top's declarations and item call (hls/top/kh_items.h) for this chain."""
    return [f"static const kh_fp_dh_cfg kh_top_fpdh = {desc.symbol};"], "kh_item_fpdh(&kh_top_fpdh, in, out)"
