"""DH forward kinematics on CORDIC as a dataflow graph (hdl/modulo.py), built at any initiation
interval: the program of arith.py operation by operation, bit-exact with hls/kernels/kh_dh_fk.c.

Operations (each one register stage, as in the pipelined core, verilog_pipe.py):
  lim       the joints' limit checks: the out-of-range mask
  lany      its OR, a cycle later
  plen      a prismatic joint's length (q << LSH) + offset
  za, zred, zcmp, zpre   a joint angle: offset; n_red steps of 2 pi; the compares with +-pi/2;
            the pi pre-rotation (Z_0 and its flag)
  zit       one iteration of a joint angle: Z -= sigma atan_j, and the next sigma
  vit0, vit one iteration of one vector's pair (u, v): u -= sigma (v >> j), v += sigma (u >> j);
            the first also applies the pre-rotation (ones' complement when its flag is set)
  gadd      one adder of a component's CSD gain tree: (a >>> sa) +/- (b >>> sb)
  tr        a translation: a position component plus a constant or a prismatic length
  out, outc the output rounding (half to even), zero when a joint was out of range
A constant rotation's sigmas and pre-rotation are constants, read as literals; a component known
to be constant (the folded start vectors, zeros) is a constant of the graph, and an operation on
constants alone is done here, exactly. Quarter turns are wiring (reads of "~x"). The add/subtract
of the iterations is the pipelined core's module (hdl/addsub.py), so that both map to carry
logic the same way.
"""
from __future__ import annotations

from fractions import Fraction

from ...hdl.addsub import addsub_module_name
from ...hdl.modulo import Graph, Kind, Node, Unit, Val, copy_kind
from ...hdl.signal import floor_shift, lit, rne, round_shift, sext
from .arith import DhCore, OP_ADD_CONST, OP_ROT_JOINT, OP_ROT_QUARTER, program_steps, quarter_turn
from .verilog_pipe import ports


def _asm(U: Unit, module: str, a: str, b: str, sub: str, w: int, tag: str) -> str:
    r = U.t(tag)
    U.wire(f"    wire signed [{w - 1}:0] {r};")
    U.wire(f"    {module} #(.W({w})) {r}_i (.a({a}), .b({b}), .sub({sub}), .y({r}));")
    return r


