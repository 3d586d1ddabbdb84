"""Pipelined DH forward-kinematics core (II = 1) for one robot, constants folded: the program of
rtl_gen/kernels/dh/arith.py laid out as a stall pipeline, bit-exact with hls/kernels/kh_dh_fk.c.

Layout (free-running: no register has an enable; a valid bit per stage; an output FIFO whose
credits drive s_ready gives full backpressure, credit_fifo):
  stage 0      the joint values and each joint's limit check (the out-of-range mask)
  translations one stage for a group of translations on distinct axes
  rotation     N iteration stages, then the gain: a tree of the CSD terms, one adder level per
               stage. A joint's angle path runs ahead of the vectors (offset, 2 pi reductions,
               pi pre-rotation) so that Z_0 and the pre flag are registers when the vectors
               arrive; the pre-rotation's ones'-complement negation rides in the first
               iteration's adders. A constant angle's directions are wiring.
  quarter turn wiring (ones'-complement negation, absorbed by the next adder's LUTs)
  output       round half to even; zero when a joint was out of range
Components known to be constant (the folded start vectors, zeros) stay constants in the Verilog.
Signals that only wait (joint values, components a rotation does not turn, the out-of-range
mask) go through delay lines: registers when short, a circular-buffer RAM when long.
"""
from __future__ import annotations

from fractions import Fraction

from ...hdl.addsub import addsub, addsub_module, addsub_module_name
from ...hdl.module import end_module, module_header, stream_ports
from ...hdl.pipeline import StallPipe, credit_fifo, ram_delay_module, valid_chain
from ...hdl.signal import floor_shift, lit, rne, round_shift
from ...layout import layout as item_layout

from .arith import DhCore, OP_ADD_CONST, OP_ADD_JOINT, OP_ROT_JOINT, OP_ROT_QUARTER, program_steps, quarter_turn

RAM_MIN_DELAY = 6  # delay lines at least this long become RAMs


class Val:
    """A component: a constant (int) or a signal expression."""
    __slots__ = ("const", "expr")

    def __init__(self, const: int | None = None, expr: str | None = None):
        self.const, self.expr = const, expr

    def is_const(self) -> bool:
        return self.const is not None

    def text(self, w: int) -> str:
        return lit(w, self.const, signed=True) if self.is_const() else self.expr

    def inv(self) -> "Val":
        """Ones' complement, -x - 1."""
        return Val(const=-self.const - 1) if self.is_const() else Val(expr=f"(~{self.expr})")


LAYOUT = item_layout("dh")


def layout_params(c: DhCore) -> dict:
    return {"in_width": c.Wi, "out_width": c.Wo, "n_joints": c.n_joints}


def ports(c: DhCore) -> tuple[list[tuple[str, int]], list[tuple[str, int]]]:
    """(name, width) of the data ports: joint values in; position, rotation (row-major), the
    out-of-range flag and the mask of the joints outside their limits out (rtl_gen/layout.py)."""
    return LAYOUT.ports(layout_params(c))


class JointInputs:
    """The joint values (registered at stage 0) and the prismatic translations (q << LSH) +
    offset (stage 1), delayed on demand to the stage that needs them."""

    def __init__(self, P: StallPipe, q: dict, d: dict, Wi: int, IW: int):
        self.P, self.q, self.d, self.Wi, self.IW = P, q, d, Wi, IW

    @staticmethod
    def _at(P: StallPipe, src: dict, j: int, width: int, stage: int) -> str:
        sig, st = src[j]
        assert stage >= st, "a joint value is needed before it exists"
        out = P.delay_lines([(sig, width)], stage - st, RAM_MIN_DELAY)[0]
        src[j] = (out, stage)
        return out

    def angle(self, j: int, stage: int) -> str:
        return self._at(self.P, self.q, j, self.Wi, stage)

    def length(self, j: int, stage: int) -> str:
        return self._at(self.P, self.d, j, self.IW, stage)


