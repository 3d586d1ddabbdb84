"""Verilog-2005 for floating-point operators of one format (E exponent bits, M fraction bits):
add, subtract and multiply, pipelined with II = 1, the contract of hls/primitives/kh_fp.h bit for
bit (round to nearest even, subnormals or flush-to-zero, one canonical NaN).

Each operator is a bare core (kh_fp_<fmt>_<op>_core: clk, rst, en, i_valid, a, b -> o_valid, y;
every stage advances on en), for composition into kernels, and a top (kh_fp_<fmt>_<op>: the core
running free behind credit_fifo, valid/ready with full backpressure).

Datapaths (P = M + 1 significand bits):
  add: unpack, order by magnitude | align the smaller operand (guard, round and sticky bits) |
       add or subtract (P + 4 bits) | count leading zeros | normalize | round and pack.
       Three bits below the last place suffice: a cancellation of more than one bit happens only
       when the exponents differ by at most one, and then nothing was shifted out.
  mul: unpack | partial products (rtl_gen/hdl/mul.py, registered) | their sum |
       count leading zeros and the exponent | normalize | shift a subnormal result right with
       sticky | round and pack.
  Rounding and packing take one stage, or two with round_stages = 2 (the increment and the
  exponent's tests, then the choice and the packing; _round_split).
"""
from __future__ import annotations

from dataclasses import dataclass

from ... import abi, emit
from ...hdl import mul
from ...hdl.module import clz_function, end_module, module_header, stream_ports
from ...hdl.pipeline import StallPipe, credit_fifo
from ...hdl.signal import clog2, rne, rne_up, signed_bits
from ...layout import layout as item_layout




@dataclass(frozen=True)
class FpFormat:
    name: str
    e: int
    m: int
    ftz: bool
    fk5_robot: str | None = None   # the seed 002 kernels for this robot (kh_fp_fk5.h), if any
    round_stages: int = 1          # add/sub/mul: round and pack in 1 stage, or 2 (for the clock)
    sincos_sum_stages: int = 1     # sin/cos: a product's partial products summed where used, or in a stage of their own
    operand_copies: bool = False   # kernels: each unit its own copy of an operand register it shares
    fk5_ii: tuple = ()             # seed 002's kernel also modulo-scheduled at these points (emit.ii_list)
    dh_ii: tuple = ()              # (robot, (II, ...)) pairs: the DH chains built in this format (rtl_gen fpdh)

    @property
    def n(self) -> int:
        return 1 + self.e + self.m

    @property
    def bias(self) -> int:
        return (1 << (self.e - 1)) - 1


class SpecError(ValueError):
    pass


