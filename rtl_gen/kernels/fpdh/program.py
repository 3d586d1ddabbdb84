"""The floating-point DH chain of any robot (hls/kernels/kh_fp_dh.h): its operation program and
every constant, rounded to the format here and only here (the C model and the RTL read them).

Contract (each operation rounds once, in the format f; negation is exact):
  T starts as the robot's base (R column-wise as x, y, z; p), identity when it has none.
  Per link, standard DH: Rx(alpha), Tx(a), Tz(d), Rz(theta) applied from the right in the order
  T Rz(theta) Tz(d) Tx(a) Rx(alpha); modified (Craig): T Rx(alpha) Tx(a) Rz(theta) Tz(d).
  A rotation about Z turns the columns (u, v) = (x, y), about X (y, z), by angle t with
  c = cos t, s = sin t:  u' = c u + s v,  v' = c v - s u  (per component, left to right).
    - by a joint angle: c, s = kh_fp_sincos(q_j), or of q_j + offset when the offset is not 0;
    - by a constant within 1e-12 of a multiple k of pi/2 (rtl_gen/kernels/dh/arith.py SNAP): k quarter turns,
      exact: (u, v) -> (v, -u), (-u, -v), (-v, u); k = 0 is no operation;
    - by another constant: c, s its cosine and sine correctly rounded to the format.
  A translation along X (Z) by l: p_k += l x_k (z_k), skipped when l is the constant 0; a
  prismatic joint's l is q_j, or q_j + offset.
  The tool, unless it is the identity: R' = R Rt, R'_ij = (R_i0 Rt_0j + R_i1 Rt_1j) + R_i2 Rt_2j,
  p'_i = ((p_i + R_i0 pt_0) + R_i1 pt_1) + R_i2 pt_2.
  Any joint angle outside the sin/cos domain makes every result NaN (status DOMAIN).
Constants (a, d, offsets, base, tool): the robot loader's double, rounded to nearest even.
"""
from __future__ import annotations

import math
from fractions import Fraction

from ... import abi
from ..fp import trig as fp_trig
from ..dh.arith import SNAP
from ..fp.units import round_to_format

MAX_JOINTS = abi.limit("KH_FP_DH_MAX_JOINTS")
MAX_OPS = abi.limit("KH_FP_DH_MAX_OPS")
X, Z = 0, 2
# the operation kinds, as the C model's enum kh_fp_dh_op_kind (rtl_gen/abi.py) numbers them
KIND_NAMES = [c for c, _, _ in abi.ENUMS["kh_fp_dh_op_kind"]]
ROT_JOINT, ROT_CONST, ROT_QUARTER, ADD_CONST, ADD_JOINT = (abi.value("kh_fp_dh_op_kind", n) for n in KIND_NAMES)

_BITS = 320  # fixed-point fraction bits of the exact cosine and sine


def _cos_sin(x: float) -> tuple[Fraction, Fraction]:
    """cos x and sin x of a double to within 2^-(_BITS - 8), from PI's 600 bits and the Taylor
    series in integers (for rounding to a format of at most 53 bits: correct unless the value
    lies within 2^-310 of a rounding boundary)."""
    fx = Fraction(x)
    two_pi = 2 * fp_trig.PI
    k = math.floor(fx / two_pi + Fraction(1, 2))
    r = fx - k * two_pi                          # |r| <= pi, error below 2^-590 k
    one = 1 << _BITS
    neg = r < 0                                  # sin(-r) = -sin r: the series on |r|, so that
    R = (abs(r.numerator) << _BITS) // r.denominator  # every term shrinks to 0 (floor division)
    R2 = (R * R) >> _BITS
    c, s = 0, 0
    term_c, term_s = one, R
    n = 0
    while term_c or term_s:
        sign = -1 if n % 2 else 1
        c += sign * term_c
        s += sign * term_s
        term_c = (term_c * R2 >> _BITS) // ((2 * n + 1) * (2 * n + 2))
        term_s = (term_s * R2 >> _BITS) // ((2 * n + 2) * (2 * n + 3))
        n += 1
    return Fraction(c, one), Fraction(-s if neg else s, one)


