"""Floating-point units of a format (add, sub, mul, sin, cos, atan), and with fk5_robot the seed
kernels of the 5-DOF arm (pipelined, and scheduled on 4 multipliers, 2 adders, 4 sin/cos units).

    DIR/kh_fp_trig_consts.h          the trig units' constants (every format)
    DIR/<name>/kh_fp_<name>.h        the format and latencies for the C model (hls/primitives/kh_fp.h)
    DIR/<name>/kh_fp_<name>_*.v      the units, their cores and the kernels
    DIR/<name>/manifest.json         rtl_gen/manifest.py"""
from __future__ import annotations

import os
import re

from ... import emit, manifest, robot
from ...layout import layout as item_layout
from . import fk5, modulo, trig, units, verilog_trig

HELP = "floating-point units: constants, and RTL per format spec"
SPECS = ["specs/fp/*.json"]


def add_arguments(p) -> None:
    p.add_argument("specs", nargs="*")


def blocks_of(text: str) -> int:
    """The MULT18X18D instances of a generated core (its ECP5 branch, hdl/mul.mult18)."""
    return len(re.findall(r"^\s*MULT18X18D #", text, re.M))


def write_cores(f: units.FpFormat, banner: str, d: str) -> dict:
    """The bare unit cores (add, sub, mul and the one sin/cos core) of format f into d:
    {kind: (file name, latency, MULT18X18D blocks)}, for the units' tops and for the kernels
    built on them."""
    out = {}
    for op in units.OPS:
        core, cl = units.emit_core(f, op, banner)
        out[op] = (f"kh_fp_{f.name}_{op}_core.v", cl, blocks_of(core))
        emit.write(os.path.join(d, out[op][0]), core)
    sc, scl = verilog_trig.emit_sincos_core(f, banner)
    out["sincos"] = (f"kh_fp_{f.name}_sincos_core.v", scl, blocks_of(sc))
    emit.write(os.path.join(d, out["sincos"][0]), sc)
    return out