def joint_inputs(P: StallPipe, c: DhCore) -> tuple[str, JointInputs]:
    """Stage 0 of a pipelined core: the joint registers and the out-of-range mask register."""
    Wi, IW, n = c.Wi, c.IW, c.n_joints
    q0 = [P.new_reg("q", Wi, f"s_q{j}") for j in range(n)]
    oor_bits = []
    for j, jt in enumerate(c.joints):
        oor_bits.append(f"($signed(s_q{j}) < {lit(Wi, jt['lo'], signed=True)}) | "
                        f"($signed(s_q{j}) > {lit(Wi, jt['hi'], signed=True)})")
    oor0 = P.new_reg("oor", n, "{" + ", ".join(reversed(oor_bits)) + "}")
    # prismatic joints: d = (q << LSH) + offset, formed at stage 1 and then delayed
    dvals = {}
    for j, jt in enumerate(c.joints):
        if jt["prismatic"]:
            qe = P.new_wire("qe", IW, f"{{{{{IW - Wi}{{{q0[j]}[{Wi - 1}]}}}}, {q0[j]}}}")
            sh = f"({qe} <<< {c.LSH})" if c.LSH >= 0 else f"({qe} >>> {-c.LSH})"
            dvals[j] = P.new_reg("dj", IW, f"{sh} + {lit(IW, jt['offset'], signed=True)}")
    # joint value and the stage it is at
    return oor0, JointInputs(P, {j: (q0[j], 0) for j in range(n)}, {j: (dvals[j], 1) for j in dvals}, Wi, IW)


def angle_stages(n_red: int) -> int:
    """Registers of angle_input: offset, n_red reductions, the compares, the pre-rotation."""
    return n_red + 3


def angle_input(P: StallPipe, c: DhCore, joint: int, q: str) -> tuple[str, str]:
    """A joint's angle path: offset, n_red steps of 2 pi, one register each, then the pi
    pre-rotation in two: the compares with +-pi/2 are registered before they select (their
    carry chains and then the select's fan-out across the die were the critical path of the
    PUMA d12 pipeline, 140.8 MHz on ECP5). ANGLE_STAGES(n_red) registers in all. Returns the
    registers (pre-rotation flag, Z_0)."""
    ZW, Wi, jt = c.ZW, c.Wi, c.joints[joint]
    ze = P.new_wire("ze", ZW, f"{{{{{ZW - Wi}{{{q}[{Wi - 1}]}}}}, {q}}}")
    z = P.new_reg("za", ZW, f"({ze} <<< {c.AG}) + {lit(ZW, jt['offset'], signed=True)}")
    for _ in range(jt["n_red"]):
        z = P.new_reg("zr", ZW, f"({z} > {lit(ZW, c.pi_z, signed=True)}) ? {z} - {lit(ZW, c.two_pi_z, signed=True)} : "
                            f"(({z} < {lit(ZW, -c.pi_z, signed=True)}) ? {z} + {lit(ZW, c.two_pi_z, signed=True)} : {z})")
    hi = P.new_reg("ph", 1, f"{z} > {lit(ZW, c.pi_half_z, signed=True)}")
    lo = P.new_reg("pl", 1, f"{z} < {lit(ZW, -c.pi_half_z, signed=True)}")
    z = P.new_reg("zc", ZW, z)
    pre = P.new_reg("pre", 1, f"{hi} | {lo}")
    zk = P.new_reg("z", ZW, f"{hi} ? {z} - {lit(ZW, c.pi_z, signed=True)} : ({lo} ? {z} + {lit(ZW, c.pi_z, signed=True)} : {z})")
    return pre, zk


