"""A floating-point dataflow graph as one pipeline (II = 1), for the kernels built from the units:
seed 002's closed form (verilog_fp_fk5) and the DH chain of any robot (fp_dh.dataflow).

The graph lists its nodes in the order of a C model's operations (so that each node's operands
exist before it): (result, "mul" | "add" | "sub", a, b) and (base, "sincos", x, None), which makes
S<base> and C<base>. An operand is an input (i_<name>), a constant, an earlier result, or one of
those negated, "-x" (exact: the sign bit flips, as the models' XOR does). Each node is one bare
core (kh_fp_<fmt>_<op>_core, the sin/cos one shared), started as soon as its operands are ready;
an operand that waits comes through a shift register as long as its latest use. Every output
leaves at the same cycle, registered, NaN when any sin/cos argument was outside the units'
domain (the status output says so), as the models do.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from ...hdl.module import end_module, module_header, stream_ports
from ...hdl.pipeline import StallPipe, credit_fifo, valid_chain
from ...layout import layout as item_layout
from ...schedule.modulo import Op
from .units import FpFormat


@dataclass
class Flow:
    inputs: list                 # input names, in port order (i_<name>)
    consts: dict                 # name -> bit pattern in the format
    nodes: list                  # (result, op, a, b), in the model's order
    outs: list                   # (port name, operand)
    layout: str = ""             # the item layout of its streaming top (rtl_gen/layout.py)
    note: str = ""               # one line on what the graph computes
    counts: dict = field(default_factory=dict)


def operand_name(x: str) -> str:
    return x[1:] if x.startswith("-") else x


def schedule(flow: Flow, lat: dict) -> tuple[dict, dict]:
    """ASAP: the cycle each node takes its operands (start) and each value's ready cycle (None
    for constants)."""
    ready = {x: 0 for x in flow.inputs}
    ready.update({k: None for k in flow.consts})
    start = {}
    for res, op, a, b in flow.nodes:
        ts = [ready[operand_name(x)] for x in (a, b) if x is not None and ready[operand_name(x)] is not None]
        t = max(ts) if ts else 0
        start[res] = t
        if op == "sincos":
            ready[f"S{res}"] = ready[f"C{res}"] = ready[f"D{res}"] = t + lat["sincos"]
        else:
            ready[res] = t + lat[op]
    return start, ready


def modulo_ops(flow: Flow, lat: dict) -> list[Op]:
    """The flow as operations for the modulo scheduler (schedule/modulo.py): kinds "mul",
    "add" (a subtraction is an addition of the negated operand, bit for bit, so both share the
    adders) and "sincos"; a sin/cos node's three values are its result. Constants and negations
    are wiring, not operands to wait for."""
    made = {}
    for res, op, _, _ in flow.nodes:
        for v in ([f"S{res}", f"C{res}", f"D{res}"] if op == "sincos" else [res]):
            made[v] = res
    out = []
    for res, op, a, b in flow.nodes:
        reads = tuple(dict.fromkeys(made.get(operand_name(x), operand_name(x)) for x in (a, b)
                                    if x is not None and operand_name(x) not in flow.consts))
        kind = "add" if op in ("add", "sub") else op
        out.append(Op(res, kind, lat[op], reads))
    return out


def emit_core(f: FpFormat, module: str, banner: str, flow: Flow, lat: dict) -> tuple[str, int]:
    """The bare pipeline `module`; lat: the cores' latencies {"mul", "add", "sub", "sincos"}.
    Returns (text, latency: enabled cycles from i_valid to o_valid)."""
    N, E, M = f.n, f.e, f.m
    start, ready = schedule(flow, lat)
    trig = [res for res, op, _, _ in flow.nodes if op == "sincos"]
    timed = [ready[operand_name(x)] for _, x in flow.outs if ready[operand_name(x)] is not None]
    timed += [ready[f"D{t}"] for t in trig]
    t_out = max(timed) if timed else 0
    P = StallPipe()
    taps: dict = {}            # value -> (width, delays needed by the shared chain)
    # With f.operand_copies, units that take one value at one delay each get their own copy of
    # its last register (hdl.pipeline.StallPipe.kept_reg): one shared register and the operand decode built on it
    # drove units on both sides of the device, a placed kernel's critical path (docs/fp.md). A
    # value taken straight from a unit's output (delay 0) has no register of ours to copy.
    takers: dict = {}          # (value, delay) -> units that take it there
    for res, _, a, b in flow.nodes if f.operand_copies else ():
        for x in {operand_name(y) for y in (a, b) if y is not None}:
            if ready[x] is not None and start[res] > ready[x]:
                takers.setdefault((x, start[res] - ready[x]), []).append(res)
    copies: list = []          # (copy, value, delay)

    def use(x: str, at: int, width: int = N, unit: str | None = None) -> str:
        neg, x = x.startswith("-"), operand_name(x)
        if ready[x] is None:
            w = f"k_{x}"
        else:
            d = at - ready[x]
            assert d >= 0, (x, at, ready[x])
            if unit is not None and len(takers.get((x, d), ())) > 1:
                w = f"y_{x}_d{d - 1}_{unit}"
                if (w, x, d) not in copies:
                    copies.append((w, x, d))
                if d > 1:
                    taps.setdefault(x, (width, set()))[1].add(d - 1)
            else:
                taps.setdefault(x, (width, set()))[1].add(d)
                w = f"y_{x}" if d == 0 else f"y_{x}_d{d - 1}"
        return f"{{~{w}[{N - 1}], {w}[{N - 2}:0]}}" if neg else w

    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    inst = [f"    wire [{N - 1}:0] y_{x} = i_{x};" for x in flow.inputs]
    inst += [f"    wire [{N - 1}:0] k_{k} = {N}'d{v};" for k, v in flow.consts.items()]
    units = []
    for res, op, a, b in flow.nodes:
        at = start[res]
        if op == "sincos":
            units.append(f"vu_sc{res}")
            inst.append(f"    wire [{N - 1}:0] y_S{res}, y_C{res};")
            inst.append(f"    kh_fp_{f.name}_sincos_core sc{res} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                        f".i_x({use(a, at, unit=res)}), .o_valid(vu_sc{res}), .o_s(y_S{res}), .o_c(y_C{res}));")
            # an argument outside the domain (the unit's NaN) makes the whole pose NaN
            inst.append(f"    wire y_D{res} = y_S{res} == {nan};")
        else:
            units.append(f"vu_{res}")
            inst.append(f"    wire [{N - 1}:0] y_{res};")
            inst.append(f"    kh_fp_{f.name}_{op}_core u_{res} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                        f".i_a({use(a, at, unit=res)}), .i_b({use(b, at, unit=res)}), .o_valid(vu_{res}), .o_y(y_{res}));")
    outs = [use(x, t_out) for _, x in flow.outs]
    doms = [use(f"D{t}", t_out, 1) for t in trig]
    dom = " || ".join(doms) if doms else "1'b0"
    # delay lines: one shift register per value, as long as its latest use
    for x, (w, ds) in sorted(taps.items()):
        if max(ds) > 0:
            P.delay(f"y_{x}", w, f"y_{x}", max(ds))
    for w, x, d in copies:
        P.kept_reg(w, N, f"y_{x}" if d == 1 else f"y_{x}_d{d - 2}")
    inst.append(f"    wire dom = {dom};")
    for (o, _), v in zip(flow.outs, outs):
        P.reg(f"f_{o}", N, f"dom ? {nan} : {v}")
    P.reg("f_dom", 1, "dom")
    n = t_out + 1
    ports = ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid"]
    ports += [f"input  wire [{N - 1}:0] i_{x}" for x in flow.inputs]
    ports += ["output wire o_valid"] + [f"output wire [{N - 1}:0] o_{o}" for o, _ in flow.outs]
    ports += ["output wire o_status"]
    L = module_header(module, banner, ports)
    cnt = {op: sum(1 for _, o, _, _ in flow.nodes if o == op) for op in ("mul", "add", "sub", "sincos")}
    flow.counts = cnt
    L.append(f"    // {n} cycles: sin/cos {lat['sincos']}, mul {lat['mul']}, add/sub {lat['add']}; "
             f"{cnt['mul']} multipliers, {cnt['add'] + cnt['sub']} adders, {cnt['sincos']} sin/cos units"
             + (f"; {flow.note}" if flow.note else ""))
    L += P.decls()
    L += valid_chain(n, "i_valid")
    if units:
        L.append("    /* verilator lint_off UNUSEDSIGNAL */  // the units run in lock step with v")
        L.append("    wire " + ", ".join(units) + ";")
        L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L += inst
    L += P.body
    L += P.always()
    L += [f"    assign o_valid = v[{n - 1}];"] + [f"    assign o_{o} = f_{o};" for o, _ in flow.outs]
    L += ["    assign o_status = f_dom;"]
    L += end_module()
    return "\n".join(L) + "\n", n


def stream_data(flow: Flow, f: FpFormat) -> tuple[list, list]:
    """The data ports of a flow's streaming top, its item layout's: s_<input> in; m_<out> and
    m_status out (a flow whose names are not its layout's is a generator bug)."""
    ins, outs = item_layout(flow.layout).ports({"e": f.e, "m": f.m, "n_joints": len(flow.inputs)})
    assert [n for n, _ in ins] == [f"s_{x}" for x in flow.inputs], (flow.layout, ins)
    assert [n for n, _ in outs] == [f"m_{o}" for o, _ in flow.outs] + ["m_status"], (flow.layout, outs)
    return ins, outs


def emit_top(f: FpFormat, module: str, core: str, banner: str, flow: Flow, core_latency: int,
             what: str, take: bool = False, ii: int = 1) -> tuple[str, int]:
    """`module`: the pipeline `core` running free behind the output FIFO with credits (full
    backpressure): inputs s_<input>, outputs m_<out> and m_status. take: the core takes an input
    only while its o_take is high (modulo.py's, once every ii cycles; the FIFO holds the results
    of that rate, credit_fifo). Returns (text, latency)."""
    N = f.n
    L = module_header(module, banner, stream_ports(*stream_data(flow, f)))
    L.append(f"    // {what}")
    outs = [o for o, _ in flow.outs]
    W = len(outs) * N + 1
    fifo, latency = credit_fifo(W, core_latency, "c_valid", "c_y", "{" + ", ".join(f"m_{o}" for o in outs) + ", m_status}",
                                "c_take" if take else None, ii)
    L += ["    wire c_take;"] if take else []
    L += fifo
    L += ["    wire c_valid;", f"    wire [{N - 1}:0] " + ", ".join(f"c_{o}" for o in outs) + ";", "    wire c_status;",
          "    wire [%d:0] c_y = {%s, c_status};" % (W - 1, ", ".join(f"c_{o}" for o in outs)),
          f"    {core} core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), "
          + ", ".join(f".i_{x}(s_{x})" for x in flow.inputs) + (", .o_take(c_take)" if take else "") + ", .o_valid(c_valid), "
          + ", ".join(f".o_{o}(c_{o})" for o in outs) + ", .o_status(c_status));"]
    L += end_module()
    return "\n".join(L) + "\n", latency
