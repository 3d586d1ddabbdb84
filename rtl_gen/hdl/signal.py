"""Words of the generated hardware, defined once for every emitter: their index widths, literals,
extensions, exact shifts and rounding, each as the Verilog text a datapath writes and, where a
generator needs the same arithmetic on constants, as Python integers.

A word is two's complement when signed. Every helper here is checked against Python integers by
tests/gen/test_hdl_signal.py."""
from __future__ import annotations

import re
from fractions import Fraction


def clog2(n: int) -> int:
    """Bits of an index or counter that takes the values 0 .. n - 1 (at least 1)."""
    return max(1, (n - 1).bit_length())


def mask(v: int, w: int) -> int:
    """v modulo 2^w: the w-bit two's-complement pattern of v."""
    return v & ((1 << w) - 1)


def signed_range(w: int) -> tuple[int, int]:
    return -(1 << (w - 1)), (1 << (w - 1)) - 1


def signed_bits(lo: int, hi: int) -> int:
    """Bits of a two's-complement word that holds every integer in [lo, hi]."""
    w = 1
    while not (-(1 << (w - 1)) <= lo and hi <= (1 << (w - 1)) - 1):
        w += 1
    return w


def lit(width: int, value: int, signed: bool = False) -> str:
    """The integer value as a Verilog literal of width bits that means value (mod 2^context) in
    any context, signed or unsigned.

    signed: W'sdN, or -W'sdN for a negative value (negated after any extension, so an unsigned
    context reads value mod 2^context too, where a W'sh pattern would be zero-extended); the most
    negative value, whose magnitude is no W-bit signed literal, is (-W'sdM - W'sd1). The value
    must lie in the signed range of width >= 2 bits (a signed 1-bit word has no literal that
    means -1 in both kinds of context).
    unsigned: W'dN; the value must lie in [0, 2^width). A bit pattern of a negative number is
    lit(w, mask(v, w)). A value that does not fit is an error, never a silent wrap."""
    if signed:
        lo, hi = signed_range(width)
        if width < 2 or not lo <= value <= hi:
            raise ValueError(f"{value} does not fit a signed {width}-bit literal")
        if value == lo:
            return f"(-{width}'sd{hi} - {width}'sd1)"
        return f"-{width}'sd{-value}" if value < 0 else f"{width}'sd{value}"
    if not 0 <= value < (1 << width):
        raise ValueError(f"{value} does not fit an unsigned {width}-bit literal")
    return f"{width}'d{value}"


_PART_SELECT = re.compile(r"^(\w+)\[(\d+):(\d+)\]$")


def sign_bit(expr: str, frm: int) -> str:
    """The top bit of a frm-bit name or part-select `name[hi:lo]`, as a select of the name
    itself: Verilog-2005 has no select of a part-select (Verilator takes `a[5:0][5]`, Yosys
    refuses it)."""
    m = _PART_SELECT.match(expr)
    if m is None:
        assert re.fullmatch(r"\w+", expr), f"sign_bit of {expr!r}: a name or a part-select"
        return f"{expr}[{frm - 1}]"
    name, hi, lo = m.group(1), int(m.group(2)), int(m.group(3))
    assert hi - lo + 1 == frm, (expr, frm)
    return f"{name}[{hi}]"


def sext(expr: str, frm: int, to: int) -> str:
    """A frm-bit expression (a name or a part-select) sign-extended to `to` bits."""
    assert to >= frm, (expr, frm, to)
    return expr if to == frm else f"{{{{{to - frm}{{{sign_bit(expr, frm)}}}}}, {expr}}}"


def zext(expr: str, frm: int, to: int) -> str:
    """A frm-bit expression zero-extended to `to` bits."""
    assert to >= frm, (expr, frm, to)
    return expr if to == frm else f"{{{to - frm}'d0, {expr}}}"


def place(expr: str, frm: int, width: int, shift: int) -> str:
    """The signed frm-bit expr times 2^shift as a width-bit word (an exact left shift: the
    shifted-out bits are zeros appended, never a shift of a negative value)."""
    body = sext(expr, frm, width - shift)
    return f"{{{body}, {shift}'d0}}" if shift else body


# --- rounding -----------------------------------------------------------------------------------

def rne(x, frac: int = 0) -> int:
    """x * 2^frac rounded to the nearest integer, ties to even, for a rational x (an int, a
    Fraction or a float, taken exactly): the one rounding every exact constant and every model of
    an RNE datapath uses. rne(Fraction(v, 2**s)) is the integer v shifted right by s, rounded."""
    return round(Fraction(x) * (1 << frac) if frac >= 0 else Fraction(x) / (1 << -frac))


def floor_shift(v: int, s: int) -> int:
    """v / 2^s rounded down (an arithmetic shift right, as kh_asr)."""
    return v >> s


def rne_up(rnd: str, sticky: str, lsb: str) -> str:
    """The round-up decision of round to nearest, ties to even, as a 1-bit expression: the first
    dropped bit rnd, and either a non-zero rest (sticky) or an odd kept word (lsb)."""
    return f"{rnd} & ({sticky} | {lsb})"


def round_shift(L: list[str], M: str, mw: int, shift, ow: int, out: str, tag: str, rounding: str = "rne"):
    """Wires (appended to L) for out = M / 2^shift rounded (`trunc`: down; `rne`: to nearest,
    ties to even), out being the low ow bits of the mw-bit signed M shifted; shift is an int
    (>= 1) or the name of a signal. The bits above the output are sign copies."""
    lint_off = "    /* verilator lint_off UNUSEDSIGNAL */  // bits above the output are sign copies"
    lint_on = "    /* verilator lint_on UNUSEDSIGNAL */"
    if rounding == "trunc":
        L += [lint_off, f"    wire signed [{mw - 1}:0] {tag}_q = {M} >>> {shift};", lint_on,
              f"    wire [{ow - 1}:0] {out} = {tag}_q[{ow - 1}:0];"]
        return
    assert rounding == "rne", rounding
    if isinstance(shift, int):
        assert shift >= 1, shift
        L.append(f"    wire signed [{mw - 1}:0] {tag}_t = {M} >>> {shift - 1};")
        L.append(f"    wire {tag}_st = |{M}[{shift - 2}:0];" if shift >= 2 else f"    wire {tag}_st = 1'b0;")
    else:
        L.append(f"    wire signed [{mw - 1}:0] {tag}_t = {M} >>> ({shift} - 1);")
        L.append(f"    wire [{mw - 1}:0] {tag}_mask = ~({{{mw}{{1'b1}}}} << ({shift} - 1));")
        L.append(f"    wire {tag}_st = |({M} & {tag}_mask);")
    L.append(f"    wire signed [{mw - 1}:0] {tag}_q = {tag}_t >>> 1;")
    inc = rne_up(f"{tag}_t[0]", f"{tag}_st", f"{tag}_q[0]")
    L += [lint_off, f"    wire signed [{mw - 1}:0] {tag}_r = {tag}_q + {zext(inc, 1, mw)};", lint_on,
          f"    wire [{ow - 1}:0] {out} = {tag}_r[{ow - 1}:0];"]