class ProgramWalk:
    """The walk over a DH program that the conventional and the carry-save pipeline share: it
    makes the translations and the quarter turns and yields each rotation for the emitter to
    build. stage: the pipeline stage at which the next operation starts; the emitter moves it
    on by the stages of each rotation. state: the four vectors' components (Val or CsVal);
    advance(keep, d): every component not in keep delayed d stages; fold(cur, k): the constant
    cur plus the constant k; add(cur, o, stage): a register for cur plus translation o's word
    at that stage; neg(x): the component x negated."""

    def __init__(self, c: DhCore, state, advance, fold, add, neg):
        self.c, self.state, self.advance, self.fold, self.add, self.neg = c, state, advance, fold, add, neg
        self.stage = 0

    def rotations(self):
        """(k, op, u, v) for each rotation of the program, in order."""
        for k, group, op, u, v in program_steps(list(self.c.ops)):
            if group is not None:
                self.translate(group)
            elif op.kind == OP_ROT_QUARTER:
                for vec in self.state:
                    quarter_turn(vec, u, v, op.pre, self.neg)
            else:
                yield k, op, u, v

    def translate(self, group) -> None:
        """One group of translations of the position column; one stage unless every word
        involved is a constant."""
        pos = self.state[0]
        if all(o.kind == OP_ADD_CONST and pos[o.axis].is_const() for o in group):
            for o in group:
                pos[o.axis] = self.fold(pos[o.axis], o.value)
            return
        if any(o.kind == OP_ADD_JOINT for o in group) and self.stage < 1:
            self.advance(set(), 1 - self.stage)   # d = (q << LSH) + offset exists from stage 1
            self.stage = 1
        new = {}
        for o in group:
            cur = pos[o.axis]
            new[o.axis] = (self.fold(cur, o.value) if o.kind == OP_ADD_CONST and cur.is_const()
                           else self.add(cur, o, self.stage))
        self.advance({(0, a) for a in new if not new[a].is_const()}, 1)
        for a, v in new.items():
            pos[a] = v
        self.stage += 1


