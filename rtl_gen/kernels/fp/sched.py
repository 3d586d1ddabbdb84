"""A floating-point dataflow graph (kernels/fp/flow.py, Flow) on a fixed set of units, one input at a
time, as seed 002 builds its kernel: a resource-constrained schedule (4 multipliers and 2
add/subtract units for the seed; every sin/cos node has its own unit, the seed's 8 trig units)
and a controller that counts cycles.

Schedule (list scheduling, cycle by cycle): a node is ready when its operands are; among the
ready nodes the one with the longest path to the end goes first (ties: the model's order), as
long as a unit of its kind is free in that cycle. The units are the pipelined cores (II = 1),
so a unit takes a new operation every cycle. A subtraction runs on an adder with its second
operand negated, which is the same operation bit for bit (a - b = a + (-b) in IEEE 754, signed
zeros and NaN included). Each result is captured in its own register in the cycle it leaves its
unit, and a consumer in that very cycle takes it straight from the unit.

Handshake: s_ready while no input is being worked on and the last result has been taken
(m_valid && m_ready frees it in the same cycle); m_valid from the cycle after the last result
was captured until m_ready. The latency per output (seed 002's Table 7) is in the JSON.
"""
from __future__ import annotations

from ...hdl.module import end_module, module_header, stream_ports
from ...hdl.signal import clog2

from .units import FpFormat
from .flow import Flow, operand_name, stream_data


def schedule(flow: Flow, lat: dict, n_mul: int, n_add: int) -> tuple[dict, dict, dict]:
    """(issue cycle, unit) per node, and each value's ready cycle (None: a constant). Cycle 0 is
    the first after the input was taken; inputs are ready in it."""
    ready: dict = {x: 0 for x in flow.inputs}
    ready.update({k: None for k in flow.consts})
    kind = {r: ("sincos" if op == "sincos" else "mul" if op == "mul" else "add") for r, op, _, _ in flow.nodes}
    L = {"sincos": lat["sincos"], "mul": lat["mul"], "add": lat["add"]}
    deps = {r: [operand_name(x) for x in (a, b) if x is not None] for r, op, a, b in flow.nodes}
    made = {}
    for r, op, _, _ in flow.nodes:
        for v in ([f"S{r}", f"C{r}", f"D{r}"] if op == "sincos" else [r]):
            made[v] = r
    # longest path from a node's issue to the end (its own latency included)
    users: dict = {r: [] for r, _, _, _ in flow.nodes}
    for r, ds in deps.items():
        for d in ds:
            if d in made:
                users[made[d]].append(r)
    prio: dict = {}
    for r, _, _, _ in reversed(flow.nodes):
        prio[r] = L[kind[r]] + max((prio[u] for u in users[r]), default=0)
    order = {r: i for i, (r, _, _, _) in enumerate(flow.nodes)}
    issue, unit = {}, {}
    pending = [r for r, _, _, _ in flow.nodes]
    t = 0
    while pending:
        free = {"mul": n_mul, "add": n_add, "sincos": 10 ** 9}
        cand = [r for r in pending
                if all(d not in made or (made[d] in issue and ready[d] is not None and ready[d] <= t) for d in deps[r])]
        cand.sort(key=lambda r: (-prio[r], order[r]))
        for r in cand:
            k = kind[r]
            if free[k] == 0:
                continue
            used = {"mul": n_mul, "add": n_add, "sincos": 10 ** 9}[k] - free[k]
            free[k] -= 1
            issue[r] = t
            unit[r] = used if k != "sincos" else r
            for v in [x for x, m in made.items() if m == r]:
                ready[v] = t + L[k]
            pending.remove(r)
        t += 1
        if t > 100000:
            raise RuntimeError("schedule does not converge")
    return issue, unit, ready