def from_file(path: str) -> FpFormat:
    """A format spec: {"name": ..., "e": 2..11, "m": 4..52, "ftz": bool, "fk5_robot": name,
    "round_stages": 1 | 2, "sincos_sum_stages": 1 | 2, "operand_copies": bool, "fk5_ii": [II, ...],
    "dh_ii": {robot: [II, ...]}}
    (the bounds of kh_fp_fmt_ok, so that every value is exactly a double;
    fk5_robot, optional: generate seed 002's kernels for that robot in this format;
    round_stages, optional, default 1: add/sub/mul round and pack in one stage, or in two, one
    cycle more each for a shorter path to the clock; with 2 and subnormals (ftz false), also
    the adder's leading zeros are registered before their test against the exponent (one
    cycle more), and sin/cos compute the shift below the normals a stage ahead of it (no cycle
    more); in the kernels at II > 1 a shared unit registers its operands (kernels/fp/modulo.py);
    sincos_sum_stages, optional, default 1: in sin/cos, a product made of several partial
    products (a Horner step's z acc, r S) is summed in the stage that uses the sum (1), or
    summed in a stage of its own (2), one cycle more for each such product;
    operand_copies, optional, default false: in the pipelined kernels, units that take one value
    at one delay each get their own copy of its last register, kept through synthesis
    (kernels/fp/flow.py), for placement; more flip-flops, the same cycles;
    fk5_ii, optional, with fk5_robot: the kernel also at these points (emit.ii_list: an II, seq
    or a budget), on shared units (kernels/fp/modulo.py), as variants fk5_ii<II>;
    dh_ii, optional: robot (a built-in name) -> [II, ...], each 2 and up: rtl_gen fpdh builds in
    this format the DH chains of these robots only, each beside its pipeline also at these IIs
    on shared units.)"""
    import json
    with open(path) as fh:
        try:
            d = json.load(fh)
        except json.JSONDecodeError as ex:
            raise SpecError(f"{path}: not JSON: {ex}") from ex
    extra = set(d) - {"name", "e", "m", "ftz", "fk5_robot", "round_stages", "sincos_sum_stages",
                   "operand_copies", "fk5_ii", "dh_ii"}
    if extra:
        raise SpecError(f"{path}: unknown keys {sorted(extra)}")
    name, e, m, ftz = d.get("name"), d.get("e"), d.get("m"), d.get("ftz", False)
    if not isinstance(name, str) or not name.isidentifier():
        raise SpecError(f"{path}: 'name' must be an identifier")
    e_lo, e_hi, m_lo, m_hi = (abi.limit(n) for n in ("KH_FP_E_MIN", "KH_FP_E_MAX", "KH_FP_M_MIN", "KH_FP_M_MAX"))
    if not isinstance(e, int) or isinstance(e, bool) or not e_lo <= e <= e_hi:
        raise SpecError(f"{path}: 'e' must be an integer in {e_lo}..{e_hi}, not {e!r}")
    if not isinstance(m, int) or isinstance(m, bool) or not m_lo <= m <= m_hi:
        raise SpecError(f"{path}: 'm' must be an integer in {m_lo}..{m_hi}, not {m!r}")
    if not isinstance(ftz, bool):
        raise SpecError(f"{path}: 'ftz' must be true or false, not {ftz!r}")
    rb = d.get("fk5_robot")
    if rb is not None and not isinstance(rb, str):
        raise SpecError(f"{path}: 'fk5_robot' must be a robot file or built-in name")
    rs = d.get("round_stages", 1)
    if rs not in (1, 2) or isinstance(rs, bool):
        raise SpecError(f"{path}: 'round_stages' must be 1 or 2, not {rs!r}")
    ss = d.get("sincos_sum_stages", 1)
    if ss not in (1, 2) or isinstance(ss, bool):
        raise SpecError(f"{path}: 'sincos_sum_stages' must be 1 or 2, not {ss!r}")
    oc = d.get("operand_copies", False)
    if not isinstance(oc, bool):
        raise SpecError(f"{path}: 'operand_copies' must be true or false, not {oc!r}")
    try:
        # (rtl_gen fp --ii gives the points of the formats with a robot only)
        ii = emit.ii_list(d, SpecError, key="fk5_ii") if rb is not None or "fk5_ii" in d else ()
    except SpecError as x:
        raise SpecError(f"{path}: {x}") from None
    if ii and rb is None:
        raise SpecError(f"{path}: 'fk5_ii' needs 'fk5_robot'")
    dh = d.get("dh_ii", {})
    if "dh_ii" in d and (not isinstance(dh, dict) or not dh):
        raise SpecError(f"{path}: 'dh_ii' must map robot names to lists of IIs (2 and up), not {dh!r}")
    for r, iis in dh.items():
        if not isinstance(iis, list) or not iis or any(not isinstance(x, int) or isinstance(x, bool) or x < 2
                                                       for x in iis):
            raise SpecError(f"{path}: 'dh_ii' of {r}: a list of IIs, each an integer of 2 and up, not {iis!r}")
    return FpFormat(name, e, m, ftz, rb, rs, ss, oc, ii, tuple((r, tuple(iis)) for r, iis in dh.items()))


def spec_dict(f: FpFormat) -> dict:
    """The format as its spec file gives it (for the banners), fk5_robot aside."""
    return {"name": f.name, "e": f.e, "m": f.m, "ftz": f.ftz, "round_stages": f.round_stages,
            "sincos_sum_stages": f.sincos_sum_stages, "operand_copies": f.operand_copies,
            **({"fk5_ii": list(f.fk5_ii)} if f.fk5_ii else {}),
            **({"dh_ii": {r: list(iis) for r, iis in f.dh_ii}} if f.dh_ii else {})}


def header(f: FpFormat, banner: str, latencies: dict, extra: list | None = None) -> str:
    """kh_fp_<name>.h: the format for the C model (kh_fp_fmt) and the units' latencies."""
    sym = f"KH_FP_{f.name.upper()}"
    L = [f"/* {line} */" for line in banner.splitlines()]
    L += [f"#ifndef {sym}_H", f"#define {sym}_H", "", "#include <stdint.h>", "",
          f"#define {sym}_E {f.e}", f"#define {sym}_M {f.m}", f"#define {sym}_FTZ {int(f.ftz)}",
          f"#define {sym}_FMT {{{f.e}, {f.m}, {int(f.ftz)}}}",
          "/* cycles from the input handshake to m_valid (tops) and enabled cycles of the cores */"]
    for op, (core, top) in sorted(latencies.items()):
        L += [f"#define {sym}_{op.upper()}_LATENCY {top}", f"#define {sym}_{op.upper()}_CORE_LATENCY {core}"]
    L += extra or []
    L += ["", f"#endif /* {sym}_H */", ""]
    return "\n".join(L)


