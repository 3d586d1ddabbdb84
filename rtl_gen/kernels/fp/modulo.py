"""A floating-point dataflow graph (flow.py) at any initiation interval II: the flow as a graph of
hdl/modulo.py, whose binder shares the units and writes the multiplexers, holding registers and
phase counter (docs/dataflow.md says what the built core does cycle by cycle).

Kinds: "mul" and "add" on the format's bare units (kh_fp_<fmt>_<kind>_core, a subtraction an
addition of the negated operand, bit for bit the same), "sincos" (kh_fp_<fmt>_sincos_core, whose
NaN outside its domain is the third result D), and one "out" operation that registers every
output, NaN with the status set when any sin/cos argument was outside the domain, as flow.py's
pipeline does. A negated operand ("-x") flips the sign bit: wiring. At II = 1 every operation
has a unit of its own.
"""
from __future__ import annotations

from ...hdl import modulo as gm
from .flow import Flow, emit_top
from .units import FpFormat


def _unit_kind(f: FpFormat, op: str, lat: int, blocks: int, transit: bool = False) -> gm.Kind:
    N = f.n
    core = f"kh_fp_{f.name}_{op}_core"
    # a format for the clock (round_stages 2): a shared unit registers its multiplexed operands
    # before its first stage, one cycle more (fp32p seed 002's kernel at II 9 without: 92.23 MHz,
    # the phase counter through an operand multiplexer into the multiplier's unpacking)
    staged = f.round_stages == 2

    def build(U: gm.Unit) -> None:
        vu = U.t("vu")
        U.wire(f"    wire {vu};")
        args = [U.arg(i) for i in range(1 if op == "sincos" else 2)]
        if staged and U.ii > 1:
            args = [U.inner(f"r{i}", N, a) for i, a in enumerate(args)]
        if op == "sincos":
            s, c = U.net(0), U.net(1)
            U.wire(f"    {core} {U.t('u')} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), .i_x({args[0]}), "
                   f".o_valid({vu}), .o_s({s}), .o_c({c}));")
            # outside the domain: the unit's NaN
            U.wire(f"    assign {U.net(2)} = {s} == {_nan(f)};")
        else:
            U.wire(f"    {core} {U.t('u')} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), .i_a({args[0]}), "
                   f".i_b({args[1]}), .o_valid({vu}), .o_y({U.net(0)}));")

    m18 = (lambda ws: blocks) if blocks else None  # noqa: E731  (a unit core's blocks, whatever it reads)
    latency = (lambda ii: lat + (ii > 1)) if staged else lat
    # transit: each source reaches a shared unit through a register of the unit's own, read a
    # cycle ahead, before its multiplexer (Kind.ahead_before_mux)
    ahead = dict(ahead=(0,) if op == "sincos" else (0, 1), ahead_before_mux=True) if transit else {}
    if op == "sincos":
        return gm.Kind(op, latency, (False,), (False, False, False), build, m18, **ahead)
    return gm.Kind(op, latency, (False, False), (False,), build, m18, **ahead)


def _nan(f: FpFormat) -> str:
    return f"{{1'b0, {{{f.e}{{1'b1}}}}, 1'b1, {f.m - 1}'d0}}"


def graph(f: FpFormat, flow: Flow, lat: dict, blocks: dict | None = None, transit: bool = False) -> gm.Graph:
    """flow as a graph of the format's unit cores: lat, their latencies by kind; blocks, the
    MULT18X18D instances in each (what a budget's max_mult18 counts; none: not counted);
    transit: a register per source before each shared unit's multiplexers (_unit_kind)."""
    N = f.n
    n_out = len(flow.outs)
    trig = [res for res, op, _, _ in flow.nodes if op == "sincos"]

    def out(U: gm.Unit) -> None:
        dom = " || ".join(U.arg(n_out + k) for k in range(len(trig))) or "1'b0"
        U.wire(f"    wire {U.t('dom')} = {dom};")
        for j in range(n_out):
            U.reg(j, f"{U.t('dom')} ? {_nan(f)} : {U.arg(j)}")
        U.reg(n_out, U.t("dom"))

    kinds = {k: _unit_kind(f, k, lat[k], (blocks or {}).get(k, 0), transit) for k in ("mul", "add", "sincos")}
    kinds["out"] = gm.Kind("out", 1, (False,) * (n_out + len(trig)), (False,) * (n_out + 1), out)
    consts = {k: (gm.Val(k, N), v) for k, v in flow.consts.items()}
    nodes = []
    for res, op, a, b in flow.nodes:
        if op == "sincos":
            nodes.append(gm.Node(res, "sincos", (a,), (gm.Val(f"S{res}", N), gm.Val(f"C{res}", N), gm.Val(f"D{res}", 1))))
            continue
        if op == "sub":
            b = b[1:] if b.startswith("-") else "-" + b
        nodes.append(gm.Node(res, "mul" if op == "mul" else "add", (a, b), (gm.Val(res, N),)))
    nodes.append(gm.Node("out", "out", tuple(x for _, x in flow.outs) + tuple(f"D{t}" for t in trig),
                         tuple(gm.Val(f"f_{o}", N) for o, _ in flow.outs) + (gm.Val("f_dom", 1),)))
    outs = [(o, f"f_{o}") for o, _ in flow.outs] + [("status", "f_dom")]
    flip = lambda e, v: f"{{~{e}[{v.width - 1}], {e}[{v.width - 2}:0]}}"  # noqa: E731
    g = gm.Graph([gm.Val(x, N) for x in flow.inputs], nodes, outs, kinds, flow.note, consts, {"-": flip})
    # the kinds a flow does not use have no units
    used = {n.kind for n in nodes}
    g.kinds = {k: v for k, v in kinds.items() if k in used}
    return g


def emit(f: FpFormat, module: str, banner: str, flow: Flow, lat: dict, ii: int, what: str,
         blocks: dict | None = None, phase_copies: bool | None = None, transit: bool = False
         ) -> tuple[dict[str, str], list[str], tuple[int, int], dict[str, int], int]:
    """`module` (flow.emit_top's top, its input taken in phase 0) and `module`_core at interval
    ii: ({file name: text}, the sources it needs, the unit cores kh_fp_<fmt>_<kind>_core.v of
    the kinds it uses among them, (the core's latency, the top's from the input handshake to
    m_valid), units per kind, the cycles an idle core may hold an offered item: Built.take_wait).
    phase_copies: Graph.phase_copies; transit: graph's."""
    g = graph(f, flow, lat, blocks, transit)
    g.phase_copies = phase_copies
    core = gm.emit_core(g, f"{module}_core", banner, ii)
    units = {k: n for k, n in core.units.items() if k != "out"}
    top, tl = emit_top(f, module, f"{module}_core", banner, flow, core.latency, what, take=True, ii=ii)
    files = {f"{module}.v": top, f"{module}_core.v": core.text, **core.files}
    return (files, list(files) + [f"kh_fp_{f.name}_{k}_core.v" for k in sorted(units)], (core.latency, tl), units,
            core.take_wait)
