"""Verilog-2005 for seed 002's closed form (hls/kernels/kh_fp_fk5.h) in one format, fully
pipelined (II = 1): four sin/cos units, 36 multipliers and 16 adders in the model's order of
operations, each operand delayed to the cycle its operator takes it (as soon as possible
scheduling), the twelve results aligned and registered.

The schedule is the model's dataflow graph, OPS; the robot's constants d1, d2, l2 come from its
file, rounded to the format by the generator as the C model's kh_fp_from_double does.
"""
from __future__ import annotations

from . import vpipe
from .verilog_fp import FpFormat, round_to_format

# (result, operator, operand, operand); "-x" is x negated (exact: the sign flips)
OPS = [
    ("a", "mul", "S2", "C4"), ("b", "mul", "S2", "S4"),
    ("t1", "mul", "C1", "a"), ("t2", "mul", "S1", "S4"), ("u", "sub", "-t1", "t2"),
    ("t3", "mul", "S1", "a"), ("t4", "mul", "C1", "S4"), ("v", "add", "-t3", "t4"),
    ("c12", "mul", "C1", "C2"), ("s12", "mul", "S1", "C2"), ("c24", "mul", "C2", "C4"),
    ("c1s2", "mul", "C1", "S2"), ("s1s2", "mul", "S1", "S2"),
    ("m00", "mul", "u", "C5"), ("m01", "mul", "c12", "S5"), ("r0", "sub", "m00", "m01"),
    ("m30", "mul", "v", "C5"), ("m31", "mul", "s12", "S5"), ("r3", "sub", "m30", "m31"),
    ("m60", "mul", "c24", "C5"), ("m61", "mul", "S2", "S5"), ("r6", "sub", "m60", "m61"),
    ("m10", "mul", "u", "S5"), ("m11", "mul", "c12", "C5"), ("r1", "sub", "-m10", "m11"),
    ("m40", "mul", "v", "S5"), ("m41", "mul", "s12", "C5"), ("r4", "sub", "-m40", "m41"),
    ("m70", "mul", "c24", "S5"), ("m71", "mul", "S2", "C5"), ("r7", "sub", "-m70", "m71"),
    ("m20", "mul", "C1", "b"), ("m21", "mul", "S1", "C4"), ("r2", "add", "-m20", "m21"),
    ("m50", "mul", "S1", "b"), ("m51", "mul", "C1", "C4"), ("r5", "sub", "-m50", "m51"),
    ("r8", "mul", "C2", "S4"),
    ("n00", "mul", "c12", "d3"), ("n01", "mul", "c1s2", "l2"), ("n02", "sub", "-n00", "n01"),
    ("n03", "mul", "S1", "d2"), ("p0", "add", "n02", "n03"),
    ("n10", "mul", "s12", "d3"), ("n11", "mul", "s1s2", "l2"), ("n12", "sub", "-n10", "n11"),
    ("n13", "mul", "C1", "d2"), ("p1", "sub", "n12", "n13"),
    ("n20", "mul", "S2", "d3"), ("n21", "mul", "l2", "C2"), ("n22", "add", "-n20", "n21"),
    ("p2", "add", "n22", "d1"),
]
TRIG = (("1", 0), ("2", 1), ("4", 3), ("5", 4))   # S_i, C_i from joint value q[j]
OUTS = ["p0", "p1", "p2"] + [f"r{i}" for i in range(9)]


def robot_constants(f: FpFormat, robot) -> dict:
    """d1, d2, l2 of the robot (hls/kernels/kh_fp_fk5.h) rounded to the format: the double the
    robot loader reads, rounded to nearest even (kh_fp_from_double)."""
    vals = {"d1": robot.links[0].d, "d2": robot.links[1].d, "l2": robot.links[1].a}
    return {k: round_to_format(f, x) for k, x in vals.items()}


def schedule(lat: dict) -> tuple[dict, dict]:
    """ASAP: the cycle each operator takes its operands (start) and each value's ready cycle."""
    ready = {"d3": 0, "d1": None, "d2": None, "l2": None}
    for s, _ in TRIG:
        ready[f"S{s}"] = ready[f"C{s}"] = lat["sincos"]
    start = {}
    for name, op, a, b in OPS:
        ts = [ready[x.lstrip("-")] for x in (a, b) if ready[x.lstrip("-")] is not None]
        start[name] = max(ts)
        ready[name] = start[name] + lat[op]
    return start, ready