def round_to_format(f: FpFormat, x) -> int:
    """A finite value (a float or a Fraction) rounded to nearest even in the format: its bits
    (normal, subnormal or signed zero), as kh_fp_from_double rounds a double."""
    import math
    from fractions import Fraction
    s = 1 if x < 0 or (isinstance(x, float) and x == 0 and math.copysign(1.0, x) < 0) else 0
    a = abs(Fraction(x))
    if a == 0:
        return s << (f.e + f.m)
    e = a.numerator.bit_length() - a.denominator.bit_length()
    if Fraction(2) ** e > a:
        e -= 1
    e = max(e, 1 - f.bias)                 # below the normals: the subnormals' last place
    sig = rne(a / Fraction(2) ** e, f.m)
    if sig >> (f.m + 1):
        sig >>= 1
        e += 1
    if e > f.bias:
        raise ValueError(f"{x} overflows the format")
    be = e + f.bias if sig >> f.m else 0
    return (s << (f.e + f.m)) | (be << f.m) | (sig & ((1 << f.m) - 1))



def _unpack(f: FpFormat, U: StallPipe, x: str, neg: str = "") -> None:
    """Fields and classes of operand x (a wire of f.n bits): {x}_s, {x}_e (the exponent with 1
    for subnormals), {x}_g (significand, 0 for zeros and flushed subnormals), {x}_zero, _inf,
    _nan. neg: an expression XORed into the sign (subtraction)."""
    E, M, N = f.e, f.m, f.n
    W = U.wire
    W(f"wire [{E - 1}:0] {x}_be = {x}[{N - 2}:{M}];")
    W(f"wire [{M - 1}:0] {x}_f = {x}[{M - 1}:0];")
    W(f"wire {x}_s = {x}[{N - 1}]{' ^ ' + neg if neg else ''};")
    W(f"wire {x}_ez = {x}_be == {E}'d0;")
    W(f"wire {x}_e1 = &{x}_be;")
    W(f"wire {x}_nan = {x}_e1 && |{x}_f;")
    W(f"wire {x}_inf = {x}_e1 && !(|{x}_f);")
    if f.ftz:
        W(f"wire {x}_zero = {x}_ez;  // flush-to-zero: a subnormal counts as a zero")
        W(f"wire [{M}:0] {x}_g = {x}_ez ? {M + 1}'d0 : {{1'b1, {x}_f}};")
    else:
        W(f"wire {x}_zero = {x}_ez && !(|{x}_f);")
        W(f"wire [{M}:0] {x}_g = {{!{x}_ez, {x}_f}};")
    W(f"wire [{E - 1}:0] {x}_e = {x}_ez ? {E}'d1 : {x}_be;")


def round_pack(f: FpFormat, U, s: str, e: str, EW: int, kept: str, rnd: str, stk: str, out: str) -> None:
    """Wires that round sign s, signed exponent e (EW bits, biased; the exponent of kept's top
    bit) and significand kept (P bits; top bit 0 only for a subnormal with e = 1, or for zero)
    with round bit rnd and sticky stk to nearest even, and pack it into {out} (f.n bits).
    Overflow gives infinity; with ftz a result below the smallest normal after rounding (to
    P bits, exponent unbounded) gives a zero of its sign. U: the pipeline the wires go into (a
    StallPipe, or the trig units' Stages).

    For the clock, nothing waits on the increment but a choice: the exponent's tests are made
    on e and on e + 1 beside it, and the carry out of the increment picks one. When it carries,
    kept + 1 = 2^P, so the fraction bits are kept + 1's low bits either way."""
    E, M = f.e, f.m
    P = M + 1
    W = U.wire
    top = (1 << E) - 1
    W(f"wire {out}_inc = {rne_up(rnd, stk, f'{kept}[0]')};")
    W(f"wire [{P}:0] {out}_k = {{1'b0, {kept}}} + {{{P}'d0, {out}_inc}};")
    W(f"wire [{E - 1}:0] {out}_e1 = {e}[{E - 1}:0] + {E}'d1;  // the field: e + 1's low E bits")
    _pack(f, U, s, out, f"{out}_k", f"{e}[{E - 1}:0]", f"{out}_e1",
          f"{e} >= {EW}'sd{top - 1}", f"{e} >= {EW}'sd{top}", f"{e} < {EW}'sd0", f"{e} < {EW}'sd1")


