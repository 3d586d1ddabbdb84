"""Constants of the floating-point sin/cos/atan units (hls/primitives/kh_fp_trig.c), computed
exactly.

Contract of the unit, for a format (E, M):
  reduction  |x| < pi/4: r = x exactly. pi/4 <= |x| < 2^DOMAIN_LOG2: k = round(|x| 2/pi) from a
             Q62 2/pi, r = |x| - k C in fixed point with FR = 192 fraction bits, C = pi/2
             rounded to FR bits; |x| >= 2^DOMAIN_LOG2 is outside the unit (NaN).
  series     z = r^2 (Q62, truncated); S(z) = sum_n (-1)^n z^n / (2n+1)!, C(z) = sum_n
             (-1)^n z^n / (2n)!, Horner from the last term, every product truncated to Q62;
             coefficients 1/n! rounded to Q62. sin r = r S(z), cos r = C(z).
  terms      the least N per M whose first omitted term is below 2^-(M + TERM_GUARD) for
             |r| <= pi/4 + 2^-20 (a k one off at a rounding boundary leaves |r| just above pi/4).
  quadrant   k mod 4 picks (+-sin r, +-cos r); one rounding at the end (kh_fp_round_pack).
atan, t = |x|:
  t < tan(pi/8): atan t = t A(t^2), A(w) = sum_n (-1)^n w^n / (2n+1), t kept as significand and
             exponent (relative precision for tiny t);
  t <= tan(3 pi/8): atan t = pi/4 + atan u, u = (t - 1)/(t + 1) by a Q62 long division of Q60
             operands (t is exact in Q60 here);
  t > tan(3 pi/8): atan t = pi/2 - atan v, v = 1/t by a 64-bit long division of the significand;
             the sums with pi/4 and pi/2 (Q62, rounded to nearest) in fixed point;
  terms      the least N per M whose first omitted term is below 2^-(M + TERM_GUARD) for
             |u| <= tan(pi/8) + 2^-20. atan(+-inf) = +-pi/2 rounded.
The reduction's FR bits are checked here against the nearest any format value comes to a
multiple of pi/2 below 2^DOMAIN_LOG2 (for each k, the two values of M + 1 bits around k pi/2).
"""
from __future__ import annotations

from fractions import Fraction

Q = 62             # fixed-point fraction bits of the series
FR = 192           # fraction bits of the reduction (three 64-bit words)
DOMAIN_LOG2 = 10   # |x| < 2^10
TERM_GUARD = 8
M_MIN, M_MAX = 4, 52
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


