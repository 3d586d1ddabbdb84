"""Verilog-2005 for the floating-point sin/cos unit of one format: pipelined, II = 1, bit for bit
the arithmetic of hls/primitives/kh_fp_trig.c, whose contract (and every constant) is
rtl_gen/kernels/fp/trig.py's. The stages follow the model's steps:

  unpack | 2/pi products | 2/pi product | k | k C products | k C | X - k C, k C - X | |r| | leading zeros |
  normalize (q + 1 bits of |r|) | r at q bits | r^2 products | z | Horner, two stages a step,
  sin and cos side by side | r S products | r S, C normalized | below the normals | round |
  quadrant and specials

Products are split by rtl_gen/hdl/mul.py (18-bit pieces in MULT18s, narrow ones in LUTs), registered on
both sides.
"""
from __future__ import annotations

from ...hdl.module import clz_function, end_module, module_header
from ...hdl.signal import clog2, lit, rne_up
from ...hdl.mul import mul_pieces, mul_sum
from ...hdl.pipeline import Stages

from . import trig as fp_trig
from .units import FpFormat, round_pack, round_to_format, top

SW = 14  # signed exponent-like values: |x| exponents, r's exponent, result exponents


def _horner_sub(c: int, b: int, t: str) -> str:
    """c - t, t of b bits, at the width of c (acc_i <= c_i)."""
    ow = c.bit_length()
    return f"{lit(ow, c)} - {{{ow - b}'d0, {t}}}" if ow > b else f"{lit(ow, c)} - {t}"


def _unpack(f: FpFormat, P: Stages, x: str, SW: int) -> None:
    """In the first stage: x's biased exponent w1_be, fraction w1_fr, significand w1_sig (P bits,
    the hidden one from be != 0), its leading zeros w1_lz and the exponent of its last bit w1_ex
    (SW bits signed), for a unit of one operand."""
    E, M, N = f.e, f.m, f.n
    Pb, bias = M + 1, f.bias
    LZW = clog2(Pb + 1)
    W = P.wire
    W(f"wire [{E - 1}:0] w1_be = {x}[{N - 2}:{M}];")
    W(f"wire [{M - 1}:0] w1_fr = {x}[{M - 1}:0];")
    W(f"wire [{Pb - 1}:0] w1_sig = {{|w1_be, w1_fr}};")
    P.funcs += clz_function(f"clz{Pb}", Pb)
    W(f"wire [{LZW - 1}:0] w1_lz = clz{Pb}(w1_sig);")
    W(f"wire signed [{SW - 1}:0] w1_ex = (w1_be == {E}'d0 ? {lit(SW, 1, signed=True)} : $signed({{{SW - E}'d0, w1_be}})) - "
      f"{lit(SW, bias + M, signed=True)};")


def _below_amount(P: Stages, NW: int, rse: str, x: str = "", none: str = "") -> str:
    """In an open stage: wire P.w('rs' + x), the right shift 1 - e, given as the signed
    expression rse, clamped to 0 .. NW + 1, that takes an NW-bit significand of exponent e to
    the exponent 1; none, if given, is the test for no shift (e >= 1; else rse <= 0). Its name."""
    W = P.wire
    RW = clog2(NW + 2)
    W(f"wire signed [{SW - 1}:0] {P.w('rse' + x)} = {rse};")
    r = P.w("rse" + x)
    none = none or f"{r} <= {lit(SW, 0, signed=True)}"
    W(f"wire [{RW - 1}:0] {P.w('rs' + x)} = {none} ? {RW}'d0 : {r} > {lit(SW, NW + 1, signed=True)} ? "
      f"{RW}'d{NW + 1} : {r}[{RW - 1}:0];")
    return P.w("rs" + x)


def _below_normals(P: Stages, NW: int, n: str = "ns", e: str = "es", ahead: str = "") -> None:
    """In an open stage: the NW-bit significand n with exponent e of a result below the
    smallest normal shifted right by 1 - e (sticky into its last bit), e raised to 1. With
    ahead, the registered value of that name is the shift, set by _below_amount in the stage
    before (for the clock: the amount's subtraction and clamp, then the shift)."""
    W, S, v = P.wire, P.set, P.v
    es = v(e)
    x = "" if n == "ns" else n   # the wires of a second shift in the same stage
    if ahead:
        rs = v(ahead)
        P.drop(ahead)
    else:
        rs = _below_amount(P, NW, f"{lit(SW, 1, signed=True)} - {es}", x, f"{es} >= {lit(SW, 1, signed=True)}")
    W(f"wire [{2 * NW + 1}:0] {P.w('t' + x)} = {{{v(n)}, 1'b0, {NW + 1}'d0}} >> {rs};")
    t = P.w("t" + x)
    S(n, NW, f"{{{t}[{2 * NW + 1}:{NW + 3}], {t}[{NW + 2}] || (|{t}[{NW + 1}:0])}}")
    S(e, SW, f"{es} >= {lit(SW, 1, signed=True)} ? {es} : {lit(SW, 1, signed=True)}", signed=True)


