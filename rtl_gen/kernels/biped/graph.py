"""Biped leg IK (both legs) as one dataflow graph (hdl/modulo.py), built at any initiation
interval: the arithmetic of arith.py operation by operation, bit-exact with
hls/kernels/kh_biped_ik.c (docs/biped.md derives it).

Per leg, in the order of the pipelined kernel (verilog.py), each operation one register stage:
  smul, umul  the exact products x^2, z^2 (signed); l1^2, l2^2, l1 l2, 4 l1^2 q, D = u v
           (unsigned): a shared multiplier takes the widest operands, registered, and an
           operation keeps the low bits it needs
  front    the front-view vector (|y|, -z sgn y), (-z, x), the singular and zero-length flags
  sums     q, and the sums c5, c6, u, v are made of
  reach    c5, c6, u, v, 4 l1^2, the reach test's signs, the vectors' magnitudes
  lengths  bit lengths; unreachable, degenerate
  expo     the normalisation exponents, as offsets from their smallest value
  scale    the radicand D 4^e, c5 and c6 scaled by 2^e, the integer vectors scaled (one kind
           each; their exponents are parameters)
  sq0, sq, sqr  the square roots: one restoring step per operation (the same step for every
           bit: the radicand shifts up two bits each time), then the rounding
  CORDIC   the vectorings (kernels/cordic/graph.py): (|y|, -z sgn y), (-z, x), (s5, c5), (c6, s6)
  final    theta1, theta2 = pi - theta1, theta5 = a5 - ax, theta6, theta7 = pi - theta5 - theta6
The two legs' operations share the units: at II 1 the graph is the pipeline (one unit per
operation), at II 2 each unit serves both legs, and further up one unit serves several steps.
"""
from __future__ import annotations

from ...hdl.modulo import Graph, Kind, Node, Unit, Val
from ...hdl.mul import MULT18_W, block_product, inferred_mult18
from ...hdl.module import priority_function
from ...hdl.signal import clog2, sext, zext
from ..cordic import graph as cordic_graph
from .arith import Biped
from .verilog import _Widths, top_inputs, top_outputs


def _fn(U: Unit, name: str, W: int, of_bits=None) -> str:
    U.once(name, priority_function(name, W, of_bits))
    return name