def rne(x: Fraction, bits: int) -> int:
    """x * 2^bits rounded to the nearest integer, ties to even."""
    v = x * (1 << bits)
    n = v.numerator // v.denominator
    r = v - n
    if r > Fraction(1, 2) or (r == Fraction(1, 2) and n & 1):
        n += 1
    return n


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
    significant bits (the two around k pi/2)."""
    best = None
    k = 1
    while k * PI / 2 < (1 << DOMAIN_LOG2):
        t = k * PI / 2
        e = (t.numerator // t.denominator).bit_length() - 1 if t >= 1 else -1  # 2^e <= t
        ulp = Fraction(1, 1 << (m - e)) if m - e >= 0 else Fraction(1 << (e - m))
        lo = (t / ulp).numerator // (t / ulp).denominator
        for x in (lo * ulp, (lo + 1) * ulp):
            d = abs(x - t)
            best = d if best is None or d < best else best
        k += 1
    return best


def check_reduction() -> list[tuple[int, float]]:
    """For every M, the bits by which the reduction's error stays below 2^-(Q) relative to the
    smallest |r| it can produce; raises when FR is too small. Returns (M, log2 margin)."""
    kmax = int((1 << DOMAIN_LOG2) / (PI / 2)) + 1
    out = []
    for m in range(M_MIN, M_MAX + 1):
        rmin = nearest_approach(m)
        err = Fraction(kmax, 1 << (FR + 1))     # k |C - pi/2|, C rounded to FR bits
        ratio = rmin / err                      # must exceed 2^Q
        margin = ratio.numerator.bit_length() - ratio.denominator.bit_length() - Q
        if margin < 1:
            raise ValueError(f"M = {m}: FR = {FR} bits of pi/2 leave {margin} bits")
        out.append((m, margin))
    return out


def constants() -> dict:
    # every table at one length (zeros beyond a series' MAX_TERMS), so one Horner loop serves all
    sin_c = [rne(Fraction(1, fact(2 * n + 1)), Q) if n < MAX_TERMS else 0 for n in range(SERIES_LEN)]
    cos_c = [rne(Fraction(1, fact(2 * n)), Q) if n < MAX_TERMS else 0 for n in range(SERIES_LEN)]
    c = rne(PI / 2, FR)
    words = [(c >> (64 * i)) & ((1 << 64) - 1) for i in range(4)]  # c < 2^(FR + 1)
    return {"sin": sin_c, "cos": cos_c, "pio2": words, "two_over_pi": rne(2 / PI, Q),
            "sin_terms": [terms_needed(m, True) for m in range(M_MIN, M_MAX + 1)],
            "cos_terms": [terms_needed(m, False) for m in range(M_MIN, M_MAX + 1)],
            "atan": [rne(Fraction(1, 2 * n + 1), Q) if n < ATAN_MAX_TERMS else 0 for n in range(SERIES_LEN)],
            "atan_terms": [atan_terms_needed(m) for m in range(M_MIN, M_MAX + 1)],
            "pio4_q": rne(PI / 4, Q), "pio2_q": rne(PI / 2, Q),
            # thresholds in Q60 (their rounding only moves the boundary between two exact forms)
            "tan_pi8": rne(sqrt2_q(100) - 1, 60), "tan_3pi8": rne(sqrt2_q(100) + 1, 60)}


def emit_header(banner: str) -> str:
    margins = check_reduction()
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
    L.append(f"#define KH_FP_TRIG_Q {Q}            /* series fraction bits */")
    L.append(f"#define KH_FP_TRIG_FR {FR}          /* reduction fraction bits */")
    L.append(f"#define KH_FP_TRIG_DOMAIN_LOG2 {DOMAIN_LOG2} /* |x| < 2^this */")
    L.append(f"#define KH_FP_SERIES_LEN {SERIES_LEN}  /* entries of every coefficient table */")
    L.append(f"#define KH_FP_TRIG_M_MIN {M_MIN}")
    L.append("")
    L.append("/* 1/(2n+1)! and 1/(2n)!, n = 0.., in Q62, rounded to nearest */")
    L.append(f"static const uint64_t KH_FP_SIN_COEF[KH_FP_SERIES_LEN] = {arr(k['sin'])};")
    L.append(f"static const uint64_t KH_FP_COS_COEF[KH_FP_SERIES_LEN] = {arr(k['cos'])};")
    L.append("/* pi/2 * 2^192 rounded, little-endian 64-bit words */")
    L.append(f"static const uint64_t KH_FP_PIO2[4] = {arr(k['pio2'])};")
    L.append(f"static const uint64_t KH_FP_TWO_OVER_PI = UINT64_C(0x{k['two_over_pi']:016x}); /* Q62 */")
    L.append(f"/* terms for M = {M_MIN}..{M_MAX} (first omitted term < 2^-(M + {TERM_GUARD})) */")
    L.append(f"static const uint8_t KH_FP_SIN_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['sin_terms'])};")
    L.append(f"static const uint8_t KH_FP_COS_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['cos_terms'])};")
    L.append("/* atan: 1/(2n+1) in Q62, terms per M, pi/4 and pi/2 in Q62, tan(pi/8) and tan(3 pi/8) in Q60 */")
    L.append(f"static const uint64_t KH_FP_ATAN_COEF[KH_FP_SERIES_LEN] = {arr(k['atan'])};")
    L.append(f"static const uint8_t KH_FP_ATAN_TERMS[{M_MAX - M_MIN + 1}] = {arr(k['atan_terms'])};")
    for nm in ("pio4_q", "pio2_q", "tan_pi8", "tan_3pi8"):
        L.append(f"static const uint64_t KH_FP_{nm.upper()} = UINT64_C(0x{k[nm]:016x});")
    worst = min(margins, key=lambda t: t[1])
    L.append(f"/* reduction checked: for every M the error of r stays 2^-{Q} relative to the nearest")
    L.append(f"   approach to a multiple of pi/2 with at least {worst[1]} bits to spare (M = {worst[0]}) */")
    L.append("")
    L.append("#endif /* KH_FP_TRIG_CONSTS_H */")
    return "\n".join(L) + "\n"
