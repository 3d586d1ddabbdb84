"""Verilog-2005 for seed 002's closed form (hls/kernels/kh_fp_fk5.h) in one format, fully
pipelined (II = 1): four sin/cos units, 36 multipliers and 16 adders in the model's order of
operations, each operand delayed to the cycle its operator takes it (as soon as possible
scheduling), the twelve results aligned and registered.

The schedule is the model's dataflow graph, OPS (flow.py builds the pipeline); the robot's constants d1, d2, l2 come from its
file, rounded to the format by the generator as the C model's kh_fp_from_double does.
"""
from __future__ import annotations

from . import flow as verilog_fp_flow
from . import sched as verilog_fp_sched
from .units import FpFormat, round_to_format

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


def flow(consts: dict) -> verilog_fp_flow.Flow:
    """The kernel as a dataflow graph: inputs q0..q4 (theta1, theta2, d3, theta4, theta5)."""
    ren = lambda x: ("-" if x.startswith("-") else "") + ("q2" if x.lstrip("-") == "d3" else x.lstrip("-"))
    nodes = [(s, "sincos", f"q{j}", None) for s, j in TRIG]
    nodes += [(r, op, ren(a), ren(b)) for r, op, a, b in OPS]
    return verilog_fp_flow.Flow(inputs=[f"q{j}" for j in range(5)], consts=dict(consts), nodes=nodes,
                                outs=[(o, o) for o in OUTS], layout="fk5")


def emit_pipe_core(f: FpFormat, banner: str, consts: dict, lat: dict) -> tuple[str, int]:
    """kh_fp_<fmt>_fk5_pipe_core; lat: the cores' latencies {"mul", "add", "sub", "sincos"}."""
    return verilog_fp_flow.emit_core(f, f"kh_fp_{f.name}_fk5_pipe_core", banner, flow(consts), lat)


def emit_pipe_top(f: FpFormat, banner: str, core_latency: int) -> tuple[str, int]:
    """kh_fp_<fmt>_fk5_pipe: the kernel running free behind the output FIFO. Inputs s_q0..s_q4
    (theta1, theta2, d3, theta4, theta5), outputs m_p0..m_p2, m_r0..m_r8 (row-major R) and
    m_status (1: an angle outside the sin/cos domain, every result NaN)."""
    return verilog_fp_flow.emit_top(f, f"kh_fp_{f.name}_fk5_pipe", f"kh_fp_{f.name}_fk5_pipe_core", banner,
                                    flow({}), core_latency, "seed 002's closed form, pipelined")


def emit_sched(f: FpFormat, banner: str, consts: dict, lat: dict) -> tuple[str, dict]:
    """kh_fp_<fmt>_fk5_sched: the kernel as seed 002 builds it, 4 multipliers, 2 add/subtract
    units and 4 sin/cos units (its 8 trig units) under a cycle counter, one pose at a time."""
    return verilog_fp_sched.emit_core(f, f"kh_fp_{f.name}_fk5_sched", banner, flow(consts), lat, 4, 2)