def _round_split(f: FpFormat, U: StallPipe, s: str, e: str, EW: int, kept: str, rnd: str, stk: str, out: str) -> None:
    """round_pack over two stages, for the clock (a format's round_stages = 2): in the open
    stage the round-up, the increment and the exponent's tests on e and on e + 1, registered as
    {out}_r*; then U.next_stage(), and in the new stage only the choice among them and the
    packing into wire {out}. The caller registers what else the result needs (the specials) in
    the first stage, beside these."""
    E, M = f.e, f.m
    P = M + 1
    W, R = U.wire, U.reg
    top = (1 << E) - 1
    W(f"wire {out}_inc = {rne_up(rnd, stk, f'{kept}[0]')};")
    R(f"{out}_rk", P + 1, f"{{1'b0, {kept}}} + {{{P}'d0, {out}_inc}}")
    R(f"{out}_re", E, f"{e}[{E - 1}:0]")
    R(f"{out}_re1", E, f"{e}[{E - 1}:0] + {E}'d1")
    R(f"{out}_rs", 1, s)
    tests = [("ovc", f"{e} >= {EW}'sd{top - 1}"), ("ovn", f"{e} >= {EW}'sd{top}")]
    if f.ftz:
        tests += [("tyc", f"{e} < {EW}'sd0"), ("tyn", f"{e} < {EW}'sd1")]
    for n, expr in tests:
        R(f"{out}_r{n}", 1, expr)
    U.next_stage()
    _pack(f, U, f"{out}_rs", out, f"{out}_rk", f"{out}_re", f"{out}_re1", f"{out}_rovc", f"{out}_rovn",
          f"{out}_rtyc" if f.ftz else "", f"{out}_rtyn" if f.ftz else "")


def _pack(f: FpFormat, U: StallPipe, s: str, out: str, k: str, fe0: str, fe1: str,
          ovc: str, ovn: str, tyc: str, tyn: str) -> None:
    """Wire {out}: sign s and the rounded significand k (P + 1 bits, k[P] the increment's carry)
    packed with the exponent field fe0 (no carry) or fe1 (carry); ovc/ovn: overflow with and
    without the carry, tyc/tyn (ftz only): below the smallest normal with and without it."""
    E, M = f.e, f.m
    P = M + 1
    W = U.wire
    W(f"wire {out}_c = {k}[{P}];  // kept + inc = 2^P")
    W(f"wire [{E - 1}:0] {out}_fe = {out}_c ? {fe1} : {k}[{M}] ? {fe0} : {E}'d0;")
    W(f"wire {out}_ovf = {out}_c ? {ovc} : {ovn};")
    if f.ftz:
        W(f"wire {out}_tiny = {out}_c ? {tyc} : ({tyn} || !{k}[{M}]);")
        W(f"wire [{f.n - 1}:0] {out} = {out}_tiny ? {{{s}, {E + M}'d0}} : "
          f"{out}_ovf ? {{{s}, {{{E}{{1'b1}}}}, {M}'d0}} : {{{s}, {out}_fe, {k}[{M - 1}:0]}};")
    else:
        W(f"wire [{f.n - 1}:0] {out} = {out}_ovf ? {{{s}, {{{E}{{1'b1}}}}, {M}'d0}} : "
          f"{{{s}, {out}_fe, {k}[{M - 1}:0]}};")


def _specials(f: FpFormat, U: StallPipe, out: str, mul: bool) -> None:
    """{out}_sp (the result is not a finite nonzero computation) and {out}_sv (its value)."""
    E, M = f.e, f.m
    W = U.wire
    nan = f"{{1'b0, {{{E}{{1'b1}}}}, 1'b1, {M - 1}'d0}}"
    if mul:
        W(f"wire {out}_s = a_s ^ b_s;")
        W(f"wire {out}_isnan = a_nan || b_nan || (a_inf && b_zero) || (b_inf && a_zero);")
        W(f"wire {out}_sp = a_nan || b_nan || a_inf || b_inf || a_zero || b_zero;")
        W(f"wire [{f.n - 1}:0] {out}_sv = {out}_isnan ? {nan} : (a_inf || b_inf) ? "
          f"{{{out}_s, {{{E}{{1'b1}}}}, {M}'d0}} : {{{out}_s, {E + M}'d0}};")
    else:
        W(f"wire {out}_isnan = a_nan || b_nan || (a_inf && b_inf && (a_s != b_s));")
        W(f"wire {out}_sp = a_nan || b_nan || a_inf || b_inf || (a_zero && b_zero);")
        W(f"wire [{f.n - 1}:0] {out}_sv = {out}_isnan ? {nan} : a_inf ? {{a_s, {{{E}{{1'b1}}}}, {M}'d0}} : "
          f"b_inf ? {{b_s, {{{E}{{1'b1}}}}, {M}'d0}} : {{a_s && b_s, {E + M}'d0}};")


