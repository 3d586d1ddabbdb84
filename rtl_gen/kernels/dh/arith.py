"""Denavit-Hartenberg forward kinematics on CORDIC (seed 001), for one robot and one arithmetic
spec: the operation program, the fixed-point formats and every constant, shared by the C model
(hls/kernels/kh_dh_fk.c, through the generated header) and the generated Verilog.

The chain is evaluated from the tool to the base. Four vectors travel through it: the tool point
p and the three tool axes ex, ey, ez, all in the last link's frame at the start (they are the
tool transform's columns). A link applies, in this order,
    standard  A = Rz(th) Tz(d) Tx(a) Rx(al):   rot x al, add x a, add z d, rot z th
    modified  A = Rx(al) Tx(a) Rz(th) Tz(d):   add z d, rot z th, add x a, rot x al
to all four vectors (translations to p only); the base transform comes last. So the full pose
is base * A1 * ... * An * tool, and R = [ex ey ez].

Arithmetic contract (the C model and the RTL implement exactly this):
  internal words signed, IW = F + 2 bits: p with PF = F - eB fraction bits (|p| < 2^eB, eB from
  the bound B on every intermediate point), axes with AXF = F - 1 (|e| <= 1);
  a rotation about axis k turns the pair (u, v) = the two other components in cyclic order
  (x: (y, z), y: (z, x), z: (x, y)) of every vector:
     joint angle: Z = (q << AG) + offset_z; n_red times: Z > pi: Z -= 2pi, Z < -pi: Z += 2pi;
     pre-rotation: Z > pi/2: Z -= pi, negate all; Z < -pi/2: Z += pi, negate all (negation is
        the ones' complement ~x = -x - 1 here and in quarter turns: wiring in the RTL);
     iteration j = 0..N-1 with s = j: sigma = (Z >= 0) ? +1 : -1
        u -= sigma (v >> s), v += sigma (u >> s)  (both from the old values), Z -= sigma atan_j
     constant angle: the same with sigma_j and the pre-rotation computed here from the angle;
     quarter turns (angles within 1e-12 rad of a multiple of pi/2): (u, v) -> (~v, u);
     gain: every component c <- sum_k sign_k (c >> shift_k), the CSD digits of 1/K (the same K
     for every rotation: sigma is always +-1);
     a vector whose pair is known to be (0, 0) at that point (op.live) is not turned;
  translation: p_k += constant (PF), or p_k += (q << LSH) + offset_p for a prismatic joint;
  outputs: round half to even by OS = F - Wo + 1 bits, to Wo-bit words.
Leading constant operations (the tool, and the last link's constant part) are folded exactly into
the four start vectors.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from fractions import Fraction

from . import cfr
from ... import abi, emit, exact
from ...hdl.signal import rne
from ..cordic.spec import SpecError
from ...robot import Robot

MAX_JOINTS = abi.limit("KH_DH_MAX_JOINTS")
MAX_OPS = abi.limit("KH_DH_MAX_OPS")
MAX_ITERS = abi.limit("KH_ROT_MAX_ITERS")
MAX_CSD = abi.limit("KH_ROT_MAX_CSD")
MAX_RED = abi.limit("KH_DH_MAX_RED")  # steps of 2 pi in the C model's angle reduction
SNAP = 1e-12  # angles this close to a multiple of pi/2 are that multiple (a file's 1.5707963...)
_PP = 240     # bits of the exact folding of constant operations

_SPEC_KEYS = {"name": str, "in_width": int, "out_width": int, "frac": int, "iterations": int,
              "angle_guard": int, "doc": str,
              # optional cores beside the pipelined and folded ones (docs/dh_fk.md):
              "serial": bool,             # the bit-serial datapath (same C model)
              "cfr_estimate_frac": int,   # the CFR-CORDIC pipeline (its own C model), t
              "ii": list}                 # the dataflow graph at these IIs (graph.py)

# the operation kinds, as the C model's enum kh_dh_op_kind (rtl_gen/abi.py) numbers them
OP_NAMES = tuple(c for c, _, _ in abi.ENUMS["kh_dh_op_kind"])
OP_ROT_JOINT, OP_ROT_CONST, OP_ROT_QUARTER, OP_ADD_CONST, OP_ADD_JOINT = \
    (abi.value("kh_dh_op_kind", n) for n in OP_NAMES)
X, Y, Z = 0, 1, 2


@dataclass
class Op:
    kind: int
    axis: int
    joint: int = 0
    pre: int = 0       # ROT_CONST: pre-rotation by pi; ROT_QUARTER: number of quarter turns
    sigma: int = 0     # ROT_CONST: bit j set where sigma_j = +1
    value: int = 0     # ADD_CONST: the constant (PF)
    exact: Fraction = Fraction(0)  # ADD_CONST: the constant itself, which _fold applies unrounded
    angle: float = 0.0  # ROT_CONST / ROT_QUARTER: the angle, for the record
    live: int = 0xF    # rotations: bit i set where vector i's pair is not known to be (0, 0)


def translation_group(ops: list, k: int) -> tuple[list, int]:
    """The translations from ops[k] on, each on a different axis, that one stage of adders does
    at once: (the group, the index after it). The pipelined kernels share this grouping."""
    group, axes = [], set()
    while k < len(ops) and ops[k].kind in (OP_ADD_CONST, OP_ADD_JOINT) and ops[k].axis not in axes:
        group.append(ops[k])
        axes.add(ops[k].axis)
        k += 1
    return group, k


def program_steps(ops: list):
    """The program as the pipelined kernels lay it out, step by step: (k, group, None, None, None)
    for a stage of translations starting at ops[k] (translation_group), else (k, None, op, u, v)
    for the rotation op = ops[k] about op.axis, which turns the pair (u, v)."""
    k = 0
    while k < len(ops):
        if ops[k].kind in (OP_ADD_CONST, OP_ADD_JOINT):
            group, nxt = translation_group(ops, k)
            yield k, group, None, None, None
            k = nxt
            continue
        op = ops[k]
        yield k, None, op, (op.axis + 1) % 3, (op.axis + 2) % 3
        k += 1


def quarter_turn(vec: list, u: int, v: int, pre: int, neg) -> None:
    """vec's pair (u, v) turned by pre quarter turns (1, 2 or 3) in place, exactly: neg(x) is -x
    in the caller's number representation."""
    x, y = vec[u], vec[v]
    if pre == 1:
        vec[u], vec[v] = neg(y), x
    elif pre == 2:
        vec[u], vec[v] = neg(x), neg(y)
    else:
        vec[u], vec[v] = y, neg(x)


