"""Constants of the floating-point sin/cos/atan units (hls/primitives/kh_fp_trig.c), computed
exactly.

Contract of the unit, for a format (E, M), with q = M + QG working fraction bits (q <= 62):
  reduction  |x| < 1/2: r = x exactly. 1/2 <= |x| < 2^DOMAIN_LOG2: k = round(|x| 2/pi) from 2/pi
             rounded to K2 bits, r = |x| - k C in fixed point with fr(M) fraction bits,
             C = floor(pi/2 2^fr) 2^-fr; |r| kept as q + 1 significant bits (truncated) and an
             exponent. |x| >= 2^DOMAIN_LOG2 is outside the unit (NaN).
  series     z = r^2 at q bits (truncated); S(z) = sum_n (-1)^n z^n / (2n+1)!, C(z) = sum_n
             (-1)^n z^n / (2n)!, Horner from the last term, every product truncated to q bits;
             coefficients 1/n! rounded to Q62, then half up to q bits (coef_at). The step
             acc_i = c_i - z acc_(i+1) drops z's d lowest bits first (horner_drop: acc_(i+1) <=
             c_(i+1) has b bits, d = q - b) and truncates the product at q - d bits, so that it
             multiplies two b-bit words. sin r = r S(z), cos r = C(z). z and the Horner products
             are truncated products (mul.partial_products drop_below): their operands are cut
             into PIECE_W-bit pieces from the top, and a pair of pieces whose value lies wholly
             below the kept bits is left out.
  terms      the least N per M whose first omitted term is below 2^-(M + TERM_GUARD) for
             |r| <= pi/4 + 2^-20 (a k one off at a rounding boundary leaves |r| just above pi/4).
  quadrant   k mod 4 picks (+-sin r, +-cos r); one rounding at the end (kh_fp_round_pack).
atan, t = |x|:
  t < tan(pi/8): atan t = t A(t^2), A(w) = sum_n (-1)^n w^n / (2n+1), t kept as significand and
             exponent (relative precision for tiny t);
  t <= tan(3 pi/8): atan t = pi/4 + atan u, u = (t - 1)/(t + 1) to q bits by a long division of
             the exact fixed-point t - 1 (or 1 - t) and t + 1;
  t > tan(3 pi/8): atan t = pi/2 - atan v, v = 1/t to q bits (floor, by long division of the
             significand); the sums with pi/4 and pi/2 (Q62 rounded to nearest, then half up to
             q bits) in fixed point;
  terms      the least N per M whose first omitted term is below 2^-(M + TERM_GUARD) for
             |u| <= tan(pi/8) + 2^-20. atan(+-inf) = +-pi/2 rounded. The range thresholds
             tan(pi/8), tan(3 pi/8) are Q60 constants compared exactly with t.
fr(M) is the least number of bits whose error k (pi/2 - C) stays below 2^-(q + 1) relative to
the nearest any value of the format comes to a multiple of pi/2 below 2^DOMAIN_LOG2 (for each
k, the two values of M + 1 bits around k pi/2).
"""
from __future__ import annotations

import copy
import functools
from fractions import Fraction

from ... import abi
from ...hdl import mul
from ...hdl.signal import rne


Q = 62             # fraction bits of the Q62 tables (the widest working precision)
QG = 10            # working precision of a format: q(M) = M + QG fraction bits (<= Q)
FR = 192           # fraction bits of the stored pi/2 (three 64-bit words, floor)
K2 = 34            # fraction bits of 2/pi for the quadrant k (sig x 2/pi: one MULT18 column and LUTs for fp32)
DOMAIN_LOG2 = 10   # |x| < 2^10
TERM_GUARD = 8
M_MIN, M_MAX = abi.limit("KH_FP_M_MIN"), abi.limit("KH_FP_M_MAX")
MAX_TERMS = 16
ATAN_MAX_TERMS = 24
SERIES_LEN = max(MAX_TERMS, ATAN_MAX_TERMS)
PREC = 600         # bits of pi carried by the generator