def emit_pipe(c: DhCore, tag: str, banner: str) -> tuple[dict[str, str], int]:
    """{file name: text} (the core and its delay-line RAM) and the latency in cycles."""
    IW, N = c.IW, c.N
    P = StallPipe(signed=True)  # every datapath word signed; the stages run free
    asm = addsub_module_name(tag)
    top = f"kh_dh_{tag}_pipe"
    ram_mod = f"kh_dh_{tag}_dly"

    # ---- stage 0: joint values and limit checks ------------------------------------------
    oor0, J = joint_inputs(P, c)
    state = [[Val(const=v) for v in vec] for vec in c.init]

    def advance(keep: set, d: int):
        """Every signal component not in keep waits d stages (one RAM / register set)."""
        sigs = [(i, k) for i in range(4) for k in range(3)
                if (i, k) not in keep and not state[i][k].is_const()]
        outs = P.delay_lines([(state[i][k].expr, IW) for i, k in sigs], d, RAM_MIN_DELAY)
        for (i, k), o in zip(sigs, outs):
            state[i][k] = Val(expr=o)

    def translation(cur: Val, o, stage: int) -> Val:
        rhs = lit(IW, o.value, signed=True) if o.kind == OP_ADD_CONST else J.length(o.joint, stage)
        return Val(expr=P.new_reg("tr", IW, f"{cur.text(IW)} + {rhs}"))

    walk = ProgramWalk(c, state, advance, lambda cur, k: Val(const=cur.const + k), translation, Val.inv)
    for _, op, u, v in walk.rotations():
        stage = walk.stage
        # ---- a rotation ----------------------------------------------------------------------
        turning = [i for i in range(4) if (op.live >> i) & 1]   # dh._liveness
        if op.kind == OP_ROT_JOINT:
            jt = c.joints[op.joint]
            lead = angle_stages(jt["n_red"])  # offset, reductions, compares, pre-rotation
            if stage < lead:              # the angle path needs these stages before the vectors
                advance(set(), lead - stage)
                stage = lead
            pre, zk = angle_input(P, c, op.joint, J.angle(op.joint, stage - lead))
            zw = c.ZW
        else:
            pre = bool(op.pre)
        # iterations: stage + 1 .. stage + N
        cur = {i: [state[i][u], state[i][v]] for i in turning}
        for j in range(N):
            if op.kind == OP_ROT_JOINT:
                zsign = zk if zw == 1 else f"{zk}[{zw - 1}]"
                sig = P.new_wire("sg", 1, f"!{zsign}")   # sigma_j = (Z_j >= 0)
                nsig = P.new_wire("ns", 1, zsign)
            else:
                sig = bool((op.sigma >> j) & 1)
                nsig = not sig
            nxt = {}
            for i in turning:
                U, V = cur[i]
                if j == 0 and pre is True:
                    U, V = U.inv(), V.inv()
                if U.is_const() and V.is_const() and not isinstance(sig, str):
                    uu, vv = U.const, V.const
                    us, vs = floor_shift(uu, j), floor_shift(vv, j)
                    nxt[i] = [Val(const=uu - vs if sig else uu + vs), Val(const=vv + us if sig else vv - us)]
                    continue
                ut, vt = U.text(IW), V.text(IW)
                if j == 0 and isinstance(pre, str):
                    ut = f"({ut} ^ {{{IW}{{{pre}}}}})"
                    vt = f"({vt} ^ {{{IW}{{{pre}}}}})"
                us = ut if j == 0 else P.new_wire("xs", IW, f"{ut} >>> {j}")
                vs = vt if j == 0 else P.new_wire("ys", IW, f"{vt} >>> {j}")
                nu = P.new_reg("x", IW, addsub(P, asm, ut, vs, sig, IW))
                nv = P.new_reg("y", IW, addsub(P, asm, vt, us, nsig, IW))
                nxt[i] = [Val(expr=nu), Val(expr=nv)]
            if op.kind == OP_ROT_JOINT and j + 1 < N:
                nw = min(c.ZW, c.ZF - (j + 1) + 3)   # |Z_j| < 2^(1-j) rad for j >= 1
                znew = addsub(P, asm, zk, lit(zw, c.atan[j], signed=True), sig, zw, top_unused=nw < zw or j + 2 == N)
                if j + 2 == N:   # the last Z only gives its sign
                    zk, zw = P.new_reg("z", 1, f"{znew}[{zw - 1}]"), 1
                else:
                    zk = P.new_reg("z", nw, f"{znew}[{nw - 1}:0]")
                    zw = nw
            cur = nxt
        # gain: sum of sign_k (X >> shift_k), a tree with one adder level per stage
        leaves_of = {}
        for i in turning:
            for side in range(2):
                X = cur[i][side]
                if X.is_const():
                    leaves_of[(i, side)] = [(Val(const=sum(s * floor_shift(X.const, sh) for sh, s in c.csd)), 1)]
                    continue
                leaves_of[(i, side)] = [(Val(expr=P.new_wire("gs", IW, f"{X.expr} >>> {sh}") if sh else X.expr), s)
                                        for sh, s in c.csd]
        levels = 0
        nodes = dict(leaves_of)
        while any(len(v) > 1 for v in nodes.values()):
            for key, lst in nodes.items():
                if len(lst) == 1:
                    val, sgn = lst[0]
                    nodes[key] = [(val if val.is_const() else Val(expr=P.new_reg("gp", IW, val.expr)), sgn)]
                    continue
                pos = [x for x in lst if x[1] > 0]
                neg = [x for x in lst if x[1] < 0]
                out = []
                while pos and neg:
                    (a_, _), (b_, _) = pos.pop(0), neg.pop(0)
                    out.append((Val(expr=P.new_reg("g", IW, f"{a_.text(IW)} - {b_.text(IW)}")), 1))
                for grp, sgn in ((pos, 1), (neg, -1)):
                    while len(grp) >= 2:
                        (a_, _), (b_, _) = grp.pop(0), grp.pop(0)
                        out.append((Val(expr=P.new_reg("g", IW, f"{a_.text(IW)} + {b_.text(IW)}")), sgn))
                    if grp:
                        val, _ = grp.pop(0)
                        out.append((val if val.is_const() else Val(expr=P.new_reg("gp", IW, val.expr)), sgn))
                nodes[key] = out
            levels += 1
        for key, lst in nodes.items():
            val, sgn = lst[0]
            if sgn < 0:
                raise ValueError("gain tree ends with a negative node")
            i, side = key
            state[i][u if side == 0 else v] = val
        depth = N + levels
        advance({(i, u) for i in turning} | {(i, v) for i in turning}, depth)
        walk.stage = stage + depth

    outs, oor_out, stage = output_stage(P, c, state, oor0, walk.stage)
    nst = stage + 1  # register banks 0..stage
    L, latency = module_text(P, c, top, ram_mod, banner, nst, outs, oor_out)
    files = {f"{top}.v": "\n".join(L) + "\n", f"{ram_mod}.v": ram_delay_module(ram_mod, banner),
             f"{asm}.v": addsub_module(asm, banner)}
    return files, latency


