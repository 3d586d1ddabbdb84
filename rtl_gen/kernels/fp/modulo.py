"""A floating-point dataflow graph (flow.py) at any initiation interval II: the modulo schedule of
schedule/modulo.py bound to shared units, with the multiplexers, holding registers and phase
counter it needs.

An item is taken when the phase counter ph is 0 (every II cycles; the counter waits at 0 while no
item is in flight, so that an idle core takes one at once); its cycle 0 is that cycle.
Unit u of a kind runs, in phase p, the operation the schedule put in its slot (u, p), for the item
that started `start` cycles before; an operation of the unit takes its operands through one
multiplexer on ph. A value ready at cycle r of its item (a unit's output, or an input at 0) is
used there straight from its source, or later from its holding chain: registers loaded in phase
r mod II, each holding the value II cycles, the k-th from cycle r + 1 + k II to r + (k + 1) II.
At II = 1 every operation has a unit of its own and every chain shifts every cycle, the pipeline
flow.py builds. A subtraction runs on an adder with its second operand negated (bit for bit the
same operation). The outputs leave together at the cycle of the latest, registered, NaN with
the status set when a sin/cos argument was outside the units' domain, as flow.py's.
"""
from __future__ import annotations

from ...hdl.module import end_module, module_header
from ...hdl.signal import clog2
from ...schedule.modulo import schedule as modulo_schedule
from .flow import Flow, emit_top, modulo_ops, operand_name
from .units import FpFormat