def pi_fixed(bits: int) -> int:
    """floor(pi * 2^bits), by Machin's formula pi = 16 atan(1/5) - 4 atan(1/239) in integers
    with 64 guard bits (the truncation error of each series term is < 1 unit)."""
    g = bits + 64
    one = 1 << g

    def atan_inv(n: int) -> int:
        total, term, k, sign = 0, one // n, 1, 1
        while term:
            total += sign * (term // k)
            term //= n * n
            k += 2
            sign = -sign
        return total

    return (16 * atan_inv(5) - 4 * atan_inv(239)) >> 64


PI = Fraction(pi_fixed(PREC), 1 << PREC)  # within 2^-(PREC - 8) of pi
# floor(pi/2 2^FR): pi_fixed(FR - 1) is floor(pi 2^(FR - 1)) (Machin with 64 guard bits; the
# true value is irrational, so no carry can hide in the guard bits at these sizes)
PI_FLOOR_PIO2 = pi_fixed(FR - 1)


def fact(n: int) -> int:
    out = 1
    for i in range(2, n + 1):
        out *= i
    return out


def terms_needed(m: int, odd: bool) -> int:
    """Least N such that the first omitted term z^N / (2N + odd)! is below 2^-(m + TERM_GUARD)."""
    r = PI / 4 + Fraction(1, 1 << 20)
    z = r * r
    for n in range(1, MAX_TERMS + 1):
        if z ** n / fact(2 * n + (1 if odd else 0)) < Fraction(1, 1 << (m + TERM_GUARD)):
            return n
    raise ValueError(f"M = {m}: more than {MAX_TERMS} terms")


def isqrt(n: int) -> int:
    x = 1 << ((n.bit_length() + 1) // 2)
    while True:
        y = (x + n // x) // 2
        if y >= x:
            return x
        x = y


def sqrt2_q(bits: int) -> Fraction:
    """sqrt(2) to within 2^-bits (floor)."""
    return Fraction(isqrt(2 << (2 * bits)), 1 << bits)


def atan_terms_needed(m: int) -> int:
    u = sqrt2_q(80) - 1 + Fraction(1, 1 << 20)  # tan(pi/8) = sqrt 2 - 1, and the margin
    w = u * u
    for n in range(1, ATAN_MAX_TERMS + 1):
        if w ** n / (2 * n + 1) < Fraction(1, 1 << (m + TERM_GUARD)):
            return n
    raise ValueError(f"M = {m}: atan needs more than {ATAN_MAX_TERMS} terms")


def nearest_approach(m: int) -> Fraction:
    """min over k >= 1 with k pi/2 < 2^DOMAIN_LOG2 of |x - k pi/2| over values x of m + 1
    significant bits (the two around k pi/2). In integers: k pi/2 = T 2^-S with PI's numerator,
    and the last place of T's binade is U = 2^(bits(T) - 1 - m), so the two values are T rounded
    down and up to a multiple of U (the same exact result as with fractions, in a fiftieth of
    the time: each format's generation reads this for every width)."""
    p, s = PI.numerator, PI.denominator.bit_length()   # PI = p 2^-(s - 1)
    assert PI.denominator == 1 << (s - 1)
    best = None
    k = 1
    while k * p < 1 << (DOMAIN_LOG2 + s):
        t = k * p                                       # k pi/2 = t 2^-s
        u = 1 << (t.bit_length() - 1 - m)
        r = t % u
        d = min(r, u - r)
        best = d if best is None or d < best else best
        k += 1
    return Fraction(best, 1 << s)


def q_of(m: int) -> int:
    """Fraction bits of the fixed-point work of the units for M fraction bits."""
    return m + QG


def coef_at(c62: int, q: int) -> int:
    """A Q62 constant at q fraction bits, rounded half up (the units' coefficients: the same
    integer in the C model, computed at run time, and in the generated RTL)."""
    return c62 if q == Q else (c62 + (1 << (Q - q - 1))) >> (Q - q)


def horner_drop(c_next_q: int, q: int) -> int:
    """Low bits of z dropped in the sin/cos Horner step whose accumulator is bounded by the next
    coefficient c_next_q (at q bits): the accumulator has b = bits(c_next_q) bits, and z keeps
    as many (the dropped part of z times the accumulator is below 2^-q)."""
    return q - c_next_q.bit_length()


def fr_of(m: int) -> int:
    """Least fraction bits of the reduction r = |x| - k floor(pi/2 2^FR) 2^-FR for M fraction bits
    such that the error k (pi/2 - C), below kmax 2^-FR, stays under 2^-(q + 1) relative to the
    nearest approach of a value to a multiple of pi/2 (so r keeps q + 1 good bits)."""
    kmax = int((1 << DOMAIN_LOG2) / (PI / 2)) + 1
    rmin = nearest_approach(m)
    fr = m + 1  # |x| >= 1/2 has its last place at 2^-(M + 1) or above: X = |x| 2^FR is exact
    while Fraction(kmax, 1 << fr) * (1 << (q_of(m) + 1)) >= rmin:
        fr += 1
    if fr > FR:
        raise ValueError(f"M = {m}: the reduction needs {fr} > {FR} bits of pi/2")
    return fr


def constants() -> dict:
    """The tables every format's sin/cos/atan read (a copy: the caller may change it). Computed
    once per run: the reduction's bounds take about a second of exact arithmetic, and one
    format's generation asks three times."""
    return copy.deepcopy(_constants())


@functools.lru_cache(maxsize=None)
def _constants() -> dict:
    # every table at one length (zeros beyond a series' MAX_TERMS), so one Horner loop serves all
    sin_c = [rne(Fraction(1, fact(2 * n + 1)), Q) if n < MAX_TERMS else 0 for n in range(SERIES_LEN)]
    cos_c = [rne(Fraction(1, fact(2 * n)), Q) if n < MAX_TERMS else 0 for n in range(SERIES_LEN)]
    c = PI_FLOOR_PIO2
    words = [(c >> (64 * i)) & ((1 << 64) - 1) for i in range(4)]  # c < 2^(FR + 1)
    return {"sin": sin_c, "cos": cos_c, "pio2": words, "two_over_pi": rne(2 / PI, K2),
            "fr": [fr_of(m) for m in range(M_MIN, M_MAX + 1)],
            "sin_terms": [terms_needed(m, True) for m in range(M_MIN, M_MAX + 1)],
            "cos_terms": [terms_needed(m, False) for m in range(M_MIN, M_MAX + 1)],
            "atan": [rne(Fraction(1, 2 * n + 1), Q) if n < ATAN_MAX_TERMS else 0 for n in range(SERIES_LEN)],
            "atan_terms": [atan_terms_needed(m) for m in range(M_MIN, M_MAX + 1)],
            "pio4_q": rne(PI / 4, Q), "pio2_q": rne(PI / 2, Q),
            # thresholds in Q60 (their rounding only moves the boundary between two exact forms)
            "tan_pi8": rne(sqrt2_q(100) - 1, 60), "tan_3pi8": rne(sqrt2_q(100) + 1, 60)}


def emit_header(banner: str) -> str:
    assert PI_FLOOR_PIO2 == (PI * (1 << (FR - 1))).numerator // (PI * (1 << (FR - 1))).denominator
    k = constants()

    def arr(vals):
        items = [f"UINT64_C(0x{v:016x})" if v > 255 else str(v) for v in vals]
        lines, line = [], "   "
        for it in items:
            if len(line) + len(it) + 2 > 100:
                lines.append(line.rstrip())
                line = "   "
            line += " " + it + ","
        lines.append(line.rstrip().rstrip(","))
        return "{\n" + "\n".join(lines) + "\n}"

    L = ["/*"] + [f" * {s}".rstrip() for s in banner.splitlines()] + [" */"]
    L += ["#ifndef KH_FP_TRIG_CONSTS_H", "#define KH_FP_TRIG_CONSTS_H", "#include <stdint.h>", ""]
    L.append(f"#define KH_FP_TRIG_Q {Q}            /* fraction bits of the tables */")
    L.append(f"#define KH_FP_TRIG_QG {QG}           /* working fraction bits: M + this */")
    L.append(f"#define KH_FP_TRIG_FR {FR}          /* fraction bits of the stored pi/2 */")
    L.append(f"#define KH_FP_TRIG_K2 {K2}           /* fraction bits of 2/pi */")
    L.append(f"#define KH_FP_TRIG_DOMAIN_LOG2 {DOMAIN_LOG2} /* |x| < 2^this */")
    L.append(f"#define KH_FP_SERIES_LEN {SERIES_LEN}  /* entries of every coefficient table */")
    L.append(f"#define KH_FP_TRIG_M_MIN {M_MIN}")
    L.append(f"#define KH_FP_TRIG_PIECE_W {mul.DSP_W}      /* bits of a multiplier piece (rtl_gen/hdl/mul.py) */")
    L.append(f"#define KH_FP_TRIG_PIECES {-(-Q // mul.DSP_W)}        /* pieces of a word of up to Q bits */")
    L.append("")
    L.append("/* 1/(2n+1)! and 1/(2n)!, n = 0.., in Q62, rounded to nearest */")
    L.append(f"static const uint64_t KH_FP_SIN_COEF[KH_FP_SERIES_LEN] = {arr(k['sin'])};")
    L.append(f"static const uint64_t KH_FP_COS_COEF[KH_FP_SERIES_LEN] = {arr(k['cos'])};")
    L.append("/* floor(pi/2 * 2^192), little-endian 64-bit words; a format uses its top FR bits */")
    L.append(f"static const uint64_t KH_FP_PIO2[4] = {arr(k['pio2'])};")
    L.append(f"static const uint64_t KH_FP_TWO_OVER_PI = UINT64_C(0x{k['two_over_pi']:016x}); /* 2/pi at K2 bits, rounded */")
    L.append(f"/* fraction bits of the reduction for M = {M_MIN}..{M_MAX}: the least that keep r within")
    L.append("   2^-(M + QG + 1) relative of the nearest approach of a format value to k pi/2 */")
    L.append(f"static const uint8_t KH_FP_TRIG_FR_OF[{M_MAX - M_MIN + 1}] = {arr(k['fr'])};")
    L.append(f"/* terms for M = {M_MIN}..{M_MAX} (first omitted term < 2^-(M + {TERM_GUARD})) */")
    L.append(f"static const uint8_t KH_FP_SIN_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['sin_terms'])};")
    L.append(f"static const uint8_t KH_FP_COS_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['cos_terms'])};")
    L.append("/* atan: 1/(2n+1) in Q62, terms per M, pi/4 and pi/2 in Q62, tan(pi/8) and tan(3 pi/8) in Q60 */")
    L.append(f"static const uint64_t KH_FP_ATAN_COEF[KH_FP_SERIES_LEN] = {arr(k['atan'])};")
    L.append(f"static const uint8_t KH_FP_ATAN_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['atan_terms'])};")
    for nm in ("pio4_q", "pio2_q", "tan_pi8", "tan_3pi8"):
        L.append(f"static const uint64_t KH_FP_{nm.upper()} = UINT64_C(0x{k[nm]:016x});")
    L.append("")
    L.append("#endif /* KH_FP_TRIG_CONSTS_H */")
    return "\n".join(L) + "\n"