def _rotation(f, ops: list, axis: int, angle: float) -> None:
    k = round(angle / (math.pi / 2))
    if abs(angle - k * math.pi / 2) < SNAP:
        if k % 4:
            ops.append({"kind": ROT_QUARTER, "axis": axis, "k": k % 4})
        return
    c, s = _cos_sin(angle)
    ops.append({"kind": ROT_CONST, "axis": axis, "c": round_to_format(f, c), "s": round_to_format(f, s)})


def build(f, robot) -> dict:
    """The program and constants of robot in format f (a verilog_fp.FpFormat)."""
    if len(robot.links) > MAX_JOINTS:
        raise ValueError(f"{robot.name}: more than {MAX_JOINTS} joints")
    ops = []
    for j, l in enumerate(robot.links):
        rot_x, add_x, rot_z, add_z = [], [], [], []
        _rotation(f, rot_x, X, l.alpha)
        if l.a != 0:
            add_x.append({"kind": ADD_CONST, "axis": X, "c": round_to_format(f, l.a)})
        if l.prismatic:
            add_z.append({"kind": ADD_JOINT, "axis": Z, "joint": j, "k": int(l.offset != 0),
                          "c": round_to_format(f, l.offset)})
            _rotation(f, rot_z, Z, l.theta)
        else:
            if l.d != 0:
                add_z.append({"kind": ADD_CONST, "axis": Z, "c": round_to_format(f, l.d)})
            rot_z.append({"kind": ROT_JOINT, "axis": Z, "joint": j, "k": int(l.offset != 0),
                          "c": round_to_format(f, l.offset)})
        ops += (rot_x + add_x + rot_z + add_z) if robot.modified else (rot_z + add_z + add_x + rot_x)
    for o in ops:
        o.setdefault("joint", 0)
        o.setdefault("k", 0)
        o.setdefault("c", 0)
        o.setdefault("s", 0)

    def mat(m):  # R row-major, then p
        return [round_to_format(f, float(m[i][j])) for i in range(3) for j in range(3)] + \
               [round_to_format(f, float(m[i][3])) for i in range(3)]

    ident = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    return {"n_joints": len(robot.links), "ops": ops, "base": mat(robot.base), "tool": mat(robot.tool),
            "has_tool": int(robot.tool != ident),
            "prismatic": [int(l.prismatic) for l in robot.links],
            "lo": [l.lo for l in robot.links], "hi": [l.hi for l in robot.links]}


def header(f, prog: dict, banner: str, sym: str) -> str:
    """A C header with the kh_fp_dh_cfg initializer {sym}, for tests and firmware."""
    L = [f"/* {line} */" for line in banner.splitlines()]
    L += [f"#ifndef {sym}_H", f"#define {sym}_H", "", '#include "kh_fp_dh.h"', ""]
    ops = []
    for o in prog["ops"]:
        ops.append(f"        {{{KIND_NAMES[o['kind']]}, {o['axis']}, {o['joint']}, {o['k']}, "
                   f"UINT64_C(0x{o['c']:x}), UINT64_C(0x{o['s']:x})}},")
    mat = lambda m: ", ".join(f"UINT64_C(0x{v:x})" for v in m)
    L += [f"#define {sym} {{ \\", f"    {{{f.e}, {f.m}, {int(f.ftz)}}}, {prog['n_joints']}, {len(prog['ops'])}, "
          f"{prog['has_tool']}, \\", "    { \\"]
    L += [x + " \\" for x in ops]
    L += ["    }, \\", f"    {{{mat(prog['base'])}}}, \\", f"    {{{mat(prog['tool'])}}} \\", "}", "",
          f"#endif /* {sym}_H */", ""]
    return "\n".join(L)


def to_json(f, prog: dict, robot, banner: str) -> dict:
    """The configuration for hosts that load robots at run time (host/dh/kh_fp_dh_config.hpp);
    bit patterns as hexadecimal strings, limits as the loader's doubles."""
    hexs = lambda v: f"0x{v:x}"
    return {"name": robot.name, "kind": "fp_dh", "e": f.e, "m": f.m, "ftz": f.ftz,
            "n_joints": prog["n_joints"], "has_tool": prog["has_tool"],
            "ops": [{"kind": o["kind"], "axis": o["axis"], "joint": o["joint"], "k": o["k"],
                     "c": hexs(o["c"]), "s": hexs(o["s"])} for o in prog["ops"]],
            "base": [hexs(v) for v in prog["base"]], "tool": [hexs(v) for v in prog["tool"]],
            "prismatic": prog["prismatic"], "lo": prog["lo"], "hi": prog["hi"],
            "reach": robot.reach(), "generated_by": banner}