def _kinds(c: DhCore, tag: str) -> dict:
    IW, ZW, Wi, n = c.IW, c.ZW, c.Wi, c.n_joints
    asm = addsub_module_name(tag)
    K = {}

    def lim(U: Unit) -> None:
        bits = []
        for j, jt in enumerate(c.joints):
            q = U.arg(j)
            bits.append(f"({q} < {lit(Wi, jt['lo'], signed=True)}) | ({q} > {lit(Wi, jt['hi'], signed=True)})")
        U.reg(0, "{" + ", ".join(reversed(bits)) + "}")
    # shared (II > 1), the comparisons take the joint values a cycle ahead, into registers of
    # their own: straight from the input, the PUMA 560 d32 graph at II 2 placed at 134.39 MHz,
    # its longest path an input register 47 columns away through the comparisons (2.93 ns of
    # logic, 4.51 of routing)
    K["lim"] = Kind("lim", 1, (True,) * n, (False,), lim, ahead=tuple(range(n)))

    def lany(U: Unit) -> None:
        # the OR of the registered mask, a cycle after the comparisons: with both in one cycle
        # the graph at II 1 placed at 134.5 MHz, its longest path the comparisons and this OR
        U.reg(0, f"|{U.arg(0)}")
    K["lany"] = Kind("lany", 1, (False,), (False,), lany)

    def plen(U: Unit) -> None:
        q = U.t("q")
        U.wire(f"    wire signed [{IW - 1}:0] {q} = {sext(U.arg(0), Wi, IW)};")
        sh = f"({q} <<< {c.LSH})" if c.LSH >= 0 else f"({q} >>> {-c.LSH})"
        off = U.by_slot("off", IW, lambda p: lit(IW, p["offset"], signed=True), signed=True)
        U.reg(0, f"{sh} + {off}")
    K["plen"] = Kind("plen", 1, (True,), (True,), plen)

    def za(U: Unit) -> None:
        ze = U.t("ze")
        U.wire(f"    wire signed [{ZW - 1}:0] {ze} = {sext(U.arg(0), Wi, ZW)};")
        off = U.by_slot("off", ZW, lambda p: lit(ZW, p["offset"], signed=True), signed=True)
        U.reg(0, f"({ze} <<< {c.AG}) + {off}")
    # the few units whose data operands stay multiplexed at II 2 take them a cycle ahead too:
    # once the direction bits were registered, zpre's angle multiplexer into its two adders and
    # select was the sanchez5 d32 graph's critical path (144.68 MHz). (vit0's data operands so
    # gave the binder 25% more multiplexer bits at II 3: not done)
    K["za"] = Kind("za", 1, (True,), (True,), za, ahead=(0,))

    def zred(U: Unit) -> None:
        z = U.arg(0)
        pi, tpi = lit(ZW, c.pi_z, signed=True), lit(ZW, c.two_pi_z, signed=True)
        U.reg(0, f"({z} > {pi}) ? {z} - {tpi} : (({z} < {lit(ZW, -c.pi_z, signed=True)}) ? {z} + {tpi} : {z})")
    K["zred"] = Kind("zred", 1, (True,), (True,), zred)

    def zcmp(U: Unit) -> None:
        z = U.arg(0)
        # the compares registered before they select (their carry chains and the select's
        # fan-out were a placed pipeline's critical path)
        U.reg(0, f"{z} > {lit(ZW, c.pi_half_z, signed=True)}")
        U.reg(1, f"{z} < {lit(ZW, -c.pi_half_z, signed=True)}")
    K["zcmp"] = Kind("zcmp", 1, (True,), (False, False), zcmp)

    def zpre(U: Unit) -> None:
        z, hi, lo = U.arg(0), U.arg(1), U.arg(2)
        pi = lit(ZW, c.pi_z, signed=True)
        zk = U.t("zk")
        U.wire(f"    wire signed [{ZW - 1}:0] {zk} = {hi} ? {z} - {pi} : ({lo} ? {z} + {pi} : {z});")
        U.reg(0, f"{hi} | {lo}")
        U.reg(1, zk)
        U.reg(2, f"!{zk}[{ZW - 1}]")   # sigma_0 = (Z_0 >= 0)
    K["zpre"] = Kind("zpre", 1, (True, False, False), (False, True, False), zpre, ahead=(0, 1, 2))

    def zit(U: Unit) -> None:
        z, sg = U.arg(0), U.arg(1)
        w = U.in_width(0)
        at = U.by_slot("at", w, lambda p: lit(w, p["atan"], signed=True), signed=True)
        zn = _asm(U, asm, z, at, sg, w, "zn")
        if U.used(0):
            U.reg(0, zn if U.out_width(0) == w else f"{zn}[{U.out_width(0) - 1}:0]")
        U.reg(1, f"!{zn}[{w - 1}]")
    K["zit"] = Kind("zit", 1, (True, False), (True, False), zit)

    def vit(U: Unit, first: bool) -> None:
        u, v, sg = U.arg(0), U.arg(1), U.arg(2)
        if first:
            pre = U.arg(3)
            uu, vv = U.t("pu"), U.t("pv")
            U.wire(f"    wire signed [{IW - 1}:0] {uu} = {u} ^ {{{IW}{{{pre}}}}};")
            U.wire(f"    wire signed [{IW - 1}:0] {vv} = {v} ^ {{{IW}{{{pre}}}}};")
            u, v = uu, vv
            us, vs = u, v
        else:
            us = U.by_slot("us", IW, lambda p: f"{u} >>> {p['j']}", signed=True)
            vs = U.by_slot("vs", IW, lambda p: f"{v} >>> {p['j']}", signed=True)
        # read ahead, the direction bit's complement has a register of its own: each of the two
        # adders' controls then comes from a register with half the loads, placed beside them
        e = U.early(2)
        ns = U.inner("n2", 1, f"!{e}") if e else U.t("ns")
        if not e:
            U.wire(f"    wire {ns} = !{sg};")
        U.reg(0, _asm(U, asm, u, vs, sg, IW, "nu"))
        U.reg(1, _asm(U, asm, v, us, ns, IW, "nv"))
    # a copy of a joint angle's direction bit (or pre-rotation flag) for one turned vector: the
    # bit drives the add/subtract controls of both adders of every vector the joint turns, and
    # from one register across the die that was the d32 graph's critical path (sanchez5 at II 2,
    # 112.61 MHz: 3.91 ns of routing from the flag's register); a register per reader sits beside it,
    # in a block synthesis keeps (Yosys merges equal flip-flops back into one)
    K["sgc"] = copy_kind("sgc")
    # shared, an iteration takes its direction bit (and vit0 its pre-rotation flag) a cycle
    # ahead, into a register beside its adders: multiplexed in the cycle of use, the bit was the
    # d32 graph's critical path once its copies were local (sanchez5 at II 2, 113.86 MHz: 6.43 ns
    # of routing through the multiplexer to the 34-bit adder's subtract control)
    K["vit0"] = Kind("vit0", 1, (True, True, False, False), (True, True), lambda U: vit(U, True), ahead=(2, 3))
    K["vit"] = Kind("vit", 1, (True, True, False), (True, True), lambda U: vit(U, False), ahead=(2,))

    def gadd(U: Unit) -> None:
        ops = []
        for i, key in ((0, "sa"), (1, "sb")):
            a = U.arg(i)
            ops.append(U.by_slot(f"s{i}", IW, lambda p: a if p[key] == 0 else f"{a} >>> {p[key]}", signed=True))
        subs = {o.params["sub"] for o in U.ops}
        if len(subs) == 1:
            U.reg(0, f"{ops[0]} {'-' if subs.pop() else '+'} {ops[1]}")
        else:
            U.reg(0, _asm(U, asm, ops[0], ops[1], U.by_slot("gs", 1, lambda p: f"1'b{p['sub']}"), IW, "g"))
    K["gadd"] = Kind("gadd", 1, (True, True), (True,), gadd)

    def tr(U: Unit) -> None:
        U.reg(0, f"{U.arg(0)} + {U.arg(1)}")
    K["tr"] = Kind("tr", 1, (True, True), (True,), tr, ahead=(0, 1))

    def out(U: Unit) -> None:
        rn = U.t("rn")
        round_shift(U.lines, U.arg(0), IW, c.OS, c.Wo, f"{rn}_o", rn)
        U.reg(0, f"{U.arg(1)} ? {lit(c.Wo, 0, signed=True)} : {rn}_o")
    K["out"] = Kind("out", 1, (True, False), (True,), out)

    def outc(U: Unit) -> None:
        r = U.by_slot("r", c.Wo, lambda p: lit(c.Wo, p["r"], signed=True), signed=True)
        U.reg(0, f"{U.arg(0)} ? {lit(c.Wo, 0, signed=True)} : {r}")
    K["outc"] = Kind("outc", 1, (False,), (True,), outc)
    return K