def generate(args) -> int:
    try:
        text = trig.emit_header(emit.banner("(none: rtl_gen/kernels/fp/trig.py)", {}))
    except ValueError as e:
        raise emit.GenError(f"fp: {e}") from None
    os.makedirs(args.out, exist_ok=True)
    emit.write(os.path.join(args.out, "kh_fp_trig_consts.h"), text)
    for f, d, banner in emit.spec_cores(args.specs, args.out, units.from_file, units.spec_dict):
        lat, modules, sources = {}, {}, {}
        cores = write_cores(f, banner, d)
        for op in units.OPS:
            cl = cores[op][1]
            top, tl = units.emit_top(f, op, banner, cl)
            emit.write(os.path.join(d, f"kh_fp_{f.name}_{op}.v"), top)
            lat[op] = (cl, tl)
            modules[op] = f"kh_fp_{f.name}_{op}"
            sources[op] = [f"kh_fp_{f.name}_{op}.v", cores[op][0]]
        scl = cores["sincos"][1]
        for op in ("sin", "cos"):
            top, tl = verilog_trig.emit_sincos_top(f, op, banner, scl)
            emit.write(os.path.join(d, f"kh_fp_{f.name}_{op}.v"), top)
            lat[op] = (scl, tl)
            modules[op] = f"kh_fp_{f.name}_{op}"
            sources[op] = [f"kh_fp_{f.name}_{op}.v", f"kh_fp_{f.name}_sincos_core.v"]
        ac, acl = verilog_trig.emit_atan_core(f, banner)
        top, tl = verilog_trig.emit_unary_top(f, "atan", banner, acl)
        emit.write(os.path.join(d, f"kh_fp_{f.name}_atan_core.v"), ac)
        emit.write(os.path.join(d, f"kh_fp_{f.name}_atan.v"), top)
        lat["atan"] = (acl, tl)
        modules["atan"] = f"kh_fp_{f.name}_atan"
        sources["atan"] = [f"kh_fp_{f.name}_atan.v", f"kh_fp_{f.name}_atan_core.v"]
        extra, sched_facts, modulo_units, fk5_facts = [], None, {}, None
        if f.fk5_robot:
            try:
                rb = robot.load_any(f.fk5_robot)
                consts = fk5.robot_constants(f, rb)
            except (robot.RobotError, ValueError) as e:
                raise emit.GenError(f"{f.name}: fk5_robot: {e}") from None
            ul = {"mul": lat["mul"][0], "add": lat["add"][0], "sub": lat["sub"][0], "sincos": scl}
            kc, kl = fk5.emit_pipe_core(f, banner + f"\nrobot: {os.path.relpath(rb.path)}", consts, ul)
            kt, ktl = fk5.emit_pipe_top(f, banner, kl)
            emit.write(os.path.join(d, f"kh_fp_{f.name}_fk5_pipe_core.v"), kc)
            emit.write(os.path.join(d, f"kh_fp_{f.name}_fk5_pipe.v"), kt)
            lat["fk5_pipe"] = (kl, ktl)
            modules["fk5_pipe"] = f"kh_fp_{f.name}_fk5_pipe"
            sources["fk5_pipe"] = [f"kh_fp_{f.name}_fk5_pipe.v", f"kh_fp_{f.name}_fk5_pipe_core.v",
                                   f"kh_fp_{f.name}_sincos_core.v"] + \
                [f"kh_fp_{f.name}_{op}_core.v" for op in ("mul", "add", "sub")]
            st, sf = fk5.emit_sched(f, banner + f"\nrobot: {os.path.relpath(rb.path)}", consts, ul)
            emit.write(os.path.join(d, f"kh_fp_{f.name}_fk5_sched.v"), st)
            modules["fk5_sched"] = f"kh_fp_{f.name}_fk5_sched"
            sources["fk5_sched"] = [f"kh_fp_{f.name}_fk5_sched.v", f"kh_fp_{f.name}_sincos_core.v",
                                    f"kh_fp_{f.name}_mul_core.v", f"kh_fp_{f.name}_add_core.v"]
            sched_facts = sf
            # for a host that runs the closed form's model from this manifest (the CLI): its
            # robot, to refuse another, and the constants in the format (64-bit patterns as hex)
            fk5_facts = {"robot": rb.name, "robot_file": os.path.abspath(rb.path),
                         **{k: f"0x{v:x}" for k, v in consts.items()}}
            if any(isinstance(x, dict) and "mhz" in x for x in f.fk5_ii):
                raise emit.GenError(f"{f.name}: fk5_ii: chaining (mhz) needs a delay model of the "
                                    "floating-point units, which they do not have yet")
            blocks = {k: cores[k][2] for k in ("mul", "add", "sincos")}
            fk5_graph = modulo.graph(f, fk5.flow(consts), ul, blocks)
            for ii in sorted({emit.resolve_ii(fk5_graph, x) for x in f.fk5_ii}):
                v = f"fk5_ii{ii}"
                modules[v] = f"kh_fp_{f.name}_{v}"
                files, sources[v], lat[v], used, wait = modulo.emit(
                    f, modules[v], banner + f"\nrobot: {os.path.relpath(rb.path)}", fk5.flow(consts), ul, ii,
                    f"seed 002's closed form at II {ii}", blocks)
                emit.write_files(d, files)
                modulo_units[v] = (ii, used, wait)
            sym = f"KH_FP_{f.name.upper()}_FK5"
            extra = [f"/* the scheduled kernel: one pose per {sf['cycles']} cycles from the input handshake */",
                     f"#define KH_FP_{f.name.upper()}_FK5_SCHED_CYCLES {sf['cycles']}",
                     f"/* seed 002's robot for the fk5 kernels: {rb.name} (d1, d2, l2 in the format) */",
                     f"#define {sym}_D1 UINT64_C(0x{consts['d1']:x})", f"#define {sym}_D2 UINT64_C(0x{consts['d2']:x})",
                     f"#define {sym}_L2 UINT64_C(0x{consts['l2']:x})"]
        emit.write(os.path.join(d, manifest.header_name("fp", f.name)), units.header(f, banner, lat, extra))
        lays = {op: units.unit_layout(2 if op in units.OPS else 1) for op in modules}
        lays.update({v: item_layout("fk5") for v in modules if v.startswith("fk5_")})
        facts = {op: {"ports": manifest.layout_ports(x, units.layout_params(f)), "layout": x.name}
                 for op, x in lays.items()}
        variants = {op: manifest.Variant(modules[op], sources[op], lat[op][1], 1, **facts[op])
                    for op in modules if op != "fk5_sched" and op not in modulo_units}
        for v, (ii, used, wait) in modulo_units.items():
            variants[v] = manifest.Variant(modules[v], sources[v], lat[v][1], ii, operators=used, take_wait=wait,
                                           **facts[v])
        if sched_facts:
            # one pose at a time: the next is accepted once this one's results are taken
            variants["fk5_sched"] = manifest.Variant(
                modules["fk5_sched"], sources["fk5_sched"], sched_facts["cycles"], sched_facts["cycles"],
                operators=dict(sched_facts["units"]), **facts["fk5_sched"])
        params = {"e": f.e, "m": f.m, "ftz": f.ftz, "round_stages": f.round_stages,
                  "sincos_sum_stages": f.sincos_sum_stages,
                  "core_latency": {op: c for op, (c, t) in lat.items()}}
        if sched_facts:
            params["fk5_sched_outputs"] = sched_facts["outputs"]
        if fk5_facts:
            params["fk5"] = fk5_facts
        desc = manifest.CoreDesc(kind="fp", name=f.name, params=params,
                                 generated_by=banner, variants=variants)
        manifest.write(desc, d, emit.write)
    return 0


ITEM_OPS = {"add": 0, "sub": 1, "mul": 2, "sin": 3, "cos": 4, "atan": 5}  # hls/top/kh_items_fp.c


def hls_item(desc, variant: str) -> tuple[list[str], str]:
    """The HLS top's declarations and item call (hls/top/kh_items.h): an operator, or the 5-DOF
    arm's kernel."""
    s = desc.symbol
    decl = [f"static const kh_fp_fmt kh_top_fmt = {s}_FMT;"]
    if variant in ITEM_OPS:
        return decl, f"kh_item_fp(kh_top_fmt, {ITEM_OPS[variant]}u, in, out)"
    decl.append(f"static const kh_fp_fk5_cfg kh_top_fk5 = {{{s}_FMT, {s}_FMT, {s}_FK5_D1, {s}_FK5_D2, {s}_FK5_L2}};")
    return decl, "kh_item_fk5(&kh_top_fk5, in, out)"