def _round_window(f: FpFormat, P: Stages, val: str, width: int, e: str, tag: str, out: str) -> None:
    """In an open stage: the positive width-bit significand val (leading one at its top, or a
    subnormal's with e = 1) with exponent e rounded and packed into wire P.w(out); its kept bits,
    round bit and sticky are wires k<tag>, rb<tag>, sb<tag>."""
    Pb = f.m + 1
    P.wire(f"wire [{f.m}:0] {P.w('k' + tag)} = {val}[{width - 1}:{width - Pb}];")
    P.wire(f"wire {P.w('rb' + tag)} = {val}[{width - Pb - 1}];")
    P.wire(f"wire {P.w('sb' + tag)} = |{val}[{width - Pb - 2}:0];")
    round_pack(f, P, "1'b0", e, SW, P.w("k" + tag), P.w("rb" + tag), P.w("sb" + tag), P.w(out))


def _round_bits(f: FpFormat, P: Stages, val: str, width: int, tag: str) -> None:
    """In an open stage: registers k<tag> (the kept bits of the positive width-bit significand
    val, leading one at its top) and i<tag> (round up: round bit and sticky or odd), for a
    round_pack in the next stage; val's ride ends."""
    Pb = f.m + 1
    x = P.v(val)
    P.wire(f"wire {P.w('sb' + tag)} = |{x}[{width - Pb - 2}:0];")
    P.set("k" + tag, Pb, f"{x}[{width - 1}:{width - Pb}]")
    P.set("i" + tag, 1, rne_up(f"{x}[{width - Pb - 1}]", P.w('sb' + tag), f"{x}[{width - Pb}]"))
    P.drop(val)


def sincos_params(f: FpFormat) -> dict:
    k = fp_trig.constants()
    m = f.m
    q, fr = fp_trig.q_of(m), fp_trig.fr_of(m)
    ns, nc = k["sin_terms"][m - fp_trig.M_MIN], k["cos_terms"][m - fp_trig.M_MIN]
    kmax = int((1 << fp_trig.DOMAIN_LOG2) * 2 / fp_trig.PI) + 1
    return {"q": q, "fr": fr, "ns": ns, "nc": nc, "c2": k["two_over_pi"],
            "cfr": fp_trig.PI_FLOOR_PIO2 >> (fp_trig.FR - fr),
            "sin": [fp_trig.coef_at(c, q) for c in k["sin"][:ns]],
            "cos": [fp_trig.coef_at(c, q) for c in k["cos"][:nc]],
            "kw": kmax.bit_length()}