def emit_pipe_core(f: FpFormat, banner: str, consts: dict, lat: dict) -> tuple[str, int]:
    """kh_fp_<fmt>_fk5_pipe_core; lat: the cores' latencies {"mul", "add", "sub", "sincos"}."""
    N, E, M = f.n, f.e, f.m
    start, ready = schedule(lat)
    t_out = max(ready[o] for o in OUTS)
    P = vpipe.StallPipe()
    taps: dict = {}            # value -> set of delays needed

    def use(x: str, at: int) -> str:
        neg = x.startswith("-")
        x = x.lstrip("-")
        if ready[x] is None:
            w = f"k_{x}"
        else:
            d = at - ready[x]
            assert d >= 0
            taps.setdefault(x, set()).add(d)
            w = f"y_{x}" if d == 0 else f"y_{x}_d{d - 1}"
        return f"{{~{w}[{N - 1}], {w}[{N - 2}:0]}}" if neg else w

    inst = []
    inst.append(f"    wire [{N - 1}:0] y_d3 = i_q2;")
    for k, x in consts.items():
        inst.append(f"    wire [{N - 1}:0] k_{k} = {N}'d{x};")
    for s, j in TRIG:
        inst.append(f"    wire [{N - 1}:0] y_S{s}, y_C{s};")
        inst.append(f"    kh_fp_{f.name}_sincos_core sc{s} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                    f".i_x(i_q{j}), .o_valid(vu_sc{s}), .o_s(y_S{s}), .o_c(y_C{s}));")
    for name, op, a, b in OPS:
        at = start[name]
        inst.append(f"    wire [{N - 1}:0] y_{name};")
        inst.append(f"    kh_fp_{f.name}_{op}_core u_{name} (.clk(clk), .rst(rst), .en(en), .i_valid(1'b1), "
                    f".i_a({use(a, at)}), .i_b({use(b, at)}), .o_valid(vu_{name}), .o_y(y_{name}));")
    outs = [use(o, t_out) for o in OUTS]
    # an angle outside the sin/cos domain makes every result NaN (the model's status)
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    inst.append("    wire dom = " + " || ".join(f"y_S{s} == {nan}" for s, _ in TRIG) + ";")
    taps.setdefault("dom", set()).add(t_out - lat["sincos"])
    dom = "dom" if t_out == lat["sincos"] else f"dom_d{t_out - lat['sincos'] - 1}"
    # delay lines: one shift register per value, as long as its latest use
    for x, ds in sorted(taps.items()):
        if max(ds) == 0:
            continue
        w = 1 if x == "dom" else N
        src = "dom" if x == "dom" else f"y_{x}"
        P.delay(src, w, src, max(ds))
    for i, o in enumerate(OUTS):
        P.reg(f"f_{o}", N, f"{dom} ? {nan} : {outs[i]}")
    P.reg("f_dom", 1, dom)
    n = t_out + 1
    ports = ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid"]
    ports += [f"input  wire [{N - 1}:0] i_q{j}" for j in range(5)]
    ports += ["output wire o_valid"] + [f"output wire [{N - 1}:0] o_{o}" for o in OUTS] + ["output wire o_status"]
    L = vpipe.module(f"kh_fp_{f.name}_fk5_pipe_core", banner, ports)
    L.append(f"    // {n} cycles: sin/cos {lat['sincos']}, mul {lat['mul']}, add/sub {lat['add']}; "
             f"36 multipliers, 16 adders, 4 sin/cos units")
    L += P.decls()
    L += vpipe.valid_chain(n, "i_valid")
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // the units run in lock step with v")
    L.append("    wire " + ", ".join([f"vu_sc{s}" for s, _ in TRIG] + [f"vu_{nm}" for nm, _, _, _ in OPS]) + ";")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L += inst
    L += P.body
    L += P.always()
    L += [f"    assign o_valid = v[{n - 1}];"] + [f"    assign o_{o} = f_{o};" for o in OUTS]
    L += ["    assign o_status = f_dom;"]
    L += vpipe.end_module()
    return "\n".join(L) + "\n", n


def emit_pipe_top(f: FpFormat, banner: str, core_latency: int) -> tuple[str, int]:
    """kh_fp_<fmt>_fk5_pipe: the kernel running free behind the output FIFO. Inputs s_q0..s_q4
    (theta1, theta2, d3, theta4, theta5), outputs m_p0..m_p2, m_r0..m_r8 (row-major R) and
    m_status (1: an angle outside the sin/cos domain, every result NaN)."""
    N = f.n
    ports = ["input  wire clk", "input  wire rst", "input  wire s_valid", "output wire s_ready"]
    ports += [f"input  wire [{N - 1}:0] s_q{j}" for j in range(5)]
    ports += ["output wire m_valid", "input  wire m_ready"]
    ports += [f"output wire [{N - 1}:0] m_{o}" for o in OUTS] + ["output wire m_status"]
    L = vpipe.module(f"kh_fp_{f.name}_fk5_pipe", banner, ports)
    W = 12 * N + 1
    outs = "{" + ", ".join(f"m_{o}" for o in OUTS) + ", m_status}"
    fifo, latency = vpipe.credit_fifo(W, core_latency, "c_valid", "c_y", outs)
    L += fifo
    L += ["    wire c_valid;", f"    wire [{N - 1}:0] " + ", ".join(f"c_{o}" for o in OUTS) + ";", "    wire c_status;",
          "    wire [%d:0] c_y = {%s, c_status};" % (W - 1, ", ".join(f"c_{o}" for o in OUTS)),
          f"    kh_fp_{f.name}_fk5_pipe_core core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), "
          + ", ".join(f".i_q{j}(s_q{j})" for j in range(5)) + ", .o_valid(c_valid), "
          + ", ".join(f".o_{o}(c_{o})" for o in OUTS) + ", .o_status(c_status));"]
    L += vpipe.end_module()
    return "\n".join(L) + "\n", latency