def _add_core(f: FpFormat, U: StallPipe, sub: bool) -> str:
    """The adder's stages; returns the name of the last stage's result register."""
    E, M, N = f.e, f.m, f.n
    P = M + 1
    WA = P + 3                      # significand, guard, round, sticky
    DW = clog2(WA + 1)             # alignment shift, clamped to WA
    # signed exponent in normalization: ex + 1 down to ex - lz, lz <= WA + 1 (a format with few
    # exponent bits and many fraction bits needs more than E + 3)
    EW = max(E + 3, signed_bits(-(P + 5), 1 << E))
    LW = clog2(WA + 2)
    W, R = U.wire, U.reg
    # st1: unpack, specials, order by magnitude (|x| >= |y|)
    W(f"wire [{N - 1}:0] a = i_a;")
    W(f"wire [{N - 1}:0] b = i_b;")
    _unpack(f, U, "a")
    _unpack(f, U, "b", "1'b1" if sub else "")
    _specials(f, U, "x0", mul=False)
    # magnitudes as unsigned words; a flushed subnormal compares as zero
    ka = f"{{a_ez ? {M}'d0 : a_f}}" if f.ftz else "a_f"
    kb = f"{{b_ez ? {M}'d0 : b_f}}" if f.ftz else "b_f"
    W(f"wire swap = {{b_be, {kb}}} > {{a_be, {ka}}};")
    clamp = (lambda d: f"{d} > {E}'d{WA} ? {DW}'d{WA} : {d}[{DW - 1}:0]") if (1 << E) - 1 > WA else \
        (lambda d: f"{{{DW - E}'d0, {d}}}" if DW > E else d)
    # for the clock (IEEE formats with round_stages 2): the alignment's shift amount and the
    # smaller operand's trailing zeros made here, beside the comparison (both orders, then the
    # choice), so that the next stage is the shift alone and its sticky bit one comparison
    early = not f.ftz and f.round_stages == 2
    if early:
        TW = clog2(P + 1)
        U.funcs += clz_function(f"clz{P}", P)
        for x, y in (("a", "b"), ("b", "a")):
            W(f"wire [{E - 1}:0] d_{x}{y} = {x}_e - {y}_e;")
            W(f"wire [{TW - 1}:0] {x}_tz = clz{P}({{{', '.join(f'{x}_g[{i}]' for i in range(P))}}});")
        R("r1_dc", DW, f"swap ? {clamp('d_ba')} : {clamp('d_ab')}")
        R("r1_tz", TW, "swap ? a_tz : b_tz")
    R("r1_sx", 1, "swap ? b_s : a_s")
    R("r1_ex", E, "swap ? b_e : a_e")
    R("r1_gx", P, "swap ? b_g : a_g")
    if not early:
        R("r1_ey", E, "swap ? a_e : b_e")
    R("r1_gy", P, "swap ? a_g : b_g")
    R("r1_sub", 1, "a_s ^ b_s")
    R("r1_sp", 1, "x0_sp")
    R("r1_sv", N, "x0_sv")
    U.next_stage()
    # st2: align y to x: shift right by ex - ey (clamped: beyond WA only the sticky bit remains)
    if early:
        # a bit of gy at i lands below the kept WA bits when i < d - (WA - P): the sticky bit
        # is tz + WA - P < d (DW bits hold it: tz <= P)
        W(f"wire [{WA - 1}:0] y_t = {{r1_gy, {WA - P}'d0}} >> r1_dc;")
        W(f"wire y_st = {{{DW - TW}'d0, r1_tz}} + {DW}'d{WA - P} < r1_dc;" if DW > TW else
          f"wire y_st = r1_tz + {DW}'d{WA - P} < r1_dc;")
        R("r2_x", WA, f"{{r1_gx, {WA - P}'d0}}")
        R("r2_y", WA, f"{{y_t[{WA - 1}:1], y_t[0] || y_st}}")
    else:
        W(f"wire [{E - 1}:0] d_e = r1_ex - r1_ey;")
        W(f"wire [{DW - 1}:0] d_c = {clamp('d_e')};")
        W(f"wire [{2 * WA - 1}:0] y_t = {{r1_gy, {WA - P}'d0, {WA}'d0}} >> d_c;")
        R("r2_x", WA, f"{{r1_gx, {WA - P}'d0}}")
        R("r2_y", WA, f"{{y_t[{2 * WA - 1}:{WA + 1}], y_t[{WA}] || (|y_t[{WA - 1}:0])}}")
    for n, w in (("sx", 1), ("ex", E), ("sub", 1), ("sp", 1), ("sv", N)):
        R(f"r2_{n}", w, f"r1_{n}")
    U.next_stage()
    # st3: add or subtract; |x| >= |y|, so the difference is not negative
    R("r3_sum", WA + 1, f"r2_sub ? {{1'b0, r2_x}} - {{1'b0, r2_y}} : {{1'b0, r2_x}} + {{1'b0, r2_y}}")
    for n, w in (("sx", 1), ("ex", E), ("sp", 1), ("sv", N)):
        R(f"r3_{n}", w, f"r2_{n}")
    U.next_stage()
    # st4: leading zeros below a carry; the shift that normalizes (at most ex - 1 with
    # subnormals, to keep the exponent at 1)
    U.funcs += clz_function(f"clz{WA}", WA)
    W(f"wire [{LW - 1}:0] lz = clz{WA}(r3_sum[{WA - 1}:0]);")
    src = "r3"
    if not f.ftz and f.round_stages == 2:
        # for the clock: the leading zeros registered, then their test against the exponent
        R("q4_lz", LW, "lz")
        for n, w in (("sum", WA + 1), ("ex", E), ("sx", 1), ("sp", 1), ("sv", N)):
            R(f"q4_{n}", w, f"r3_{n}")
        U.next_stage()
        src = "q4"
    lzv = "q4_lz" if src == "q4" else "lz"
    W(f"wire signed [{EW - 1}:0] ex_s = {{{EW - E}'d0, {src}_ex}};")
    W(f"wire signed [{EW - 1}:0] lz_s = {{{EW - LW}'d0, {lzv}}};")
    if f.ftz:
        R("r4_sh", LW, "lz")
        R("r4_e", EW, "r3_sum[" + str(WA) + "] ? ex_s + " + f"{EW}'sd1 : ex_s - lz_s", signed=True)
    else:
        W(f"wire lim = lz_s > ex_s - {EW}'sd1;")
        W("/* verilator lint_off UNUSEDSIGNAL */  // ex - 1 < lz <= WA when it is used")
        W(f"wire [{EW - 1}:0] em1 = ex_s - {EW}'sd1;")
        W("/* verilator lint_on UNUSEDSIGNAL */")
        R("r4_sh", LW, f"lim ? em1[{LW - 1}:0] : {lzv}")
        R("r4_e", EW, f"{src}_sum[{WA}] ? ex_s + {EW}'sd1 : lim ? {EW}'sd1 : ex_s - lz_s", signed=True)
    for n, w in (("sum", WA + 1), ("sx", 1), ("sp", 1), ("sv", N)):
        R(f"r4_{n}", w, f"{src}_{n}")
    U.next_stage()
    # st5: normalize: the significand at the top of WA bits, then round bit and sticky
    W(f"wire [{WA - 1}:0] nl = r4_sum[{WA - 1}:0] << r4_sh;")
    R("r5_n", WA, f"r4_sum[{WA}] ? {{r4_sum[{WA}:2], r4_sum[1] || r4_sum[0]}} : nl")
    R("r5_zero", 1, f"r4_sum == {WA + 1}'d0")
    for n, w, sg in (("e", EW, True), ("sx", 1, False), ("sp", 1, False), ("sv", N, False)):
        R(f"r5_{n}", w, f"r4_{n}", signed=sg)
    U.next_stage()
    # st6: round, pack, and the specials; an exact cancellation is +0
    W(f"wire [{P - 1}:0] kept = r5_n[{WA - 1}:{WA - P}];")
    W(f"wire rbit = r5_n[{WA - P - 1}];")
    W(f"wire sbit = |r5_n[{WA - P - 2}:0];")
    if f.round_stages == 2:
        for n, w in (("sp", 1), ("sv", N), ("zero", 1)):
            R(f"r6_{n}", w, f"r5_{n}")
        _round_split(f, U, "r5_sx", "r5_e", EW, "kept", "rbit", "sbit", "rp")
        src, st = "r6", 7
    else:
        round_pack(f, U, "r5_sx", "r5_e", EW, "kept", "rbit", "sbit", "rp")
        src, st = "r5", 6
    R(f"r{st}_y", N, f"{src}_sp ? {src}_sv : {src}_zero ? {N}'d0 : rp")
    U.next_stage()
    return f"r{st}_y"