def emit_sincos_core(f: FpFormat, banner: str) -> tuple[str, int]:
    E, M, N = f.e, f.m, f.n
    Pb = M + 1
    bias = f.bias
    k = sincos_params(f)
    q, fr, KW = k["q"], k["fr"], k["kw"]
    K2, DL = fp_trig.K2, fp_trig.DOMAIN_LOG2
    if fr < q + 1:
        raise ValueError("the reduction keeps fewer bits than q + 1")
    XW = fr + DL + 1                   # X = |x| 2^fr < 2^(fr + DL)
    CW = fr + 1                        # C = floor(pi/2 2^fr) < 2^(fr + 1)
    KCW = CW + KW
    DW = max(XW, KCW) + 1
    LZW = clog2(Pb + 1)
    P = Stages({"x": ("i_x", N, False)})
    W, S, v = P.wire, P.set, P.v
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    one = f"{{1'b0, {lit(E, bias)}, {M}'d0}}"

    # 1: unpack, specials, the exponent of |x|, which path
    P.begin()
    x = v("x")
    _unpack(f, P, x, SW)
    # |x| >= 2^DL needs a normal x (a subnormal's leading one is below 2^(1 - bias) <= 1), whose
    # leading one is at be - bias: a test on be alone, beside the leading-zero count
    big = f"w1_be >= {lit(E, bias + DL)}" if bias + DL < (1 << E) - 1 else "1'b0"
    W(f"wire w1_nan = (&w1_be) || {big};  // NaN, infinity, or |x| >= 2^{DL}")
    zero = "w1_be == 0" if f.ftz else f"w1_be == {E}'d0 && w1_fr == {M}'d0"
    W(f"wire w1_zero = {zero};")
    S("sx", 1, f"{x}[{N - 1}]")
    S("sig", Pb, "w1_sig")
    S("lz", LZW, "w1_lz")
    S("ex", SW, "w1_ex", signed=True)      # |x|'s leading one, ex + M - lz, in stage 2
    W("/* verilator lint_off UNUSEDSIGNAL */  // 0..10 on the reduction path")
    W(f"wire [{SW - 1}:0] w1_o = w1_ex + {lit(SW, M + 1, signed=True)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("o", 4, "w1_o[3:0]")                 # ex + M + 1 in 0..10 on the reduction path
    # small: the leading one below 2^-1. A normal x's is at be - bias; a subnormal's at
    # 1 - bias - lz, below 2^-1 unless bias = 1 (E = 2) and lz <= 1
    small_sub = "1'b1" if bias >= 3 else f"w1_lz > {lit(LZW, 1)}"
    small_nrm = f"w1_be < {lit(E, bias - 1)}" if bias >= 2 else "1'b0"
    S("small", 1, f"w1_be == {E}'d0 ? {small_sub} : {small_nrm}")
    S("spec", 1, "w1_nan || w1_zero")
    S("spec_s", N, f"w1_nan ? {nan} : {{{x}[{N - 1}], {N - 1}'d0}}")
    S("spec_c", N, f"w1_nan ? {nan} : {one}")
    P.drop("x")
    P.end()

    # 2: sig * 2/pi in pieces; X = |x| 2^fr; r = |x| normalized for the small path
    P.begin()
    c2w = K2
    W(f"wire [{c2w - 1}:0] w2_c2 = {c2w}'d{k['c2']};")
    parts = mul_pieces(P, "kp", v("sig"), Pb, "w2_c2", c2w)
    base = fr - 1 - M                  # X = sig 2^(fr + ex) = (sig 2^(fr - 1 - M)) 2^o
    W(f"wire [{XW - 1}:0] w2_xb = {{{XW - Pb}'d0, {v('sig')}}} << {base};")
    S("X", XW, f"w2_xb << {v('o')}")
    W(f"wire [{q}:0] w2_rs = {{{q + 1 - Pb}'d0, {v('sig')}}} << ({q - M} + {v('lz')});")
    S("rs_small", q + 1, "w2_rs")
    S("lead", SW, f"{v('ex')} + {lit(SW, M, signed=True)} - $signed({{{SW - LZW}'d0, {v('lz')}}})", signed=True)
    P.drop("sig", "lz", "ex")
    P.end()

    # 3: the product kp = sig * 2/pi, of which stage 4 rounds k = round(sig 2/pi 2^(ex - K2))
    # = (floor(kp / 2^(t - 1)) + 1) >> 1, t - 1 = K2 + M - o; kept from bit K2 + M - 10 up
    P.begin()
    KPW = Pb + c2w
    W("/* verilator lint_off UNUSEDSIGNAL */  // the bits below k's rounding place")
    W(f"wire [{KPW - 1}:0] w3_kp = {mul_sum(P, parts, KPW)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    lo = K2 + M - 10
    S("kq", KPW - lo, f"w3_kp[{KPW - 1}:{lo}]")
    P.end()

    # 4: k from the product (a stage of its own for the clock: the product's carry chain and
    # the rounding's are not in series)
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */  // k < 2^KW on the reduction path")
    W(f"wire [{KPW - lo - 1}:0] w4_u = {v('kq')} >> (4'd10 - {v('o')});")
    W(f"wire [{KPW - lo}:0] w4_k = ({{1'b0, w4_u}} + 1) >> 1;")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("k", KW, f"w4_k[{KW - 1}:0]")
    P.drop("o", "kq")
    P.end()

    # 5: k C in pieces; the quadrant
    P.begin()
    W(f"wire [{CW - 1}:0] w5_c = {CW}'d{k['cfr']};")
    parts = mul_pieces(P, "kc", v("k"), KW, "w5_c", CW, lut=True)  # k < 2^KW times a constant
    S("quad", 2, f"{v('small')} ? 2'd0 : {v('k')}[1:0]")
    P.drop("k")
    P.end()

    # 6: k C
    P.begin()
    S("kC", KCW, mul_sum(P, parts, KCW))
    P.end()

    # 7: X - k C and k C - X side by side
    P.begin()
    S("d1", DW, f"{{{DW - XW}'d0, {v('X')}}} - {{{DW - KCW}'d0, {v('kC')}}}")
    S("d2", DW, f"{{{DW - KCW}'d0, {v('kC')}}} - {{{DW - XW}'d0, {v('X')}}}")
    P.drop("X", "kC")
    P.end()

    # 8: |r| 2^fr (below 2^fr: |r| < 1) and r's sign
    P.begin()
    W(f"wire w8_neg = {v('d1')}[{DW - 1}];")
    W("/* verilator lint_off UNUSEDSIGNAL */  // |r| < 1")
    W(f"wire [{DW - 1}:0] w8_a = w8_neg ? {v('d2')} : {v('d1')};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("A", fr, f"w8_a[{fr - 1}:0]")
    S("rneg", 1, f"!{v('small')} && w8_neg")
    P.drop("d1", "d2")
    P.end()

    # 9: leading zeros of |r|
    P.begin()
    FRW = clog2(fr + 1)
    P.funcs += clz_function(f"clz{fr}", fr)
    S("lzA", FRW, f"clz{fr}({v('A')})")
    P.end()

    # 10: q + 1 bits of |r| (truncated), its exponent er (|r| in [2^er, 2^(er + 1))); the small path
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */  // truncated to q + 1 bits")
    W(f"wire [{fr - 1}:0] w10_n = {v('A')} << {v('lzA')};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    W(f"wire signed [{SW - 1}:0] w10_er = {lit(SW, -1, signed=True)} - $signed({{{SW - FRW}'d0, {v('lzA')}}});")
    S("rs", q + 1, f"{v('small')} ? {v('rs_small')} : w10_n[{fr - 1}:{fr - q - 1}]")
    S("er", SW, f"{v('small')} ? {v('lead')} : w10_er", signed=True)
    # stage 10's shift, -er clamped to q + 1, from lead and lzA beside the normalization
    RSW = clog2(q + 2)
    lead, lzA = v("lead"), v("lzA")
    W("/* verilator lint_off UNUSEDSIGNAL */  // the low bits, once -lead <= q + 1")
    W(f"wire signed [{SW - 1}:0] w10_nl = -{lead};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    W(f"wire [{RSW - 1}:0] w10_cs = {lead} < {lit(SW, -(q + 1), signed=True)} ? {RSW}'d{q + 1} : w10_nl[{RSW - 1}:0];")
    W(f"wire [{RSW - 1}:0] w10_ca = {lzA} > {FRW}'d{q} ? {RSW}'d{q + 1} : {lzA}[{RSW - 1}:0] + {RSW}'d1;")
    S("shc", RSW, f"{v('small')} ? w10_cs : w10_ca")
    P.drop("A", "lzA", "rs_small", "lead", "small")
    P.end()

    # 11: r at q bits, rq = rs >> -er (er <= -1; 0 once the shift passes q)
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */  // rs >> 1 or further: below 2^q")
    W(f"wire [{q}:0] w11_rq = {v('rs')} >> {v('shc')};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("rq", q, f"w11_rq[{q - 1}:0]")
    P.drop("shc")
    P.end()

    # 12, 13: z = rq^2 >> q, a truncated product (fp_trig's contract) whose two equal cross
    # products of pieces are formed once
    P.begin()
    parts = mul_pieces(P, "zz", v("rq"), q, v("rq"), q, drop_below=q, square=True)
    P.drop("rq")
    P.end()
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */")
    W(f"wire [{2 * q - 1}:0] w{P.n}_zz = {mul_sum(P, parts, 2 * q)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("z", q, f"w{P.n}_zz[{2 * q - 1}:{q}]")
    # the Horner accumulators start at their last coefficient
    S("aS", k["sin"][-1].bit_length(), lit(k["sin"][-1].bit_length(), k["sin"][-1]))
    S("aC", k["cos"][-1].bit_length(), lit(k["cos"][-1].bit_length(), k["cos"][-1]))
    P.end()

    # Horner: acc = c_i - (z acc) >> q, two stages a step; the shorter series starts later
    ns, nc = k["ns"], k["nc"]
    H = max(ns, nc) - 1
    for j in range(H):
        active = [(nm, co) for nm, co, n in (("aS", k["sin"], ns), ("aC", k["cos"], nc)) if j >= H - (n - 1)]
        # acc_(i+1) <= c_(i+1) has b bits; z keeps its top b bits (fp_trig.horner_drop)
        step = {}
        for nm, co in active:
            n = ns if nm == "aS" else nc
            i = (n - 2) - (j - (H - (n - 1)))   # the coefficient this step adds
            b = P.width(nm)
            assert b == co[i + 1].bit_length() and fp_trig.horner_drop(co[i + 1], q) == q - b
            step[nm] = (co, i, b)
        P.begin()
        pp = {nm: mul_pieces(P, f"h{nm}", v("z"), b, v(nm), b, a_off=q - b, drop_below=b)
              for nm, (co, i, b) in step.items()}
        for nm, _ in active:
            P.drop(nm)
        if j == H - 1:
            P.drop("z")
        P.end()
        # (z acc) >> q: the top b bits of the sum; with sincos_sum_stages = 2 a sum of several
        # partial products is registered first and subtracted in a third stage of this step
        late = [nm for nm in step if f.sincos_sum_stages == 2 and len(pp[nm]) > 1]
        hi = {}
        P.begin()
        for nm, (co, i, b) in step.items():
            t = P.w(f"p{nm}")
            W("/* verilator lint_off UNUSEDSIGNAL */")
            W(f"wire [{2 * b - 1}:0] {t} = {mul_sum(P, pp[nm], 2 * b)};")
            W("/* verilator lint_on UNUSEDSIGNAL */")
            hi[nm] = f"{t}[{2 * b - 1}:{b}]"
            if nm in late:
                S(f"t{nm}", b, hi[nm])
        for nm, (co, i, b) in step.items():
            if nm not in late:
                S(nm, co[i].bit_length(), _horner_sub(co[i], b, hi[nm]))
        if late:
            P.end()
            P.begin()
            for nm in late:
                co, i, b = step[nm]
                S(nm, co[i].bit_length(), _horner_sub(co[i], b, v(f"t{nm}")))
                P.drop(f"t{nm}")
        P.end()
    if H == 0:
        P.drop("z")

    # r S in pieces
    # round_stages = 2 (for the clock): the shift below the normals, 1 - e for either value of
    # the product's top bit, from er alone, registered here; the product's stage only picks one
    ahead = not f.ftz and f.round_stages == 2
    P.begin()
    parts = mul_pieces(P, "rS", v("rs"), q + 1, v("aS"), q + 1)
    if ahead:
        er = v("er")
        for t, k in (("1", 1), ("0", 2)):
            S("rsa" + t, clog2(2 * q + 3),
              _below_amount(P, 2 * q + 1, f"{lit(SW, k - bias, signed=True)} - {er}", t))
    P.drop("rs", "aS")
    P.end()

    # r S (leading one at 2q or 2q - 1) and C (at q or q - 1), normalized; sin's exponent
    PW = 2 * q + 2
    if f.sincos_sum_stages == 2 and len(parts) > 1:
        P.begin()
        W("/* verilator lint_off UNUSEDSIGNAL */  // r S < 2^(2q + 1)")
        W(f"wire [{PW - 1}:0] {P.w('rS')} = {mul_sum(P, parts, PW)};")
        W("/* verilator lint_on UNUSEDSIGNAL */")
        S("rS", 2 * q + 1, f"{P.w('rS')}[{2 * q}:0]")
        P.end()
        P.begin()
        W(f"wire [{2 * q}:0] {P.w('p')} = {v('rS')};")
        P.drop("rS")
    else:
        P.begin()
        W("/* verilator lint_off UNUSEDSIGNAL */  // r S < 2^(2q + 1)")
        W(f"wire [{PW - 1}:0] {P.w('p')} = {mul_sum(P, parts, PW)};")
        W("/* verilator lint_on UNUSEDSIGNAL */")
    p = P.w("p")
    S("ns", 2 * q + 1, f"{p}[{2 * q}] ? {p}[{2 * q}:0] : {{{p}[{2 * q - 1}:0], 1'b0}}")
    es_next = f"{v('er')} + {lit(SW, bias, signed=True)} - ({p}[{2 * q}] ? {lit(SW, 0, signed=True)} : {lit(SW, 1, signed=True)})"
    S("es", SW, es_next, signed=True)
    # round_stages = 2: the shift below the normals chosen here, a stage ahead of the shift
    if ahead:
        S("rsa", clog2(2 * q + 3), f"{p}[{2 * q}] ? {v('rsa1')} : {v('rsa0')}")
        P.drop("rsa1", "rsa0")
    aC = v("aC")
    S("nc", q + 1, f"{aC}[{q}] ? {aC} : {{{aC}[{q - 1}:0], 1'b0}}")
    S("ec", SW, f"{lit(SW, bias, signed=True)} - ({aC}[{q}] ? {lit(SW, 0, signed=True)} : {lit(SW, 1, signed=True)})", signed=True)
    P.drop("er", "aC")
    P.end()

    # below the smallest normal (tiny |x|, sin only): shift right by 1 - e with sticky; with
    # E = 2 the smallest normal is 1, and cos r (>= 0.70) can be below it too
    NW = 2 * q + 1
    if not f.ftz:
        P.begin()
        _below_normals(P, NW, ahead="rsa" if ahead else "")
        if bias < 2:
            _below_normals(P, q + 1, "nc", "ec")
        P.end()

    # round both in two stages (for the clock: the sticky's OR tree, then the increment's
    # carry and the packing), then the quadrant: sin |x| = (sin r, cos r, -sin r, -cos r)[k mod 4],
    # cos |x| = (cos r, -sin r, -cos r, sin r)[k mod 4]; sin r has r's sign, sin x x's
    P.begin()
    _round_bits(f, P, "ns", NW, "s")
    _round_bits(f, P, "nc", q + 1, "c")
    quad = v("quad")
    S("fs", 1, f"{quad}[1] ^ {v('sx')}")
    S("fc", 1, f"{quad}[1] ^ {quad}[0]")
    S("q0", 1, f"{quad}[0]")
    P.drop("quad", "sx")
    P.end()
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */  // |sin r|: its sign is r's")
    round_pack(f, P, "1'b0", v("es"), SW, v("ks"), v("is"), "1'b1", P.w("sr"))
    W("/* verilator lint_on UNUSEDSIGNAL */")
    round_pack(f, P, "1'b0", v("ec"), SW, v("kc"), v("ic"), "1'b1", P.w("cr"))
    q0 = v("q0")
    sr = f"{{{v('rneg')}, {P.w('sr')}[{N - 2}:0]}}"
    cr = P.w("cr")
    W(f"wire [{N - 1}:0] {P.w('vs')} = {q0} ? {cr} : {sr};")
    W(f"wire [{N - 1}:0] {P.w('vc')} = {q0} ? {sr} : {cr};")
    S("s", N, f"{v('spec')} ? {v('spec_s')} : {P.w('vs')} ^ {{{v('fs')}, {N - 1}'d0}}")
    S("c", N, f"{v('spec')} ? {v('spec_c')} : {P.w('vc')} ^ {{{v('fc')}, {N - 1}'d0}}")
    P.keep_only("s", "c")
    P.end()

    n = P.n
    return P.pipe.bare_module(f"kh_fp_{f.name}_sincos_core", banner, [("i_x", N)], {"o_s": v("s"), "o_c": v("c")},
                              {"o_s": N, "o_c": N}, n, P.funcs,
                              f"q = {q} working bits, reduction at {fr} bits, {ns} sin and {nc} cos terms"), n


def emit_sincos_top(f: FpFormat, which: str, banner: str, core_latency: int) -> tuple[str, int]:
    """kh_fp_<fmt>_sin or _cos: the sin/cos core running free behind the output FIFO."""
    N = f.n
    other = "c" if which == "sin" else "s"
    return top(f, which, banner, core_latency, 1, [
        "    /* verilator lint_off UNUSEDSIGNAL */  // the other result of the shared reduction",
        f"    wire [{N - 1}:0] c_{other}_unused;",
        "    /* verilator lint_on UNUSEDSIGNAL */",
        f"    kh_fp_{f.name}_sincos_core core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), .i_x(s_a), "
        f".o_valid(c_valid), .o_{which[0]}(c_y), .o_{other}(c_{other}_unused));"])


def emit_atan_core(f: FpFormat, banner: str) -> tuple[str, int]:
    from fractions import Fraction
    E, M, N = f.e, f.m, f.n
    Pb = M + 1
    bias = f.bias
    kk = fp_trig.constants()
    q = fp_trig.q_of(M)
    nt = kk["atan_terms"][M - fp_trig.M_MIN]
    co = [fp_trig.coef_at(c, q) for c in kk["atan"][:nt]]
    pio4, pio2 = fp_trig.coef_at(kk["pio4_q"], q), fp_trig.coef_at(kk["pio2_q"], q)
    T = M + 2                            # t in [1/4, 4) is exact at T fraction bits
    th1 = -((-kk["tan_pi8"]) >> (60 - T))      # t < tan(pi/8) (Q60)  <=> tT < th1
    th3 = kk["tan_3pi8"] >> (60 - T)           # t <= tan(3pi/8) (Q60) <=> tT <= th3
    inf_val = round_to_format(f, Fraction(pio2, 1 << q))
    TW = T + 3                           # tT < 4 2^T
    RU = T + 4                           # the (t - 1)/(t + 1) divider's remainder
    RV = M + 2                           # the 1/t divider's remainder
    LZW = clog2(Pb + 1)
    P = Stages({"x": ("i_x", N, False)})
    W, S, v = P.wire, P.set, P.v
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"

    # 1: unpack, specials, t's exponent et (t in [2^et, 2^(et + 1)))
    P.begin()
    x = v("x")
    _unpack(f, P, x, SW)
    zero = "w1_be == 0" if f.ftz else f"w1_be == {E}'d0 && w1_fr == {M}'d0"
    S("sx", 1, f"{x}[{N - 1}]")
    S("sig", Pb, "w1_sig")
    S("lz", LZW, "w1_lz")
    S("et", SW, f"w1_ex + {lit(SW, M, signed=True)} - $signed({{{SW - LZW}'d0, w1_lz}})", signed=True)
    S("spec", 1, f"(&w1_be) || ({zero})")
    S("spec_v", N, f"(&w1_be) && |w1_fr ? {nan} : (&w1_be) ? {{{x}[{N - 1}], {N - 1}'d{inf_val}}} : "
      f"{{{x}[{N - 1}], {N - 1}'d0}}")
    P.drop("x")
    P.end()

    # 2: the normalized significand; t exact at T bits when -2 <= et <= 1
    P.begin()
    et = v("et")
    W(f"wire [{Pb - 1}:0] w2_n = {v('sig')} << {v('lz')};")
    W(f"wire w2_in = {et} >= {lit(SW, -2, signed=True)} && {et} <= {lit(SW, 1, signed=True)};")
    W("/* verilator lint_off UNUSEDSIGNAL */")
    W(f"wire [{SW - 1}:0] w2_sh = {et} + {lit(SW, 2, signed=True)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("n", Pb, "w2_n")
    S("tT", TW, f"w2_in ? {{{TW - Pb}'d0, w2_n}} << w2_sh[1:0] : {TW}'d0")
    S("inr", 1, "w2_in")
    P.drop("sig", "lz")
    P.end()

    # 3: which form; the divisions' operands; t at q bits for the series (small t)
    P.begin()
    tT, et = v("tT"), v("et")
    W(f"wire w3_small = {et} < {lit(SW, -2, signed=True)} || ({v('inr')} && {tT} < {TW}'d{th1});")
    W(f"wire w3_mid = !w3_small && {v('inr')} && {tT} <= {TW}'d{th3};")
    S("small", 1, "w3_small")
    S("mid", 1, "w3_mid")
    S("below", 1, f"{tT} < {TW}'d{1 << T}")
    W("/* verilator lint_off UNUSEDSIGNAL */  // |t - 1| < t + 1")
    W(f"wire [{RU - 1}:0] w3_ru = {tT} < {TW}'d{1 << T} ? {RU}'d{1 << T} - {{1'b0, {tT}}} : {{1'b0, {tT}}} - {RU}'d{1 << T};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("ru", RU - 1, f"w3_ru[{RU - 2}:0]")
    S("den", RU, f"{{1'b0, {tT}}} + {RU}'d{1 << T}")
    nn = v("n")
    W("/* verilator lint_off UNUSEDSIGNAL */  // 2^(M + 1) - n < n")
    W(f"wire [{RV - 1}:0] w3_rv = {nn} == {Pb}'d{1 << M} ? {RV}'d0 : {RV}'d{1 << (M + 1)} - {{1'b0, {nn}}};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("rv", RV - 1, f"w3_rv[{RV - 2}:0]")
    S("q0", 2, f"{nn} == {Pb}'d{1 << M} ? 2'd2 : 2'd1")
    # tq = t 2^q = n 2^(et - M + q), truncated (et <= -2 whenever it is used)
    TQW = clog2(q + Pb + 2)
    W(f"wire signed [{SW - 1}:0] w3_ls = {et} + {lit(SW, q - M, signed=True)};")
    W(f"wire signed [{SW - 1}:0] w3_rs = -w3_ls;")
    W(f"wire [{TQW - 1}:0] w3_r = w3_rs > {lit(SW, Pb, signed=True)} ? {TQW}'d{Pb} : w3_rs[{TQW - 1}:0];")
    W("/* verilator lint_off UNUSEDSIGNAL */")
    W(f"wire [{q + Pb}:0] w3_t = w3_ls >= {lit(SW, 0, signed=True)} ? {{{q + 1}'d0, {nn}}} << w3_ls[{TQW - 1}:0] : "
      f"{{{q + 1}'d0, {nn}}} >> w3_r;")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("tq", q, f"w3_t[{q - 1}:0]")
    P.drop("tT", "inr")
    P.end()

    # q steps of both restoring divisions: |u| = |t - 1| / (t + 1) and 1/t; the remainders stay
    # below their divisors (RU - 1 and RV - 1 bits), the quotients grow a bit a step
    for i in range(q):
        P.begin()
        j = P.n
        ru, rv = v("ru"), v("rv")
        W(f"wire [{RU - 1}:0] w{j}_au = {{{ru}, 1'b0}};")
        W(f"wire w{j}_bu = w{j}_au >= {v('den')};")
        W("/* verilator lint_off UNUSEDSIGNAL */  // below the divisor")
        W(f"wire [{RU - 1}:0] w{j}_ru = w{j}_bu ? w{j}_au - {v('den')} : w{j}_au;")
        W(f"wire [{RV - 1}:0] w{j}_av = {{{rv}, 1'b0}};")
        W(f"wire w{j}_bv = w{j}_av >= {{1'b0, {v('n')}}};")
        W(f"wire [{RV - 1}:0] w{j}_rv = w{j}_bv ? w{j}_av - {{1'b0, {v('n')}}} : w{j}_av;")
        W("/* verilator lint_on UNUSEDSIGNAL */")
        if i < q - 1:
            S("ru", RU - 1, f"w{j}_ru[{RU - 2}:0]")
            S("rv", RV - 1, f"w{j}_rv[{RV - 2}:0]")
        if i == 0:
            S("uq", 1, f"w{j}_bu")
            S("vd", 1, f"w{j}_bv")
        else:
            S("uq", i + 1, f"{{{v('uq')}, w{j}_bu}}")
            S("vd", i + 1, f"{{{v('vd')}, w{j}_bv}}")
        if i == q - 1:
            P.drop("ru", "rv", "den")
        P.end()

    # v 2^q = floor(2^(q + 1 + M) / n) >> (et + 1); the series' argument
    P.begin()
    j = P.n
    DWd = q + 2
    W(f"wire [{DWd - 1}:0] w{j}_d = {{{v('q0')}, {v('vd')}}};")
    SHW = clog2(DWd + 1)
    W(f"wire signed [{SW - 1}:0] w{j}_s = {v('et')} + {lit(SW, 1, signed=True)};")
    W(f"wire [{SHW - 1}:0] w{j}_c = w{j}_s > {lit(SW, DWd, signed=True)} ? {SHW}'d{DWd} : w{j}_s[{SHW - 1}:0];")
    W("/* verilator lint_off UNUSEDSIGNAL */  // v < 1/2")
    W(f"wire [{DWd - 1}:0] w{j}_vq = w{j}_d >> w{j}_c;")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("a", q, f"{v('small')} ? {v('tq')} : {v('mid')} ? {v('uq')} : w{j}_vq[{q - 1}:0]")
    P.drop("q0", "vd", "uq", "tq")
    P.end()

    # z = a^2 >> q
    P.begin()
    parts = mul_pieces(P, "zz", v("a"), q, v("a"), q)
    P.end()
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */")
    W(f"wire [{2 * q - 1}:0] {P.w('zz')} = {mul_sum(P, parts, 2 * q)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("z", q, f"{P.w('zz')}[{2 * q - 1}:{q}]")
    S("A", q + 1, lit(q + 1, co[-1]))
    P.end()
    for i in range(nt - 2, -1, -1):
        P.begin()
        pp = mul_pieces(P, "hA", v("z"), q, v("A"), q + 1)
        P.drop("A")
        if i == 0:
            P.drop("z")
        P.end()
        P.begin()
        t = P.w("pA")
        W("/* verilator lint_off UNUSEDSIGNAL */")
        W(f"wire [{2 * q}:0] {t} = {mul_sum(P, pp, 2 * q + 1)};")
        W("/* verilator lint_on UNUSEDSIGNAL */")
        S("A", q + 1, f"{lit(q + 1, co[i])} - {t}[{2 * q}:{q}]")
        P.end()
    if nt == 1:
        P.drop("z")

    # b A in pieces: b = t's significand (small t: t A(t^2) keeps t's relative precision), else a
    P.begin()
    S("bb", q, f"{v('small')} ? {{{q - Pb}'d0, {v('n')}}} : {v('a')}")
    P.drop("n", "a")
    P.end()
    P.begin()
    parts = mul_pieces(P, "bA", v("bb"), q, v("A"), q + 1)
    P.drop("bb", "A")
    P.end()

    # small t: n A (leading one at M + q or M + q - 1) normalized, exponent; otherwise
    # pi/4 -+ u A(u^2) or pi/2 - v A(v^2) at q bits
    PW = 2 * q + 1
    NS = M + q + 1
    P.begin()
    p = P.w("p")
    W("/* verilator lint_off UNUSEDSIGNAL */")
    W(f"wire [{PW - 1}:0] {p} = {mul_sum(P, parts, PW)};")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    S("ns", NS, f"{p}[{NS - 1}] ? {p}[{NS - 1}:0] : {{{p}[{NS - 2}:0], 1'b0}}")
    S("es", SW, f"{v('et')} + {lit(SW, bias, signed=True)} - ({p}[{NS - 1}] ? {lit(SW, 0, signed=True)} : {lit(SW, 1, signed=True)})", signed=True)
    pq = f"{p}[{2 * q}:{q}]"
    S("res", q + 1, f"!{v('mid')} ? {lit(q + 1, pio2)} - {pq} : {v('below')} ? {lit(q + 1, pio4)} - {pq} : "
      f"{lit(q + 1, pio4)} + {pq}")
    P.drop("et", "mid", "below")
    P.end()

    # the shift below the normals (small t only; non-ftz); leading zeros of res (at most 2)
    P.begin()
    RLW = clog2(q + 2)
    P.funcs += clz_function(f"clz{q + 1}", q + 1)
    S("lzr", RLW, f"clz{q + 1}({v('res')})")
    if not f.ftz:
        _below_normals(P, NS)
    P.end()
    if bias < 2 and not f.ftz:
        # E = 2: the smallest normal is 1, and pi/4 -+ ... can be below it: normalize res, then
        # shift it below the normals as the small path is
        P.begin()
        S("nr", q + 1, f"{v('res')} << {v('lzr')}")
        S("er", SW, f"{lit(SW, bias, signed=True)} - $signed({{{SW - RLW}'d0, {v('lzr')}}})", signed=True)
        P.drop("res", "lzr")
        P.end()
        P.begin()
        _below_normals(P, q + 1, "nr", "er")
        P.end()
        nr, er = v("nr"), v("er")

    # round either form; sign and specials
    P.begin()
    W("/* verilator lint_off UNUSEDSIGNAL */  // positive: the sign is x's")
    _round_window(f, P, v("ns"), NS, v("es"), "s", "ys")
    if not (bias < 2 and not f.ftz):
        W(f"wire [{q}:0] {P.w('nr')} = {v('res')} << {v('lzr')};")
        W(f"wire signed [{SW - 1}:0] {P.w('er')} = {lit(SW, bias, signed=True)} - $signed({{{SW - RLW}'d0, {v('lzr')}}});")
        nr, er = P.w("nr"), P.w("er")
    _round_window(f, P, nr, q + 1, er, "r", "yr")
    W("/* verilator lint_on UNUSEDSIGNAL */")
    W(f"wire [{N - 2}:0] {P.w('yv')} = {v('small')} ? {P.w('ys')}[{N - 2}:0] : {P.w('yr')}[{N - 2}:0];")
    S("y", N, f"{v('spec')} ? {v('spec_v')} : {{{v('sx')}, {P.w('yv')}}}")
    P.keep_only("y")
    P.end()

    n = P.n
    return P.pipe.bare_module(f"kh_fp_{f.name}_atan_core", banner, [("i_x", N)], {"o_y": v("y")}, {"o_y": N}, n,
                              P.funcs, f"q = {q} working bits, {nt} terms"), n


def emit_unary_top(f: FpFormat, op: str, banner: str, core_latency: int) -> tuple[str, int]:
    """kh_fp_<fmt>_<op> for a one-output core kh_fp_<fmt>_<op>_core."""
    return top(f, op, banner, core_latency, 1,
               [f"    kh_fp_{f.name}_{op}_core core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), .i_x(s_a), "
                ".o_valid(c_valid), .o_y(c_y));"])