def _kinds(b: Biped) -> dict:
    w = _Widths(b)
    WI, WL, Wn = b.WI, b.WL, b.Wn
    XW = w.CW + 1
    KW6, KWV = clog2(w.AW6 + 1), clog2(w.VW + 1)
    h5max = (w.M5W + 1) // 2
    K = {}

    def mul(U: Unit, sg: bool) -> None:
        a, b = U.arg(0), U.arg(1)
        if U.ii > 1:
            # a shared multiplier takes its operands through multiplexers: registered first, so
            # that the block's delay is not added to theirs (78 MHz on ECP5 without)
            a = U.inner("ra", U.in_width(0), a, sg)
            b = U.inner("rb", U.in_width(1), b, sg)
        wa, wb = U.in_width(0), U.in_width(1)
        p = U.t("p")
        if max(wa, wb) <= MULT18_W:
            # the product in one block's own output register on ECP5 (block_product): from
            # there to the fabric register it was the II 1 core's critical path (136.6 MHz)
            for x in block_product(p, a, wa, b, wb, sg):
                U.wire(x)
            U.wire(f"    assign {U.net(0)} = {p}[{U.out_width(0) - 1}:0];")
            return
        U.wire(f"    wire {'signed ' if sg else ''}[{wa + wb - 1}:0] {p} = {a} * {b};")
        U.reg(0, f"{p}[{U.out_width(0) - 1}:0]")
    lat = lambda ii: 1 if ii == 1 else 2  # noqa: E731
    # the signed squares x^2, z^2; the unsigned products of lengths (at most 18 x 18 bits for
    # ik8: one MULT18 each)
    K["smul"] = Kind("smul", lat, (True, True), (False,), lambda U: mul(U, True),
                     mult18=lambda ws: inferred_mult18(*ws))
    K["umul"] = Kind("umul", lat, (False, False), (False,), lambda U: mul(U, False),
                     mult18=lambda ws: inferred_mult18(*ws))

    def front(U: Unit) -> None:
        x, y, z, l1, l2 = (U.arg(i) for i in range(5))
        t = U.t
        for n, a in (("xe", x), ("ye", y), ("ze", z)):
            U.wire(f"    wire signed [{w.VW - 1}:0] {t(n)} = {sext(a, WI, w.VW)};")
        ye, ze, xe = t("ye"), t("ze"), t("xe")
        U.reg(0, f"({y} == {WI}'d0) && ({z} == {WI}'d0)")
        U.reg(1, f"({l1} == {WL}'d0) || ({l2} == {WL}'d0)")
        U.reg(2, f"{ye}[{w.VW - 1}] ? -{ye} : {ye}")      # |y|
        U.reg(3, f"{ye}[{w.VW - 1}] ? {ze} : -{ze}")      # -z sgn y
        U.reg(4, f"-{ze}")
        U.reg(5, xe)
    K["front"] = Kind("front", 1, (True, True, True, False, False), (False, False, True, True, True, True), front)

    def sums(U: Unit) -> None:
        x2, z2, L1, L2, P12 = (U.arg(i) for i in range(5))
        t = U.t
        # c5 = q + (L1 - L2), c6 = q - (L1 + L2), u = (L1 + L2 + A6) - q, v = q - (L1 + L2 - A6):
        # the next stage forms each with one adder
        U.wire(f"    wire [{XW - 1}:0] {t('ls')} = {zext(L1, w.LL, XW)} + {zext(L2, w.LL, XW)};")
        U.wire(f"    wire [{XW - 1}:0] {t('a6')} = {{{zext(P12, w.LL, XW - 1)}, 1'b0}};")
        U.reg(0, f"{zext(x2, w.SQ, w.Q)} + {zext(z2, w.SQ, w.Q)}")
        U.reg(1, f"{zext(L1, w.LL, XW)} - {zext(L2, w.LL, XW)}")
        U.reg(2, t("ls"))
        U.reg(3, f"{t('ls')} + {t('a6')}")
        U.reg(4, f"{t('ls')} - {t('a6')}")
        U.reg(5, f"{{{P12}, 1'b0}}")
    K["sums"] = Kind("sums", 1, (False,) * 5, (False, True, True, True, True, False), sums)

    def reach(U: Unit) -> None:
        q, ld, ls, sp, sm, L1 = (U.arg(i) for i in range(6))
        t = U.t
        U.wire(f"    wire signed [{XW - 1}:0] {t('qx')} = {zext(q, w.Q, XW)};")
        qx = t("qx")
        for n, e in (("c5", f"{qx} + {ld}"), ("c6", f"{qx} - {ls}"), ("u", f"{sp} - {qx}"), ("v", f"{qx} - {sm}")):
            U.wire(f"    wire signed [{XW - 1}:0] {t(n)} = {e};")
        U.reg(0, f"{t('c5')}[{w.CW - 1}:0]")
        U.reg(1, f"{t('c6')}[{w.CW - 1}:0]")
        U.reg(2, f"{t('u')}[{w.UW - 1}:0]")
        U.reg(3, f"{t('v')}[{w.UW - 1}:0]")
        U.reg(4, f"{{{L1}, 2'b00}}")
        U.reg(5, f"{q} == {w.Q}'d0")
        # c6 > A6 <=> u < 0 and -c6 > A6 <=> v < 0 (one bit wider than c6: neither wraps)
        U.reg(6, f"{t('u')}[{XW - 1}]")
        U.reg(7, f"{t('v')}[{XW - 1}]")
        for j, i in enumerate(range(6, 10)):
            a = U.arg(i)
            U.reg(8 + j, f"{a}[{w.VW - 1}] ? -{a} : {a}")
    K["reach"] = Kind("reach", 1, (False, True, True, True, True, False, True, True, True, True),
                      (True, True, False, False, False, False, False, False, False, False, False, False), reach)

    def lengths(U: Unit) -> None:
        A6, mva, mvb, mxa, mxb, qz, un, vn, lz = (U.arg(i) for i in range(9))
        t = U.t
        bv = _fn(U, "bitlen_v", w.VW)
        for n, a in (("kva", mva), ("kvb", mvb), ("kxa", mxa), ("kxb", mxb)):
            U.wire(f"    wire [{KWV - 1}:0] {t(n)} = {bv}({a});")
        U.reg(0, f"{_fn(U, 'bitlen_a6', w.AW6)}({A6})")
        U.reg(1, f"{t('kva')} > {t('kvb')} ? {t('kva')} : {t('kvb')}")
        U.reg(2, f"{t('kxa')} > {t('kxb')} ? {t('kxa')} : {t('kxb')}")
        U.wire(f"    wire {t('unr')} = {qz} || {un} || {vn};")
        U.reg(3, t("unr"))
        U.reg(4, f"!{t('unr')} && {lz}")
    K["lengths"] = Kind("lengths", 1, (False,) * 9, (False,) * 5, lengths)

    omax = {"5": h5max, "6": w.AW6, "1": w.VW, "x": w.VW}
    OW = {k: clog2(v + 1) for k, v in omax.items()}
    emin = {"5": Wn - h5max, "6": Wn - w.AW6, "1": Wn - w.VW, "x": Wn - w.VW}

    def expo(U: Unit) -> None:
        M5, b6, b1, bx = (U.arg(i) for i in range(4))
        t = U.t
        U.reg(0, f"{_fn(U, 'o5_of_m5', w.M5W, lambda bb: h5max - (bb + 1) // 2)}({M5})")
        for j, (k, bits, bw) in enumerate((("6", b6, KW6), ("1", b1, KWV), ("x", bx, KWV))):
            ow = OW[k]
            m = max(ow, bw)
            U.wire(f"    wire [{m}:0] {t('o' + k)} = {m + 1}'d{omax[k]} - {zext(bits, bw, m + 1)};")
            U.reg(1 + j, f"{t('o' + k)}[{ow - 1}:0]")
    K["expo"] = Kind("expo", 1, (False,) * 4, (False,) * 4, expo)

    def rad(U: Unit) -> None:
        D, o = U.arg(0), U.arg(1)

        def one(p: dict, tag: str) -> str:
            em, om = p["em"], p["om"]
            TW = w.DW + 2 * om + max(0, 2 * em) + 1
            if em > 0:
                U.wire(f"    wire [{TW - 1}:0] {tag}_t = {{{zext(D, w.DW, TW - 2 * em)}, {2 * em}'d0}} << {{{o}, 1'b0}};")
            else:
                U.wire(f"    wire [{TW - 1}:0] {tag}_t = {zext(D, w.DW, TW)} << {{{o}, 1'b0}};")
            lo = max(0, -2 * em)
            return f"{tag}_t[{w.R - 1 + lo}:{lo}]"
        U.reg(0, U.by_params("rs", w.R, one))
    K["rad"] = Kind("rad", 1, (False, False), (False,), rad)

    def cscale(U: Unit) -> None:
        c, o = U.arg(0), U.arg(1)

        def one(p: dict, tag: str) -> str:
            em, om = p["em"], p["om"]
            CT = w.CW + om + max(0, em) + 1
            U.wire(f"    wire signed [{CT - 1}:0] {tag}_t = {sext(c, w.CW, CT)} <<< {max(em, 0)};")
            U.wire(f"    wire signed [{CT - 1}:0] {tag}_u = {tag}_t <<< {o};")
            lo = max(0, -em)
            return f"{tag}_u[{w.CV - 1 + lo}:{lo}]"
        U.reg(0, U.by_params("cs", w.CV, one, signed=True))
    K["cscale"] = Kind("cscale", 1, (True, False), (True,), cscale)

    def vscale(U: Unit) -> None:
        v, o = U.arg(0), U.arg(1)
        x = U.by_slot("vx", w.CV, lambda p: f"{sext(v, w.VW, w.CV)} <<< {p['em']}", signed=True)
        U.reg(0, f"{x} <<< {o}")
    K["vscale"] = Kind("vscale", 1, (True, False), (True,), vscale)

    H, RW = w.R // 2, w.R // 2 + 2

    def sq0(U: Unit) -> None:
        n = U.arg(0)
        t = U.t
        U.wire(f"    wire [{RW - 1}:0] {t('rem')} = {{{RW - 2}'d0, {n}[{w.R - 1}:{w.R - 2}]}};")
        U.wire(f"    wire {t('ge')} = {t('rem')} >= {RW}'d1;")
        U.reg(0, f"{t('ge')} ? {t('rem')} - {RW}'d1 : {t('rem')}")
        U.reg(1, t("ge"))
        U.reg(2, f"{{{n}[{w.R - 3}:0], 2'b00}}")
    K["sq0"] = Kind("sq0", 1, (False,), (False, False, False), sq0)

    def sq(U: Unit) -> None:
        rem, root, n = U.arg(0), U.arg(1), U.arg(2)
        t = U.t
        U.wire(f"    wire [{RW - 1}:0] {t('rem')} = {{{rem}[{RW - 3}:0], {n}[{w.R - 1}:{w.R - 2}]}};")
        U.wire(f"    wire [{RW - 1}:0] {t('trial')} = {{{zext(root, U.in_width(1), RW - 2)}, 2'b01}};")
        U.wire(f"    wire {t('ge')} = {t('rem')} >= {t('trial')};")
        U.reg(0, f"{t('ge')} ? {t('rem')} - {t('trial')} : {t('rem')}")
        U.reg(1, f"{{{root}, {t('ge')}}}")
        U.reg(2, f"{{{n}[{w.R - 3}:0], 2'b00}}")
    K["sq"] = Kind("sq", 1, (False, False, False), (False, False, False), sq)

    def sqr(U: Unit) -> None:
        rem, root = U.arg(0), U.arg(1)
        # round to nearest: up when n > s^2 + s, i.e. remainder > root
        U.wire(f"    wire {U.t('up')} = {rem} > {zext(root, H, RW)};")
        U.reg(0, f"{{1'b0, {root}}} + {zext(U.t('up'), 1, H + 1)}")
    K["sqr"] = Kind("sqr", 1, (False, False), (False,), sqr)

    def final(U: Unit) -> None:
        a1, ax, a5, a6, fs, fu, fd = (U.arg(i) for i in range(7))
        t = U.t
        for n, a in (("fa1", a1), ("fax", ax), ("fa5", a5), ("fa6", a6)):
            U.wire(f"    wire signed [{w.AO - 1}:0] {t(n)} = {sext(a, w.AC, w.AO)};")
        U.wire(f"    wire signed [{w.AO - 1}:0] {t('th5')} = {t('fa5')} - {t('fax')};")
        U.wire(f"    wire {t('ok')} = !{fu} && !{fd};")
        z, PI = f"{w.AO}'sd0", f"{w.AO}'sd{b.pi_q}"
        U.reg(0, f"{fs} ? {z} : {t('fa1')}")
        U.reg(1, f"{fs} ? {z} : {PI} - {t('fa1')}")
        U.reg(2, f"{t('ok')} ? {t('th5')} : {z}")
        U.reg(3, f"{t('ok')} ? {t('fa6')} : {z}")
        # pi - th5 - th6 as (pi - a5) + (ax - a6): two carry chains in a row instead of three
        U.wire(f"    wire signed [{w.AO - 1}:0] {t('t5')} = {PI} - {t('fa5')};")
        U.wire(f"    wire signed [{w.AO - 1}:0] {t('t6')} = {t('fax')} - {t('fa6')};")
        U.reg(4, f"{t('ok')} ? {t('t5')} + {t('t6')} : {z}")
        U.reg(5, f"{{{fd}, {fu}, {fs}, 1'b0}}")
    K["final"] = Kind("final", 1, (True, True, True, True, False, False, False), (True,) * 5 + (False,), final)
    return K, omax, emin