def _mul_core(f: FpFormat, U: StallPipe) -> str:
    E, M, N = f.e, f.m, f.n
    P = M + 1
    PW = 2 * P
    # signed exponent of the product's top bit, ea + eb - bias + 1, down to that minus lz <= PW
    EW = max(E + 3, signed_bits(3 - f.bias - PW - 1, 1 << (E + 1)))
    LW = clog2(PW + 1)
    W, R = U.wire, U.reg
    # st1: unpack, specials
    W(f"wire [{N - 1}:0] a = i_a;")
    W(f"wire [{N - 1}:0] b = i_b;")
    _unpack(f, U, "a")
    _unpack(f, U, "b")
    _specials(f, U, "x0", mul=True)
    R("r1_s", 1, "x0_s")
    R("r1_ga", P, "a_g")
    R("r1_gb", P, "b_g")
    # biased exponent of the product's bit PW - 1: ea + eb - bias + 1 (exact in EW signed bits)
    R("r1_e", EW, f"{{{EW - E}'d0, a_e}} + {{{EW - E}'d0, b_e}} - {EW}'sd{f.bias - 1}", signed=True)
    R("r1_sp", 1, "x0_sp")
    R("r1_sv", N, "x0_sv")
    U.next_stage()
    # st2: partial products (hdl/mul.py: 18-bit pieces in MULT18s, narrow ones in LUTs), registered
    parts = []
    for k, (expr, wd, sh, dsp) in enumerate(mul.partial_products("r1_ga", P, "r1_gb", P)):
        if dsp is None:
            R(f"r2_p{k}", wd, expr)
        else:
            U.product(f"r2_p{k}", wd, *dsp)
        parts.append((f"r2_p{k}", wd, sh))
    for n, w, sg in (("s", 1, False), ("e", EW, True), ("sp", 1, False), ("sv", N, False)):
        R(f"r2_{n}", w, f"r1_{n}", signed=sg)
    U.next_stage()
    # st3: the sum of the partial products (exact, PW bits)
    R("r3_p", PW, mul.sum_expr(parts, PW))
    for n, w, sg in (("s", 1, False), ("e", EW, True), ("sp", 1, False), ("sv", N, False)):
        R(f"r3_{n}", w, f"r2_{n}", signed=sg)
    U.next_stage()
    # st4: leading zeros (0 or 1 unless an operand was subnormal) and the exponent after them
    if f.ftz:
        W(f"wire [{LW - 1}:0] lz = {{{LW - 1}'d0, !r3_p[{PW - 1}]}};  // normal operands only")
        R("r4_n", PW, f"r3_p[{PW - 1}] ? r3_p : {{r3_p[{PW - 2}:0], 1'b0}}")
        src, lz = "r3", "lz"
    else:
        U.funcs += clz_function(f"clz{PW}", PW)
        W(f"wire [{LW - 1}:0] lz = clz{PW}(r3_p);")
        if f.round_stages == 2:
            # for the clock: the leading zeros registered, then the exponent's subtraction of
            # them (the clz tree and the subtractor's carry chain do not fit one ECP5 cycle at
            # 100 MHz once placed apart)
            R("q4_lz", LW, "lz")
            for n, w, sg in (("p", PW, False), ("e", EW, True), ("s", 1, False), ("sp", 1, False),
                             ("sv", N, False)):
                R(f"q4_{n}", w, f"r3_{n}", signed=sg)
            # e - 1 and e + PW, for the tests below on e - lz made from e and lz side by side
            R("q4_em1", EW + 1, f"{{r3_e[{EW - 1}], r3_e}} - {EW + 1}'sd1", signed=True)
            R("q4_epw", EW + 1, f"{{r3_e[{EW - 1}], r3_e}} + {EW + 1}'sd{PW}", signed=True)
            U.next_stage()
            src, lz = "q4", "q4_lz"
        else:
            src, lz = "r3", "lz"
        R("r4_p", PW, f"{src}_p")
        R("r4_lz", LW, lz)
    RW = clog2(PW + 2)
    W(f"wire signed [{EW - 1}:0] e_n = {src}_e - {{{EW - LW}'d0, {lz}}};")
    R("r4_e", EW, "e_n", signed=True)
    split = src == "q4"
    if split:
        # the subnormal shift's tests of st5 on e_n = e - lz, each one carry chain from e and lz
        # beside e_n's (in one stage after e_n they were the critical path: PUMA 560 fp32p at
        # II 6, 88.25 MHz): e_n < 1 iff e <= lz; 1 - e_n > PW + 1 iff e + PW < lz; 1 - e_n =
        # lz - (e - 1)
        lzw = f"$signed({{{EW + 1 - LW}'d0, {lz}}})"
        R("r4_any", 1, f"$signed({{q4_e[{EW - 1}], q4_e}}) <= {lzw}")
        R("r4_big", 1, f"q4_epw < {lzw}")
        W(f"wire signed [{EW}:0] rs_d = {lzw} - q4_em1;")
        W("/* verilator lint_off UNUSEDSIGNAL */  // 1 - e_n < 2^RW when it is used")
        W(f"wire [{EW}:0] rs_w = rs_d;")
        W("/* verilator lint_on UNUSEDSIGNAL */")
        R("r4_rs", RW, f"rs_w[{RW - 1}:0]")
    for n, w in (("s", 1), ("sp", 1), ("sv", N)):
        R(f"r4_{n}", w, f"{src}_{n}")
    U.next_stage()
    if not f.ftz:
        # st5: normalize; a result below the smallest normal shifts right by 1 - e (sticky), to
        # the exponent 1 of the subnormals
        R("r5_n", PW, "r4_p << r4_lz")
        if split:
            rs_any, rs_big, rs = "r4_any", "r4_big", "r4_rs"
        else:
            W(f"wire signed [{EW - 1}:0] rs_e = {EW}'sd1 - r4_e;")
            W(f"wire rs_any = r4_e < {EW}'sd1;")
            W(f"wire rs_big = rs_e > {EW}'sd{PW + 1};")
            rs_any, rs_big, rs = "rs_any", "rs_big", f"rs_e[{RW - 1}:0]"
        R("r5_rs", RW, f"!{rs_any} ? {RW}'d0 : {rs_big} ? {RW}'d{PW + 1} : {rs}")
        R("r5_e", EW, f"{rs_any} ? {EW}'sd1 : r4_e", signed=True)
        for n, w in (("s", 1), ("sp", 1), ("sv", N)):
            R(f"r5_{n}", w, f"r4_{n}")
        U.next_stage()
        # st6: the right shift with sticky (PW + 1 bits: one more place for a shift by PW + 1)
        W(f"wire [{2 * PW + 1}:0] n_t = {{r5_n, 1'b0, {PW + 1}'d0}} >> r5_rs;")
        R("r6_n", PW, f"{{n_t[{2 * PW + 1}:{PW + 3}], n_t[{PW + 2}] || (|n_t[{PW + 1}:0])}}")
        for n, w, sg in (("e", EW, True), ("s", 1, False), ("sp", 1, False), ("sv", N, False)):
            R(f"r6_{n}", w, f"r5_{n}", signed=sg)
        U.next_stage()
        src, st = "r6", 7
    else:
        src, st = "r4", 5
    # round and pack
    W(f"wire [{P - 1}:0] kept = {src}_n[{PW - 1}:{PW - P}];")
    W(f"wire rbit = {src}_n[{PW - P - 1}];")
    W(f"wire sbit = |{src}_n[{PW - P - 2}:0];")
    if f.round_stages == 2:
        R(f"r{st}_sp", 1, f"{src}_sp")
        R(f"r{st}_sv", N, f"{src}_sv")
        _round_split(f, U, f"{src}_s", f"{src}_e", EW, "kept", "rbit", "sbit", "rp")
        src, st = f"r{st}", st + 1
    else:
        round_pack(f, U, f"{src}_s", f"{src}_e", EW, "kept", "rbit", "sbit", "rp")
    R(f"r{st}_y", N, f"{src}_sp ? {src}_sv : rp")
    U.next_stage()
    return f"r{st}_y"