def dataflow(prog: dict):
    """The program as a dataflow graph (kernels/fp/flow.py, Flow) in kh_fp_dh.c's order of
    operations: inputs q0.., outputs p0..p2, r0..r8 (row-major R). The state holds, for each
    entry of T, an operand: a constant, an input or a node's result, possibly negated (quarter
    turns only rename and flip signs, as the model's XOR of the sign bit does)."""
    from ..fp.flow import Flow
    n = prog["n_joints"]
    consts: dict = {}
    nodes: list = []

    def const(v: int) -> str:
        nm = f"c{v:x}"
        consts[nm] = v
        return nm

    def neg(x: str) -> str:
        return x[1:] if x.startswith("-") else "-" + x

    def node(op: str, a: str, b: str) -> str:
        r = f"n{len(nodes)}"
        nodes.append((r, op, a, b))
        return r

    base = prog["base"]
    col = [[const(base[3 * i + j]) for i in range(3)] for j in range(3)]   # col[j][i] = R_ij
    pos = [const(base[9 + i]) for i in range(3)]
    qv = {}

    def joint(o) -> str:  # q_j, or q_j + offset
        return node("add", f"q{o['joint']}", const(o["c"])) if o["k"] else f"q{o['joint']}"

    for o in prog["ops"]:
        ui, vi = (0, 1) if o["axis"] == Z else (1, 2)
        u, v = col[ui], col[vi]
        if o["kind"] in (ROT_JOINT, ROT_CONST):
            if o["kind"] == ROT_JOINT:
                t = joint(o)
                r = f"t{len(nodes)}"
                nodes.append((r, "sincos", t, None))
                cs, sn = f"C{r}", f"S{r}"
            else:
                cs, sn = const(o["c"]), const(o["s"])
            for k in range(3):
                nu = node("add", node("mul", cs, u[k]), node("mul", sn, v[k]))
                nv = node("sub", node("mul", cs, v[k]), node("mul", sn, u[k]))
                u[k], v[k] = nu, nv
        elif o["kind"] == ROT_QUARTER:
            for i in range(3):
                a, b = u[i], v[i]
                u[i] = b if o["k"] == 1 else neg(a) if o["k"] == 2 else neg(b)
                v[i] = neg(a) if o["k"] == 1 else neg(b) if o["k"] == 2 else a
        else:
            l = const(o["c"]) if o["kind"] == ADD_CONST else joint(o)
            w = col[2 if o["axis"] == Z else 0]
            for k in range(3):
                pos[k] = node("add", pos[k], node("mul", l, w[k]))
    if prog["has_tool"]:
        t = prog["tool"]
        nc = [[None] * 3 for _ in range(3)]
        np_ = [None] * 3
        for i in range(3):
            for j in range(3):
                acc = node("mul", col[0][i], const(t[j]))
                acc = node("add", acc, node("mul", col[1][i], const(t[3 + j])))
                nc[j][i] = node("add", acc, node("mul", col[2][i], const(t[6 + j])))
            np_[i] = node("add", pos[i], node("mul", col[0][i], const(t[9])))
            np_[i] = node("add", np_[i], node("mul", col[1][i], const(t[10])))
            np_[i] = node("add", np_[i], node("mul", col[2][i], const(t[11])))
        col, pos = nc, np_
    outs = [(f"p{i}", pos[i]) for i in range(3)] + [(f"r{3 * i + j}", col[j][i]) for i in range(3) for j in range(3)]
    used = {x.lstrip("-") for _, _, a, b in nodes for x in (a, b) if x} | {x.lstrip("-") for _, x in outs}
    return Flow(inputs=[f"q{j}" for j in range(n)], consts={k: v for k, v in consts.items() if k in used},
                nodes=nodes, outs=outs, layout="fpdh")