def graph(b: Biped, ii: int | None = None) -> Graph:
    """The kernel's graph, as built at II ii (None: the form that resource budgets count). At
    II 1 every operation has a unit of its own and the vectorings' angle chains are placed
    apart from their x/y chains: their angle updates take kept copies of the direction bits
    (cordic/graph.py subgraph, z_copy). Shared (II > 1), a unit holds both, and a copy per
    iteration would only add flip-flops."""
    w = _Widths(b)
    WI, WL, H = b.WI, b.WL, w.R // 2
    kinds, omax, emin = _kinds(b)
    z_copy = ii == 1 and cordic_graph.z_copy_supported(b.cv_angle)
    cv = cordic_graph.kinds(b.cv_angle, z_copy)
    assert not set(cv) & set(kinds)
    kinds.update(cv)
    inputs = [Val(n[2:], wd, n[2] in "xyz") for n, wd in top_inputs(b)]
    nodes = []
    res = {}
    for s in "rl":
        T = lambda n: f"{s}_{n}"  # noqa: E731
        V = lambda n, wd, sg=False: Val(T(n), wd, sg)  # noqa: E731
        x, y, z, l1, l2 = (f"{n}{s}" for n in ("x", "y", "z", "l1", "l2"))

        def mul(name, a, bb, wd, kind="umul"):
            nodes.append(Node(T(f"m_{name}"), kind, (a, bb), (V(name, wd),)))
        mul("x2", x, x, w.SQ, "smul")
        mul("z2", z, z, w.SQ, "smul")
        mul("L1", l1, l1, w.LL)
        mul("L2", l2, l2, w.LL)
        mul("P12", l1, l2, w.LL)
        nodes.append(Node(T("front"), "front", (x, y, z, l1, l2),
                          (V("fsing", 1), V("lz", 1), V("va", w.VW, True), V("vb", w.VW, True),
                           V("xa", w.VW, True), V("xb", w.VW, True))))
        XW = w.CW + 1
        nodes.append(Node(T("sums"), "sums", (T("x2"), T("z2"), T("L1"), T("L2"), T("P12")),
                          (V("q", w.Q), V("ld", XW, True), V("ls", XW, True), V("sp", XW, True),
                           V("sm", XW, True), V("A6", w.AW6))))
        nodes.append(Node(T("reach"), "reach", (T("q"), T("ld"), T("ls"), T("sp"), T("sm"), T("L1"),
                                                T("va"), T("vb"), T("xa"), T("xb")),
                          (V("c5", w.CW, True), V("c6", w.CW, True), V("u", w.UW), V("v", w.UW),
                           V("L14", w.LL + 2), V("qz", 1), V("uneg", 1), V("vneg", 1),
                           V("mva", w.VW), V("mvb", w.VW), V("mxa", w.VW), V("mxb", w.VW))))
        KW6, KWV = clog2(w.AW6 + 1), clog2(w.VW + 1)
        mul("M5", T("L14"), T("q"), w.M5W)
        mul("D", T("u"), T("v"), w.DW)
        nodes.append(Node(T("lengths"), "lengths", (T("A6"), T("mva"), T("mvb"), T("mxa"), T("mxb"), T("qz"),
                                                    T("uneg"), T("vneg"), T("lz")),
                          (V("b6", KW6), V("b1", KWV), V("bx", KWV), V("unreach", 1), V("degen", 1))))
        OW = {k: clog2(v + 1) for k, v in omax.items()}
        nodes.append(Node(T("expo"), "expo", (T("M5"), T("b6"), T("b1"), T("bx")),
                          tuple(V(f"o{k}", OW[k]) for k in ("5", "6", "1", "x"))))
        for k in ("5", "6"):
            nodes.append(Node(T(f"rad{k}"), "rad", (T("D"), T(f"o{k}")), (V(f"rad{k}", w.R),),
                              {"em": emin[k], "om": omax[k]}))
            nodes.append(Node(T(f"cs{k}"), "cscale", (T(f"c{k}"), T(f"o{k}")), (V(f"c{k}s", w.CV, True),),
                              {"em": emin[k], "om": omax[k]}))
        for n, k in (("va", "1"), ("vb", "1"), ("xa", "x"), ("xb", "x")):
            nodes.append(Node(T(f"sc_{n}"), "vscale", (T(n), T(f"o{k}")), (V(f"{n}s", w.CV, True),),
                              {"em": emin[k]}))
        roots = {}
        for k in ("5", "6"):
            n0 = T(f"rad{k}")
            nodes.append(Node(T(f"sq{k}_0"), "sq0", (n0,), (V(f"sq{k}r0", H + 2), V(f"sq{k}q0", 1), V(f"sq{k}n0", w.R))))
            for i in range(1, H):
                last = i == H - 1
                nodes.append(Node(T(f"sq{k}_{i}"), "sq", (T(f"sq{k}r{i - 1}"), T(f"sq{k}q{i - 1}"), T(f"sq{k}n{i - 1}")),
                                  (V(f"sq{k}r{i}", H + 2), V(f"sq{k}q{i}", i + 1),
                                   None if last else V(f"sq{k}n{i}", w.R))))
            nodes.append(Node(T(f"sq{k}_r"), "sqr", (T(f"sq{k}r{H - 1}"), T(f"sq{k}q{H - 1}")), (V(f"s{k}", H + 1),)))
            roots[k] = T(f"s{k}")
        for tag, ins in (("c1", (T("vas"), T("vbs"))), ("cx", (T("xas"), T("xbs"))),
                         ("c5", (roots["5"], T("c5s"))), ("c6", (T("c6s"), roots["6"]))):
            cn, (_, ang) = cordic_graph.subgraph(b.cv_angle, T(tag + "_"), ins, z_copy)
            nodes += cn
            res[(s, tag)] = ang
        nodes.append(Node(T("final"), "final", (res[(s, "c1")], res[(s, "cx")], res[(s, "c5")], res[(s, "c6")],
                                                T("fsing"), T("unreach"), T("degen")),
                          tuple(V(n, w.AO, True) for n in ("f0", "f1", "s0", "s1", "s2")) + (V("flags", 4),)))
    # theta1..10: r front (1, 2), l front (3, 4), r side (5, 6, 7), l side (8, 9, 10)
    order = ["r_f0", "r_f1", "l_f0", "l_f1", "r_s0", "r_s1", "r_s2", "l_s0", "l_s1", "l_s2", "r_flags", "l_flags"]
    outs = [n[2:] for n, _ in top_outputs(b)]
    return Graph(inputs, nodes, list(zip(outs, order)), kinds, f"biped IK {b.name}")