def emit_core(f: FpFormat, module: str, banner: str, flow: Flow, lat: dict, ii: int,
              units: dict | None = None) -> tuple[str, int, dict[str, int]]:
    """The bare core `module` at interval ii: (text, latency from i_valid to o_valid, units per
    kind). Its ports are flow.emit_core's and o_take, high in
    the cycles in which it takes an item (i_valid outside them is ignored)."""
    N, E, M = f.n, f.e, f.m
    ops = modulo_ops(flow, lat)
    s = modulo_schedule(ops, ii, units, inputs=flow.inputs)
    node = {res: (op, a, b) for res, op, a, b in flow.nodes}
    trig = [res for res, op, _, _ in flow.nodes if op == "sincos"]
    ready = {x: 0 for x in flow.inputs}
    src, width = {x: f"i_{x}" for x in flow.inputs}, {x: N for x in flow.inputs}
    for o in ops:
        u = f"{o.kind}{s.unit[o.name]}"
        names = [f"S{o.name}", f"C{o.name}", f"D{o.name}"] if o.kind == "sincos" else [o.name]
        for v, w in zip(names, (f"y_{u}", f"c_{u}", f"d_{u}") if o.kind == "sincos" else (f"y_{u}",)):
            ready[v], src[v], width[v] = s.ready[o.name], w, 1 if v.startswith("D") and o.kind == "sincos" else N
    t_out = max([ready[operand_name(x)] for _, x in flow.outs if operand_name(x) not in flow.consts] +
                [ready[f"D{t}"] for t in trig] + [0])
    last = dict(ready)

    def need(x: str, at: int) -> None:
        x = operand_name(x)
        if x not in flow.consts:
            assert at >= ready[x], (x, at, ready[x])
            last[x] = max(last[x], at)

    for res, (op, a, b) in node.items():
        for x in (a, b):
            if x is not None:
                need(x, s.start[res])
    for _, x in flow.outs:
        need(x, t_out)
    for t in trig:
        need(f"D{t}", t_out)

    def use(x: str, at: int) -> str:
        neg, x = x.startswith("-"), operand_name(x)
        if x in flow.consts:
            w = f"k_{x}"
        elif at == ready[x]:
            w = src[x]
        else:
            w = f"h_{x}_{(at - ready[x] - 1) // ii}"
        return f"{{~{w}[{N - 1}], {w}[{N - 2}:0]}}" if neg else w

    PW = max(clog2(ii), 1)
    phase = (lambda p: f"ph == {PW}'d{p}") if ii > 1 else (lambda p: "1'b1")
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    n = t_out + 1
    ports = ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid"]
    ports += [f"input  wire [{N - 1}:0] i_{x}" for x in flow.inputs]
    ports += ["output wire o_take", "output wire o_valid"] + [f"output wire [{N - 1}:0] o_{o}" for o, _ in flow.outs]
    ports += ["output wire o_status"]
    L = module_header(module, banner, ports)
    L.append(f"    // II {ii}, {n} cycles from i_valid to o_valid; units: "
             + ", ".join(f"{s.units[k]} {k}" for k in sorted(s.units)) + (f"; {flow.note}" if flow.note else ""))
    L += [f"    wire [{N - 1}:0] k_{k} = {N}'d{v};" for k, v in flow.consts.items()]
    seq = []          # non-blocking assignments under en
    if ii > 1:
        L.append(f"    reg [{PW - 1}:0] ph;   // the slot of the modulo schedule")
        L.append(f"    assign o_take = ph == {PW}'d0;")
    else:
        L.append("    assign o_take = 1'b1;")
    # units: operands multiplexed on the phase, one operation per slot
    unused = []
    for k in sorted(s.units):
        for u in range(s.units[k]):
            name = f"{k}{u}"
            slot = {p: s.slots[(k, u, p)] for p in range(ii) if (k, u, p) in s.slots}
            if not slot:
                continue
            ins = ["x"] if k == "sincos" else ["a", "b"]
            for j, port in enumerate(ins):
                alts = []
                for p, res in slot.items():
                    op, a, b = node[res]
                    x = (a, b)[j]
                    if op == "sub" and j == 1:
                        x = x[1:] if x.startswith("-") else "-" + x
                    alts.append((p, use(x, s.start[res])))
                expr = alts[-1][1]   # the last slot's operand also fills the empty slots
                for p, e in reversed(alts[:-1]):
                    expr = f"{phase(p)} ? {e} : {expr}"
                L.append(f"    wire [{N - 1}:0] {port}_{name} = {expr};")
            unused.append(f"vu_{name}")
            if k == "sincos":
                L.append(f"    wire [{N - 1}:0] y_{name}, c_{name};")
                L.append(f"    kh_fp_{f.name}_sincos_core u_{name} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                         f".i_x(x_{name}), .o_valid(vu_{name}), .o_s(y_{name}), .o_c(c_{name}));")
                L.append(f"    wire d_{name} = y_{name} == {nan};   // outside the domain: the unit's NaN")
            else:
                L.append(f"    wire [{N - 1}:0] y_{name};")
                L.append(f"    kh_fp_{f.name}_{k}_core u_{name} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                         f".i_a(a_{name}), .i_b(b_{name}), .o_valid(vu_{name}), .o_y(y_{name}));")
    # holding chains
    for x in sorted(last, key=lambda v: (ready[v], v)):
        if last[x] <= ready[x]:
            continue
        K = (last[x] - ready[x] - 1) // ii + 1
        w = width[x]
        L.append(f"    reg {f'[{w - 1}:0] ' if w > 1 else ''}" + ", ".join(f"h_{x}_{j}" for j in range(K)) + ";")
        load = [f"h_{x}_0 <= {src[x]};"] + [f"h_{x}_{j} <= h_{x}_{j - 1};" for j in range(1, K)]
        seq.append((phase(ready[x] % ii), load))
    # outputs
    dom = " || ".join(use(f"D{t}", t_out) for t in trig) if trig else "1'b0"
    L.append(f"    wire dom = {dom};")
    L.append(f"    reg [{N - 1}:0] " + ", ".join(f"f_{o}" for o, _ in flow.outs) + ";")
    L.append("    reg f_dom;")
    seq.append((phase(t_out % ii), [f"f_{o} <= dom ? {nan} : {use(x, t_out)};" for o, x in flow.outs]
                + ["f_dom <= dom;"]))
    L.append(f"    reg [{n - 1}:0] v;   // item valid, cycle by cycle")
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // the units run in lock step with v")
    L.append("    wire " + ", ".join(unused) + ";")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append(f"            v <= {n}'d0;")
    if ii > 1:
        L.append(f"            ph <= {PW}'d0;")
    L.append("        end else if (en) begin")
    take = "i_valid && o_take" if ii > 1 else "i_valid"
    L.append(f"            v <= {{v[{n - 2}:0], {take}}};" if n > 1 else f"            v <= {take};")
    if ii > 1:
        # with no item in flight the phase waits at 0, so an idle core takes an item at once
        nxt = f"{{v[{n - 2}:0], {take}}}" if n > 1 else take
        L.append(f"            ph <= {nxt} == {n}'d0 || ph == {PW}'d{ii - 1} ? {PW}'d0 : ph + {PW}'d1;")
    L.append("        end")
    L.append("    end")
    L.append("    always @(posedge clk) begin")
    L.append("        if (en) begin")
    for cond, lines in seq:
        if cond == "1'b1":
            L += [f"            {x}" for x in lines]
        else:
            L.append(f"            if ({cond}) begin")
            L += [f"                {x}" for x in lines]
            L.append("            end")
    L.append("        end")
    L.append("    end")
    L += [f"    assign o_valid = v[{n - 1}];"] + [f"    assign o_{o} = f_{o};" for o, _ in flow.outs]
    L += ["    assign o_status = f_dom;"]
    L += end_module()
    return "\n".join(L) + "\n", n, dict(s.units)


def emit(f: FpFormat, module: str, banner: str, flow: Flow, lat: dict, ii: int, what: str
         ) -> tuple[dict[str, str], list[str], tuple[int, int], dict[str, int]]:
    """`module` (flow.emit_top's top, its input taken in phase 0) and `module`_core at interval
    ii: ({file name: text}, the sources it needs, the unit cores kh_fp_<fmt>_<kind>_core.v of
    the kinds it uses among them, (the core's latency, the top's from the input handshake to
    m_valid), units per kind)."""
    core, cl, units = emit_core(f, f"{module}_core", banner, flow, lat, ii)
    top, tl = emit_top(f, module, f"{module}_core", banner, flow, cl, what, take=True)
    files = {f"{module}.v": top, f"{module}_core.v": core}
    return files, list(files) + [f"kh_fp_{f.name}_{k}_core.v" for k in sorted(units)], (cl, tl), units
