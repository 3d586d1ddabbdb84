"""Denavit-Hartenberg forward kinematics on CORDIC: one kernel per (robot, arithmetic spec) pair,
pipelined and folded, and where the spec asks, bit-serial, CFR-CORDIC, and the dataflow graph
(graph.py) at the spec's IIs (variants ii<N>).

    DIR/<robot>_<spec>/kh_dh_<robot>_<spec>.h    constants and configuration for the C model
    DIR/<robot>_<spec>/kh_dh_<robot>_<spec>_*.v  the kernels and their delay-line and add/subtract modules
    DIR/<robot>_<spec>/manifest.json             rtl_gen/manifest.py; params: every number of the
                                                 configuration, for hosts that load robots at run time"""
from __future__ import annotations

import json
import os

from ... import emit, manifest, robot
from ..cordic.spec import SpecError
from ...hdl.addsub import addsub_module, addsub_module_name
from . import arith, graph, verilog_cfr, verilog_fold, verilog_pipe, verilog_serial

HELP = "DH forward-kinematics kernels: robots x arithmetic specs"
SPECS = ["--arith", "specs/dh/*.json", "--robot", "specs/robots/*.yaml"]


def add_arguments(p) -> None:
    p.add_argument("--arith", nargs="+", required=True, help="arithmetic specs (specs/dh/*.json)")
    p.add_argument("--robot", dest="robots", nargs="+", required=True, help="robot files or built-in names")


def core_name(robot_name: str, spec_name: str) -> str:
    # a robot name may hold '-' (docs/robot_files.md); Verilog and C identifiers may not
    return f"{robot_name.replace('-', '_')}_{spec_name}"


def generate(args) -> int:
    for sp in args.arith:
        try:
            spec = arith.load_spec(sp)
        except (SpecError, OSError) as e:
            raise emit.GenError(str(e)) from None
        for rb in args.robots:
            try:
                r = robot.load_any(rb)
                c = arith.build(spec, r)
            except robot.RobotError as e:
                raise emit.GenError(str(e)) from None
            except SpecError as e:
                raise emit.GenError(f"{sp} with robot {rb}: {e}") from None
            emit.check_name(sp, c.name)
            tag = core_name(r.name, c.name)
            d = emit.core_dir(args.out, tag)
            banner = emit.banner(os.path.relpath(sp), spec) + f"\nrobot: {os.path.relpath(r.path)}"
            sym = manifest.c_symbol("dh", tag)
            ports = manifest.layout_ports(verilog_pipe.LAYOUT, verilog_pipe.layout_params(c))
            facts = {"ports": ports, "layout": verilog_pipe.LAYOUT.name}
            variants = {}
            pipe, lat = verilog_pipe.emit_pipe(c, tag, banner)
            emit.write_files(d, pipe)
            variants["pipe"] = manifest.Variant(f"kh_dh_{tag}_pipe", sorted(pipe), lat, 1, **facts)
            fold, flat, cyc = verilog_fold.emit_fold(c, tag, banner)
            emit.write(os.path.join(d, f"kh_dh_{tag}_fold.v"), fold)
            variants["fold"] = manifest.Variant(f"kh_dh_{tag}_fold", [f"kh_dh_{tag}_fold.v"], flat, cyc, **facts)
            extra = ["/* Measured in cosimulation against these numbers (tests/cosim). */",
                     f"#define {sym}_PIPE_LATENCY {lat}", f"#define {sym}_FOLD_LATENCY {flat}",
                     f"#define {sym}_FOLD_CYCLES {cyc}"]
            if spec.get("serial"):
                try:
                    text, slat, scyc = verilog_serial.emit_serial(c, tag, banner)
                except SpecError as e:
                    raise emit.GenError(f"{sp} with robot {rb}: {e}") from None
                emit.write(os.path.join(d, f"kh_dh_{tag}_serial.v"), text)
                variants["serial"] = manifest.Variant(f"kh_dh_{tag}_serial", [f"kh_dh_{tag}_serial.v"], slat, scyc, **facts)
                extra += [f"#define {sym}_SERIAL_LATENCY {slat}", f"#define {sym}_SERIAL_CYCLES {scyc}"]
            if c.cfr is not None:
                files, clat = verilog_cfr.emit_cfr(c, tag, banner)
                emit.write_files(d, files)
                variants["cfr"] = manifest.Variant(f"kh_dh_{tag}_cfr", sorted(files), clat, 1, **facts)
                extra += [f"#define {sym}_CFR_LATENCY {clat}"]
            if spec.get("ii"):
                ins, outs = verilog_pipe.ports(c)
                asm = addsub_module_name(tag)
                variants.update(emit.graph_variants(d, graph.graph(c, tag), f"kh_dh_{tag}", banner, ins, outs,
                                                    emit.ii_list(spec), f"DH {r.name} {c.name}", facts,
                                                    {f"{asm}.v": addsub_module(asm, banner)}))
            emit.write(os.path.join(d, manifest.header_name("dh", tag)), arith.header(c, banner, sym, sym + "_H", extra))
            cfg = arith.meta(c)
            config = f"kh_dh_{tag}.json"
            desc = manifest.CoreDesc(kind="dh", name=tag, params={**cfg, "arith": c.name},
                                     config=config, generated_by=banner, variants=variants)
            manifest.write(desc, d, emit.write)
            # the configuration alone, for hosts that load a robot at run time (host/dh/kh_dh_config.hpp)
            emit.write(os.path.join(d, config), json.dumps(cfg, indent=1) + "\n")
    return 0


def hls_item(desc, variant: str) -> tuple[list[str], str]:
    """The HLS top's declarations and item call (hls/top/kh_items.h): the CFR-CORDIC kernel has its
    own C model."""
    s = desc.symbol
    if variant == "cfr":
        return [], f"kh_item_dh_cfr(&{s}, &{s}_CFR, in, out)"
    return [], f"kh_item_dh(&{s}, in, out)"