def output_stage(P: StallPipe, c: DhCore, state, oor0: str, stage: int):
    """Round every pose component (IW-bit values in state) half to even, zero when a joint was
    out of range: one stage. Returns (output registers, out-of-range mask register, stage)."""
    n, Wo, IW = c.n_joints, c.Wo, c.IW
    oor = P.delay_lines([(oor0, n)], stage, RAM_MIN_DELAY)[0]
    any_oor = P.new_wire("anyoor", 1, f"|{oor}")
    outs = []
    comps = [(0, a) for a in range(3)] + [(1 + i, kk) for kk in range(3) for i in range(3)]
    for i, kk in comps:
        val = state[i][kk]
        if val.is_const():
            r = rne(Fraction(val.const, 1 << c.OS))
            outs.append(P.new_reg("o", Wo, f"{any_oor} ? {lit(Wo, 0, signed=True)} : {lit(Wo, r, signed=True)}"))
            continue
        rn = P.name("rn")
        round_shift(P.body, val.expr, IW, c.OS, Wo, f"{rn}_o", rn)
        outs.append(P.new_reg("o", Wo, f"{any_oor} ? {lit(Wo, 0, signed=True)} : {rn}_o"))
    oor_out = P.new_reg("om", n, oor)
    return outs, oor_out, stage + 1


def module_text(P: StallPipe, c: DhCore, top: str, ram_mod: str, banner: str, nst: int, outs,
                oor_out) -> tuple[list[str], int]:
    """The pipelined core's module: ports, the valid chain of nst stages, every register, wire
    and delay-line RAM of P, and the output FIFO. Returns (lines, latency in cycles)."""
    n = c.n_joints
    Wo = c.Wo
    ins, outp = ports(c)
    L = module_header(top, banner, stream_ports(ins, outp))
    L.append(f"    // robot '{c.robot.name}', {n} joints; {nst} free-running register stages, then the output FIFO")
    data_w = 12 * Wo + 1 + n
    out_cat = "{" + "m_oor_mask, m_oor, " + ", ".join(reversed([nm for nm, _ in outp[:12]])) + "}"
    fifo, latency = credit_fifo(data_w, nst, f"v[{nst - 1}]", "last_data", out_cat)
    L += fifo
    L += valid_chain(nst, "acc", en=None)
    L += P.decls()
    L += P.body
    L += P.ram_instances(ram_mod)
    L += P.always(enabled=False)
    last = "{" + f"{oor_out}, |{oor_out}, " + ", ".join(reversed(outs)) + "}"
    L.append(f"    wire [{data_w - 1}:0] last_data = {last};")
    L += end_module()
    return L, latency