def _bits_for(m: float) -> int:
    """Least i with m < 2^i (i may be negative), for m > 0."""
    i = math.frexp(m)[1]      # m = f * 2^i, 0.5 <= f < 1, so m < 2^i
    return i


@dataclass
class DhCore:
    spec: dict
    robot: Robot
    name: str
    Wi: int
    Wo: int
    F: int
    N: int
    AG: int
    eB: int = 0
    AF: int = 0
    LF: int = 0
    ZW: int = 0
    bound: float = 0.0
    ops: list[Op] = field(default_factory=list)
    init: list[list[int]] = field(default_factory=list)  # p, ex, ey, ez
    atan: list[int] = field(default_factory=list)
    csd: list[tuple[int, int]] = field(default_factory=list)
    joints: list[dict] = field(default_factory=list)
    cfr: "cfr.Cfr | None" = None       # the CFR-CORDIC core's part (spec cfr_estimate_frac)
    cfr_live: list[int] = field(default_factory=list)

    IW = property(lambda s: s.F + 2)
    PF = property(lambda s: s.F - s.eB)
    AXF = property(lambda s: s.F - 1)
    ZF = property(lambda s: s.AF + s.AG)
    OS = property(lambda s: s.F - s.Wo + 1)
    POF = property(lambda s: s.Wo - 1 - s.eB)
    AOF = property(lambda s: s.Wo - 2)
    LSH = property(lambda s: s.PF - s.LF)
    pi_z = property(lambda s: exact.pi(s.ZF))
    pi_half_z = property(lambda s: exact.pi(s.ZF - 1))
    two_pi_z = property(lambda s: exact.pi(s.ZF + 1))

    @property
    def n_joints(self) -> int:
        return len(self.robot.links)

    def sigma_of(self, z: int) -> tuple[int, int]:
        """Pre-rotation flag and sigma bits of a rotation by Z (ZF units, |Z| <= pi)."""
        pre = 0
        if z > self.pi_half_z:
            z, pre = z - self.pi_z, 1
        elif z < -self.pi_half_z:
            z, pre = z + self.pi_z, 1
        mask = 0
        for j in range(self.N):
            if z >= 0:
                mask |= 1 << j
                z -= self.atan[j]
            else:
                z += self.atan[j]
        return pre, mask