OPS = ("add", "sub", "mul")


def emit_core(f: FpFormat, op: str, banner: str) -> tuple[str, int]:
    """The bare core kh_fp_<fmt>_<op>_core; returns (text, latency: enabled cycles from the one
    that takes i_a, i_b to o_valid with y)."""
    U = StallPipe()
    last = _mul_core(f, U) if op == "mul" else _add_core(f, U, sub=op == "sub")
    n = U.stages
    return U.bare_module(f"kh_fp_{f.name}_{op}_core", banner, [("i_a", f.n), ("i_b", f.n)], {"o_y": last},
                           {"o_y": f.n}, n, U.funcs), n


def unit_layout(operands: int):
    """The item layout of a unit of one or two operands (rtl_gen/layout.py)."""
    return item_layout(f"fp{operands}")


def layout_params(f: FpFormat, **more) -> dict:
    return {"e": f.e, "m": f.m, **more}


def top(f: FpFormat, op: str, banner: str, core_latency: int, operands: int, core: list[str]) -> tuple[str, int]:
    """kh_fp_<fmt>_<op>: a core running free behind the output FIFO; core holds the instance
    (inputs s_a and, for two operands, s_b; outputs c_valid and c_y) and what it needs declared.
    Returns (text, latency from the input handshake to m_valid)."""
    N = f.n
    L = module_header(f"kh_fp_{f.name}_{op}", banner, stream_ports(*unit_layout(operands).ports(layout_params(f))))
    fifo, latency = credit_fifo(N, core_latency, "c_valid", "c_y", "m_y")
    L += fifo
    L += ["    wire c_valid;", f"    wire [{N - 1}:0] c_y;"] + core
    L += end_module()
    return "\n".join(L) + "\n", latency


def emit_top(f: FpFormat, op: str, banner: str, core_latency: int) -> tuple[str, int]:
    """kh_fp_<fmt>_<op> for add, sub and mul."""
    return top(f, op, banner, core_latency, 2,
               [f"    kh_fp_{f.name}_{op}_core core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), .i_a(s_a), "
                ".i_b(s_b), .o_valid(c_valid), .o_y(c_y));"])