def emit_core(f: FpFormat, module: str, banner: str, flow: Flow, lat: dict, n_mul: int = 4, n_add: int = 2
              ) -> tuple[str, dict]:
    """The scheduled kernel with the handshake of the tops (s_valid/s_ready, m_valid/m_ready).
    Returns (text, facts: latency of the handshake, per-output ready cycles, cycles per pose)."""
    N, E, M = f.n, f.e, f.m
    issue, unit, ready = schedule(flow, lat, n_mul, n_add)
    kind = {r: op for r, op, _, _ in flow.nodes}
    trig = [r for r, op, _, _ in flow.nodes if op == "sincos"]
    last = max([ready[operand_name(x)] for _, x in flow.outs if ready[operand_name(x)] is not None] +
               [ready[f"D{t}"] for t in trig] + [0])
    TW = clog2(last + 2)
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    produced_by = {}
    for r, op, _, _ in flow.nodes:
        for v in ([f"S{r}", f"C{r}", f"D{r}"] if op == "sincos" else [r]):
            produced_by[v] = r

    def out_of(v: str) -> str:
        """The wire a value leaves its unit on."""
        r = produced_by[v]
        if kind[r] == "sincos":
            return {"S": f"sc{r}_s", "C": f"sc{r}_c", "D": f"sc{r}_d"}[v[0]]
        return f"{'mu' if kind[r] == 'mul' else 'au'}{unit[r]}_y"

    def val(x: str, t: int) -> str:
        """Operand x for a unit taking it in cycle t."""
        neg, v = x.startswith("-"), operand_name(x)
        if v in flow.consts:
            w = f"k_{v}"
        elif v in flow.inputs:
            w = f"r_{v}"
        elif ready[v] == t:
            w = out_of(v)
        else:
            assert ready[v] < t
            w = f"r_{v}"
        return f"{{~{w}[{N - 1}], {w}[{N - 2}:0]}}" if neg else w

    L = module_header(module, banner, stream_ports(*stream_data(flow, f)))
    cnt = {k: sum(1 for _, o, _, _ in flow.nodes if o == k) for k in ("mul", "add", "sub", "sincos")}
    L.append(f"    // one pose in {last + 2} cycles: {cnt['mul']} multiplications on {n_mul} multipliers, "
             f"{cnt['add'] + cnt['sub']} additions on {n_add} adders, {cnt['sincos']} sin/cos units"
             + (f"; {flow.note}" if flow.note else ""))
    L += [f"    reg busy, done;", f"    reg [{TW - 1}:0] t;"]
    L += [f"    reg [{N - 1}:0] r_{x};" for x in flow.inputs]
    # a value needs its capture register when it is used after the cycle it leaves its unit
    need = {f"D{t}" for t in trig} | {operand_name(x) for _, x in flow.outs if operand_name(x) in produced_by}
    for r, op, a, b in flow.nodes:
        for x in (a, b):
            if x is not None and operand_name(x) in produced_by and ready[operand_name(x)] < issue[r]:
                need.add(operand_name(x))
    values = [v for v in produced_by if v in need]
    for v in values:
        L.append(f"    reg {'' if v.startswith('D') else f'[{N - 1}:0] '}r_{v};")
    L += [f"    wire [{N - 1}:0] k_{k} = {N}'d{v};" for k, v in flow.consts.items()]
    L.append("    wire take = s_valid && s_ready;")
    L.append("    assign s_ready = !busy && (!done || m_ready);")
    # the units: operand multiplexers by cycle
    by_unit: dict = {}
    for r, op, a, b in flow.nodes:
        if op != "sincos":
            by_unit.setdefault(("mu" if op == "mul" else "au", unit[r]), []).append((issue[r], r, op, a, b))
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // the units run free; the schedule knows when")
    L.append("    wire " + ", ".join([f"sc{t}_v" for t in trig] + [f"{p}{u}_v" for (p, u) in by_unit]) + ";")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    for t in trig:
        r, _, a, _ = next(n for n in flow.nodes if n[0] == t)
        L.append("    /* verilator lint_off UNUSEDSIGNAL */  // a sine or cosine the graph does not use")
        L.append(f"    wire [{N - 1}:0] sc{t}_s, sc{t}_c, sc{t}_x;")
        L.append("    /* verilator lint_on UNUSEDSIGNAL */")
        L.append(f"    wire sc{t}_d = sc{t}_s == {nan};")
        L.append(f"    assign sc{t}_x = {val(a, issue[t])};  // taken in cycle {issue[t]}")
        L.append(f"    kh_fp_{f.name}_sincos_core sc{t} (.clk(clk), .rst(rst), .en(1'b1), .i_valid(1'b0), "
                 f".i_x(sc{t}_x), .o_valid(sc{t}_v), .o_s(sc{t}_s), .o_c(sc{t}_c));")
    for (p, u), ops in sorted(by_unit.items()):
        core = f"kh_fp_{f.name}_mul_core" if p == "mu" else f"kh_fp_{f.name}_add_core"
        L.append(f"    reg [{N - 1}:0] {p}{u}_a, {p}{u}_b;")
        L.append(f"    wire [{N - 1}:0] {p}{u}_y;")
        L.append("    always @(*) begin")
        L.append(f"        {p}{u}_a = {N}'d0;")
        L.append(f"        {p}{u}_b = {N}'d0;")
        L.append("        case (t)")
        for tt, r, op, a, b in sorted(ops):
            bb = val(b, tt)
            if op == "sub":  # on an adder: a + (-b)
                bb = val(b[1:] if b.startswith("-") else "-" + b, tt)
            L.append(f"        {TW}'d{tt}: begin {p}{u}_a = {val(a, tt)}; {p}{u}_b = {bb}; end  // {r} = {op}")
        L.append("        default: ;")
        L.append("        endcase")
        L.append("    end")
        L.append(f"    {core} {p}{u} (.clk(clk), .rst(rst), .en(1'b1), .i_valid(1'b0), .i_a({p}{u}_a), "
                 f".i_b({p}{u}_b), .o_valid({p}{u}_v), .o_y({p}{u}_y));")
    # control and the capture registers
    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append("            busy <= 1'b0;")
    L.append("            done <= 1'b0;")
    L.append(f"            t <= {TW}'d0;")
    L.append("        end else begin")
    L.append("            if (done && m_ready) done <= 1'b0;")
    L.append("            if (take) begin")
    L.append("                busy <= 1'b1;")
    L.append(f"                t <= {TW}'d0;")
    L.append("            end else if (busy) begin")
    L.append(f"                t <= t + {TW}'d1;")
    L.append(f"                if (t == {TW}'d{last}) begin")
    L.append("                    busy <= 1'b0;")
    L.append("                    done <= 1'b1;")
    L.append("                end")
    L.append("            end")
    L.append("        end")
    L.append("    end")
    L.append("    always @(posedge clk) begin")
    L.append("        if (take) begin")
    for x in flow.inputs:
        L.append(f"            r_{x} <= s_{x};")
    L.append("        end")
    L.append("        if (busy) begin")
    for v in values:
        L.append(f"            if (t == {TW}'d{ready[v]}) r_{v} <= {out_of(v)};")
    L.append("        end")
    L.append("    end")
    dom = " || ".join(f"r_D{t}" for t in trig) or "1'b0"
    L.append(f"    wire dom = {dom};")
    for o, x in flow.outs:
        v = operand_name(x)
        w = f"k_{v}" if v in flow.consts else f"r_{v}"
        w = f"{{~{w}[{N - 1}], {w}[{N - 2}:0]}}" if x.startswith("-") else w
        L.append(f"    assign m_{o} = dom ? {nan} : {w};")
    L.append("    assign m_status = dom;")
    L.append("    assign m_valid = done;")
    L += end_module()
    facts = {"cycles": last + 2, "outputs": {o: ready[operand_name(x)] for o, x in flow.outs},
             "units": {"mul": n_mul, "add": n_add, "sincos": len(trig)}}
    return "\n".join(L) + "\n", facts