def _exact_pi(bits: int) -> Fraction:
    return Fraction(exact.pi(bits), 1 << bits)


def _zyz(m) -> list[float]:
    """Angles (psi, theta, phi) with R = Rz(phi) Ry(theta) Rz(psi), applied first to last."""
    r = [row[:3] for row in m[:3]]
    st = math.hypot(r[0][2], r[1][2])
    if st > 1e-9:
        phi = math.atan2(r[1][2], r[0][2])
        th = math.atan2(st, r[2][2])
        psi = math.atan2(r[2][1], -r[2][0])
    elif r[2][2] > 0:
        phi, th, psi = math.atan2(r[1][0], r[0][0]), 0.0, 0.0
    else:
        phi, th, psi = math.atan2(-r[1][0], -r[0][0]), math.pi, 0.0
    # check the decomposition against the matrix
    def rz(a):
        return [[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]]

    def ry(a):
        return [[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]]

    def mul(p, q):
        return [[sum(p[i][k] * q[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    back = mul(mul(rz(phi), ry(th)), rz(psi))
    if max(abs(back[i][j] - r[i][j]) for i in range(3) for j in range(3)) > 1e-6:
        raise SpecError("base: rotation could not be decomposed into z-y-z angles")
    return [psi, th, phi]


def _add_rotation(core: DhCore, ops: list[Op], axis: int, angle: float) -> None:
    """A constant rotation: nothing, quarter turns (wiring), or precomputed sigma."""
    two_pi = 2 * math.pi
    k = round(angle / (math.pi / 2))
    if abs(angle - k * math.pi / 2) < SNAP:
        if k % 4:
            ops.append(Op(OP_ROT_QUARTER, axis, pre=k % 4, angle=angle))
        return
    turns = round(angle / two_pi)
    red = Fraction(angle) - turns * 2 * _exact_pi(core.ZF + 64)   # in [-pi, pi], exact
    z = rne(red * (1 << core.ZF))
    pre, mask = core.sigma_of(z)
    ops.append(Op(OP_ROT_CONST, axis, pre=pre, sigma=mask, angle=angle))


def _link_ops(core: DhCore, i: int) -> list[Op]:
    l = core.robot.links[i]
    rot_x, add_x = [], []
    _add_rotation(core, rot_x, X, l.alpha)
    if l.a != 0:
        add_x.append(Op(OP_ADD_CONST, X, value=rne(Fraction(l.a) * (1 << core.PF)), exact=Fraction(l.a)))
    if l.prismatic:
        add_z = [Op(OP_ADD_JOINT, Z, joint=i)]
        rot_z = []
        _add_rotation(core, rot_z, Z, l.theta)
    else:
        add_z = [Op(OP_ADD_CONST, Z, value=rne(Fraction(l.d) * (1 << core.PF)), exact=Fraction(l.d))] if l.d else []
        rot_z = [Op(OP_ROT_JOINT, Z, joint=i)]
    if core.robot.modified:
        return add_z + rot_z + add_x + rot_x
    return rot_x + add_x + add_z + rot_z


def _fold(core: DhCore, ops: list[Op]) -> list[Op]:
    """Apply the leading constant operations exactly to the tool's vectors; round them once."""
    t = core.robot.tool
    one = 1 << _PP
    vec = [[rne(Fraction(t[r][3]) * one) for r in range(3)]] + \
          [[rne(Fraction(t[r][c]) * one) for r in range(3)] for c in range(3)]
    k = 0
    while k < len(ops) and ops[k].kind in (OP_ROT_CONST, OP_ROT_QUARTER, OP_ADD_CONST):
        op = ops[k]
        u, v = (op.axis + 1) % 3, (op.axis + 2) % 3
        if op.kind == OP_ADD_CONST:
            vec[0][op.axis] += rne(op.exact * one)  # the link's length, not its rounded word
        else:
            if op.kind == OP_ROT_QUARTER:
                s, c = [(0, 1), (1, 0), (0, -1), (-1, 0)][op.pre]
                s, c = s * one, c * one
            else:
                s, c = exact.sin_cos(Fraction(op.angle), _PP)
            for w in vec:
                a, b = w[u], w[v]
                w[u] = (a * c - b * s) >> _PP
                w[v] = (a * s + b * c) >> _PP
        k += 1
    core.init = [[rne(Fraction(x, 1 << (_PP - (core.PF if n == 0 else core.AXF)))) for x in w]
                 for n, w in enumerate(vec)]
    return ops[k:]


def _liveness(c: DhCore, neg_off: int = 1) -> list[int]:
    """Which vectors each rotation turns (a mask per operation). A pair known to be (0, 0) stays
    (0, 0) under a rotation, so the RTL builds no datapath for it; the model skips it too (with
    the ones'-complement pre-rotation it would otherwise become (-1, -1)). Known values are
    tracked exactly through translations and quarter turns, whose negation is -x - neg_off (1:
    conventional, 2: carry-save); a rotation makes its live pairs unknown."""
    val = [[v for v in vec] for vec in c.init]   # int: known; None: depends on the joints
    lives = []
    for op in c.ops:
        lives.append(0)
        a = op.axis
        u, v = (a + 1) % 3, (a + 2) % 3
        if op.kind == OP_ADD_CONST:
            val[0][a] = None if val[0][a] is None else val[0][a] + op.value
        elif op.kind == OP_ADD_JOINT:
            val[0][a] = None
        elif op.kind == OP_ROT_QUARTER:
            inv = lambda x: None if x is None else -x - neg_off
            for w in val:
                x, y = w[u], w[v]
                w[u], w[v] = {1: (inv(y), x), 2: (inv(x), inv(y)), 3: (y, inv(x))}[op.pre]
        else:
            for i, w in enumerate(val):
                if not (w[u] == 0 and w[v] == 0):
                    lives[-1] |= 1 << i
                    w[u] = w[v] = None
    return lives


def build(spec: dict, robot: Robot) -> DhCore:
    for k, v in spec.items():
        if k not in _SPEC_KEYS:
            raise SpecError(f"unknown key '{k}'")
        if not isinstance(v, _SPEC_KEYS[k]) or (isinstance(v, bool) and _SPEC_KEYS[k] is not bool):
            raise SpecError(f"key '{k}' must be {_SPEC_KEYS[k].__name__}")
    for k in ("name", "in_width", "out_width", "frac", "iterations"):
        if k not in spec:
            raise SpecError(f"missing key '{k}'")
    c = DhCore(spec=spec, robot=robot, name=spec["name"], Wi=spec["in_width"],
               Wo=spec["out_width"], F=spec["frac"], N=spec["iterations"],
               AG=spec.get("angle_guard", 4))
    if not 6 <= c.Wi <= 40 or not 6 <= c.Wo <= 40:
        raise SpecError("keys 'in_width'/'out_width' must be in 6..40")
    if not c.Wo <= c.F <= 58:
        raise SpecError("key 'frac' must be in out_width..58")
    emit.ii_list(spec, SpecError)
    if not 4 <= c.N <= MAX_ITERS or not 0 <= c.AG <= 16:
        raise SpecError(f"keys 'iterations' (4..{MAX_ITERS}) / 'angle_guard' (0..16) out of range")
    n = len(robot.links)
    if n > MAX_JOINTS:
        raise SpecError(f"at most {MAX_JOINTS} joints")

    # bound on every intermediate point: rotations keep norms, each link adds at most
    # |a| + max|d|; the tool point starts at |t_tool| and the base adds |t_base|
    norm = lambda m: math.sqrt(sum(m[r][3] ** 2 for r in range(3)))
    c.bound = norm(robot.tool) + robot.reach() + norm(robot.base)
    c.eB = _bits_for(c.bound * (1 + 2 ** -10)) if c.bound > 0 else 0
    if c.POF < 0 or c.PF > 62:
        raise SpecError(f"the chain's extent {c.bound:g} does not fit a {c.Wo}-bit output with "
                        "a non-negative number of fraction bits")
    rev = [l for l in robot.links if not l.prismatic]
    pri = [l for l in robot.links if l.prismatic]
    m_rev = max([max(abs(l.lo), abs(l.hi)) for l in rev] + [3.2])
    c.AF = c.Wi - 1 - max(0, _bits_for(m_rev))
    m_pri = max([max(abs(l.lo), abs(l.hi)) for l in pri] + [2.0 ** c.eB])
    c.LF = c.Wi - 1 - _bits_for(m_pri)
    if not 0 <= c.LF <= 62 or abs(c.LSH) > 62:
        raise SpecError("prismatic limits out of the input format's reach")
    c.atan = [exact.atan_pow2(s, c.ZF) for s in range(c.N)]

    # joints: input limits (rounded as the inputs are), offsets, reduction steps
    zmax = c.pi_z
    for i, l in enumerate(robot.links):
        f = c.LF if l.prismatic else c.AF
        lo, hi = round(l.lo * 2.0 ** f), round(l.hi * 2.0 ** f)
        if max(abs(lo), abs(hi)) >= 1 << (c.Wi - 1):
            raise SpecError(f"links[{i}].limits do not fit the {c.Wi}-bit input")
        j = {"prismatic": l.prismatic, "lo": lo, "hi": hi, "n_red": 0}
        if l.prismatic:
            j["offset"] = rne(Fraction(l.offset) * (1 << c.PF))
        else:
            j["offset"] = rne(Fraction(l.offset) * (1 << c.ZF))
            big = max(abs((lo << c.AG) + j["offset"]), abs((hi << c.AG) + j["offset"]))
            zmax = max(zmax, big)
            if big > c.pi_z:
                j["n_red"] = -(-(big - c.pi_z) // c.two_pi_z)
            if j["n_red"] > MAX_RED:
                raise SpecError(f"links[{i}]: the joint's angle range exceeds +-{2 * MAX_RED + 1} pi")
        c.joints.append(j)
    c.ZW = zmax.bit_length() + 2  # sign, and the iterations' excursion past |Z| (< pi)

    # the gain of N iterations with sigma = +-1 (the same for every rotation)
    k2 = Fraction(1)
    for s in range(c.N):
        k2 /= Fraction((1 << (2 * s)) + 1, 1 << (2 * s))
    kf = c.IW - 1
    c.csd = sorted((kf - pos, sgn) for pos, sgn in exact.csd(exact.sqrt_fraction(k2, kf)))
    if len(c.csd) > MAX_CSD:
        raise SpecError("gain constant needs too many CSD digits")

    ops: list[Op] = []
    for i in reversed(range(n)):
        ops += _link_ops(c, i)
    for axis, ang in zip((Z, Y, Z), _zyz(robot.base)):
        _add_rotation(c, ops, axis, ang)
    for r in range(3):
        if robot.base[r][3] != 0:
            ops.append(Op(OP_ADD_CONST, r, value=rne(Fraction(robot.base[r][3]) * (1 << c.PF)),
                          exact=Fraction(robot.base[r][3])))
    c.ops = _fold(c, ops)
    for op, live in zip(c.ops, _liveness(c)):
        if op.kind in (OP_ROT_JOINT, OP_ROT_CONST):
            op.live = live
    if len(c.ops) > MAX_OPS:
        raise SpecError("too many operations")
    if "cfr_estimate_frac" in spec:
        c.cfr = cfr.Cfr(spec["cfr_estimate_frac"], c.N, c.IW, c.ZF, c.atan)
        c.cfr_live = _liveness(c, 2)
        for d in (c.csd, c.cfr.csd):
            if 2 * sum(1 for _, g in d if g < 0) > 2 * len(d) - 2 or len(d) > MAX_CSD:
                raise SpecError("gain constant: too many (negative) CSD digits for the carry-save chain")
    return c


def load_spec(path: str) -> dict:
    with open(path) as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise SpecError(f"{path}: not valid JSON: {e}") from None


# ---- C header ----------------------------------------------------------------------------
def _i64(v: int) -> str:
    return f"INT64_C({v})"


def _list(vals, fmt=str, per=6) -> str:
    items = [fmt(v) for v in vals]
    lines = [", ".join(items[i:i + per]) for i in range(0, len(items), per)] or ["0"]
    return "{" + ",\n        ".join(lines) + "}"


def header(c: DhCore, banner: str, symbol: str, guard: str, extra: list[str]) -> str:
    from ...hdl.c_abi import banner_comment
    L = banner_comment(banner)
    L += [f"#ifndef {guard}", f"#define {guard}", '#include "kh_dh_fk.h"', ""]
    L.append(f"/* robot '{c.robot.name}' ({len(c.robot.links)} joints, {c.robot.length_unit}),"
             f" bound {c.bound:.9g} {c.robot.length_unit} on every point of the chain */")
    L.append(f"static const kh_dh_cfg {symbol} = {{")
    L.append(f"    /* n_joints */ {c.n_joints}, /* n_ops */ {len(c.ops)}, /* iters */ {c.N},"
             f" /* n_csd */ {len(c.csd)},")
    L.append(f"    /* in_width */ {c.Wi}, /* out_width */ {c.Wo}, /* iw */ {c.IW},"
             f" /* zw */ {c.ZW}, /* out_shift */ {c.OS},")
    L.append(f"    /* angle_frac */ {c.AF}, /* angle_guard */ {c.AG}, /* len_frac */ {c.LF},"
             f" /* pos_frac */ {c.PF}, /* axis_frac */ {c.AXF},")
    L.append(f"    /* pos_out_frac */ {c.POF}, /* axis_out_frac */ {c.AOF},"
             f" /* len_shift */ {c.LSH},")
    L.append(f"    /* pi_half_z */ {_i64(c.pi_half_z)}, /* pi_z */ {_i64(c.pi_z)},"
             f" /* two_pi_z */ {_i64(c.two_pi_z)},")
    js = c.joints + [{"prismatic": 0, "lo": 0, "hi": 0, "n_red": 0, "offset": 0}] * (MAX_JOINTS - c.n_joints)
    L.append(f"    /* prismatic */ {_list([int(j['prismatic']) for j in js], per=8)},")
    L.append(f"    /* n_red */ {_list([j['n_red'] for j in js], per=8)},")
    L.append(f"    /* offset */ {_list([j['offset'] for j in js], _i64, 4)},")
    L.append(f"    /* lo */ {_list([j['lo'] for j in js], _i64, 4)},")
    L.append(f"    /* hi */ {_list([j['hi'] for j in js], _i64, 4)},")
    L.append(f"    /* atan */ {_list(c.atan + [0] * (MAX_ITERS - c.N), _i64, 4)},")
    L.append(f"    /* csd_shift */ {_list([s for s, _ in c.csd] + [0] * (MAX_CSD - len(c.csd)), per=16)},")
    L.append(f"    /* csd_sign */ {_list([g for _, g in c.csd] + [0] * (MAX_CSD - len(c.csd)), per=16)},")
    L.append(f"    /* init: p, ex, ey, ez */ {{{', '.join(_list(v, _i64, 3) for v in c.init)}}},")
    L.append("    /* ops: kind, axis, joint, pre, live, sigma, value */ {")
    for op in c.ops:
        L.append(f"        {{{OP_NAMES[op.kind]}, {op.axis}, {op.joint}, {op.pre}, {op.live:#x},"
                 f" UINT64_C({op.sigma:#x}), {_i64(op.value)}}},")
    L.append("    }")
    L.append("};")
    if c.cfr is not None:
        L += [""] + cfr_header(c, symbol + "_CFR")
    L += [""] + extra + ["", f"#endif /* {guard} */"]
    return "\n".join(L) + "\n"


def cfr_header(c: DhCore, symbol: str) -> list[str]:
    x = c.cfr
    M = cfr.MAX_MICRO
    st = x.steps
    pad = lambda v, n: v + [0] * (n - len(v))
    L = ['#include "kh_dh_fk_cfr.h"',
         f"/* CFR-CORDIC core: t = {x.t} estimate fraction bits, {len(st)} micro-steps per joint"
         f" rotation ({len(st) - x.n} correcting) */",
         f"static const kh_dh_cfr_cfg {symbol} = {{",
         f"    /* cw */ {x.CW},",
         f"    /* sched: uw, est_frac, est_shift, est_width, n_micro */ {{{x.UW}, {x.t}, {x.ES}, {x.EW}, {len(st)},",
         f"        /* shift */ {_list(pad([k for k, _, _ in st], M), per=16)},",
         f"        /* corr */ {_list(pad([int(cr) for _, cr, _ in st], M), per=16)},",
         f"        /* three */ {_list(pad([int(tv) for _, _, tv in st], M), per=16)},",
         f"        /* uconst */ {_list(pad(x.const, M), _i64, 4)}}},",
         f"    /* n_csd */ {len(x.csd)},",
         f"    /* csd_shift */ {_list(pad([s for s, _ in x.csd], MAX_CSD), per=16)},",
         f"    /* csd_sign */ {_list(pad([g for _, g in x.csd], MAX_CSD), per=16)},",
         f"    /* live */ {_list(pad(c.cfr_live, MAX_OPS), per=16)}",
         "};"]
    return L


def meta(c: DhCore) -> dict:
    """Every number of the configuration, for hosts that load a robot at run time."""
    return {
        "robot": c.robot.name, "length_unit": c.robot.length_unit, "n_joints": c.n_joints,
        "iters": c.N, "in_width": c.Wi, "out_width": c.Wo, "iw": c.IW, "zw": c.ZW,
        "out_shift": c.OS, "angle_frac": c.AF, "angle_guard": c.AG, "len_frac": c.LF,
        "pos_frac": c.PF, "axis_frac": c.AXF, "pos_out_frac": c.POF, "axis_out_frac": c.AOF,
        "len_shift": c.LSH, "pi_half_z": c.pi_half_z, "pi_z": c.pi_z, "two_pi_z": c.two_pi_z,
        "joints": c.joints, "atan": c.atan, "csd": [list(d) for d in c.csd], "init": c.init,
        # sigma as a hex string: up to 62 bits, beyond a JSON reader's exact doubles
        "ops": [{"kind": o.kind, "axis": o.axis, "joint": o.joint, "pre": o.pre, "live": o.live,
                 "sigma": f"{o.sigma:#x}", "value": o.value} for o in c.ops],
        "bound": c.bound,
        **({"cfr": {"t": c.cfr.t, "cw": c.cfr.CW, "uw": c.cfr.UW, "est_shift": c.cfr.ES,
                    "est_width": c.cfr.EW,
                    "steps": [{"shift": k, "corr": int(cr), "three": int(tv), "uconst": u}
                              for (k, cr, tv), u in zip(c.cfr.steps, c.cfr.const)],
                    "csd": [list(d) for d in c.cfr.csd], "live": c.cfr_live}}
           if c.cfr is not None else {}),
    }