class _Comp:
    """A component of a vector: a constant, or a graph value read as is or inverted (~)."""
    __slots__ = ("const", "name")

    def __init__(self, const: int | None = None, name: str | None = None):
        self.const, self.name = const, name

    def is_const(self) -> bool:
        return self.const is not None

    def inv(self) -> "_Comp":
        if self.is_const():
            return _Comp(const=-self.const - 1)
        return _Comp(name=self.name[1:] if self.name.startswith("~") else "~" + self.name)


def graph(c: DhCore, tag: str) -> Graph:
    IW, ZW, N, n = c.IW, c.ZW, c.N, c.n_joints
    kinds = _kinds(c, tag)
    ins, outs = ports(c)
    inputs = [Val(nm[2:], w, True) for nm, w in ins]
    q = [v.name for v in inputs]
    nodes: list = []
    consts: dict = {"one": (Val("one", 1), 1), "zero": (Val("zero", 1), 0)}
    cnt = [0]

    def const(v: int) -> str:
        name = f"k{v}" if v >= 0 else f"km{-v}"
        consts.setdefault(name, (Val(name, IW, True), v))
        return name

    def read(x: _Comp) -> str:
        return const(x.const) if x.is_const() else x.name

    def node(kind: str, reads, outs_, params=None, base: str = "") -> list[str]:
        cnt[0] += 1
        nm = f"{base or kind}{cnt[0]}"
        vals = tuple(Val(f"{nm}_{o}", w, sg) for o, w, sg in outs_)
        nodes.append(Node(nm, kind, tuple(reads), vals, params or {}))
        return [v.name for v in vals]

    mask, = node("lim", q, (("m", n, False),))
    anyoor, = node("lany", (mask,), (("a", 1, False),))
    dlen = {}
    for j, jt in enumerate(c.joints):
        if jt["prismatic"]:
            dlen[j] = node("plen", (q[j],), (("d", IW, True),), {"offset": jt["offset"]})[0]
    state = [[_Comp(const=v) for v in vec] for vec in c.init]
    for k, group, op, u, v in program_steps(list(c.ops)):
        if group is not None:
            pos = state[0]
            for o in group:
                cur = pos[o.axis]
                if o.kind == OP_ADD_CONST and cur.is_const():
                    pos[o.axis] = _Comp(const=cur.const + o.value)
                    continue
                rhs = const(o.value) if o.kind == OP_ADD_CONST else dlen[o.joint]
                pos[o.axis] = _Comp(name=node("tr", (read(cur), rhs), (("p", IW, True),))[0])
            continue
        if op.kind == OP_ROT_QUARTER:
            for vec in state:
                quarter_turn(vec, u, v, op.pre, lambda x: x.inv())
            continue
        turning = [i for i in range(4) if (op.live >> i) & 1]
        if op.kind == OP_ROT_JOINT:
            jt = c.joints[op.joint]
            z = node("za", (q[op.joint],), (("z", ZW, True),), {"offset": jt["offset"]})[0]
            for _ in range(jt["n_red"]):
                z = node("zred", (z,), (("z", ZW, True),))[0]
            hi, lo = node("zcmp", (z,), (("hi", 1, False), ("lo", 1, False)))
            pre, z, sig = node("zpre", (z, hi, lo), (("pre", 1, False), ("z", ZW, True), ("s", 1, False)))
            sigs = [sig]
            zw = ZW
            for j in range(N - 1):
                nw = min(ZW, c.ZF - (j + 1) + 3)   # |Z_j| < 2^(1-j) rad for j >= 1
                z, s = node("zit", (z, sigs[-1]), (("z", nw, True), ("s", 1, False)), {"atan": c.atan[j]})
                sigs.append(s)
            sig_of = lambda j: (sigs[j], None)  # noqa: E731
            pre_read = pre
        else:
            sig_of = lambda j: ("one" if (op.sigma >> j) & 1 else "zero", bool((op.sigma >> j) & 1))  # noqa: E731
            pre_read = "zero"
        cur = {i: [state[i][u], state[i][v]] for i in turning}

        def mine(x: str) -> str:
            """A joint's control bit as one turned vector reads it: its own copy."""
            return node("sgc", (x,), (("s", 1, False),))[0] if op.kind == OP_ROT_JOINT and len(turning) > 1 else x
        for j in range(N):
            sg0, known = sig_of(j)
            nxt = {}
            for i in turning:
                sg = sg0
                U, V = cur[i]
                if j == 0 and op.kind != OP_ROT_JOINT and op.pre:
                    U, V = U.inv(), V.inv()
                if U.is_const() and V.is_const() and known is not None:
                    us, vs = floor_shift(U.const, j), floor_shift(V.const, j)
                    nxt[i] = [_Comp(const=U.const - vs if known else U.const + vs),
                              _Comp(const=V.const + us if known else V.const - us)]
                    continue
                if j == 0:
                    nu, nv = node("vit0", (read(U), read(V), mine(sg), mine(pre_read)),
                                  (("u", IW, True), ("v", IW, True)))
                else:
                    nu, nv = node("vit", (read(U), read(V), mine(sg)), (("u", IW, True), ("v", IW, True)), {"j": j})
                nxt[i] = [_Comp(name=nu), _Comp(name=nv)]
            cur = nxt
        # gain: sign_k (X >> shift_k) summed in a tree, paired as the pipelined core pairs them
        for i in turning:
            for side, comp in enumerate((u, v)):
                X = cur[i][side]
                if X.is_const():
                    state[i][comp] = _Comp(const=sum(sg_ * floor_shift(X.const, sh) for sh, sg_ in c.csd))
                    continue
                lst = [((X.name, sh), s) for sh, s in c.csd]
                while len(lst) > 1:
                    pos = [x for x in lst if x[1] > 0]
                    neg = [x for x in lst if x[1] < 0]
                    out_ = []
                    while pos and neg:
                        (a, _), (b, _) = pos.pop(0), neg.pop(0)
                        g = node("gadd", (a[0], b[0]), (("g", IW, True),), {"sa": a[1], "sb": b[1], "sub": 1})[0]
                        out_.append(((g, 0), 1))
                    for grp, sgn in ((pos, 1), (neg, -1)):
                        while len(grp) >= 2:
                            (a, _), (b, _) = grp.pop(0), grp.pop(0)
                            g = node("gadd", (a[0], b[0]), (("g", IW, True),), {"sa": a[1], "sb": b[1], "sub": 0})[0]
                            out_.append(((g, 0), sgn))
                        if grp:
                            out_.append(grp.pop(0))
                    lst = out_
                (val, sh), sgn = lst[0]
                if sgn < 0 or sh:
                    raise ValueError("gain tree ends with a negative or shifted leaf")
                state[i][comp] = _Comp(name=val)
    res = []
    comps = [(0, a) for a in range(3)] + [(1 + i, kk) for kk in range(3) for i in range(3)]
    for i, kk in comps:
        val = state[i][kk]
        if val.is_const():
            res.append(node("outc", (anyoor,), (("o", c.Wo, True),), {"r": rne(Fraction(val.const, 1 << c.OS))})[0])
        else:
            res.append(node("out", (read(val), anyoor), (("o", c.Wo, True),))[0])
    names = [nm[2:] for nm, _ in outs]
    # each holding chain on phase copies of its own (hdl/modulo.py HOLD_COPY_STAGES): an output's
    # chain dragged its unit's copy across the die
    return Graph(inputs, nodes, list(zip(names, res + [anyoor, mask])), kinds, f"DH {c.robot.name} {c.name}",
                 consts, hold_copies=True)
