"""Exact unsigned products split into partial products that an ECP5 maps well.

A MULT18X18D multiplies two unsigned 18-bit words (Yosys 0.23 maps an unsigned 18 x 18 `*` to
one block; the LFE5U-85F has 156). An operand wider than 18 bits is cut into 18-bit pieces from
the top, leaving a narrower piece at the bottom. A partial product whose narrower piece has at
most LUT_MAX bits is written as a shift-and-add over that piece's bits, so that Yosys builds it
from LUTs and carry chains instead of spending a whole block on it (24 x 24 = one block and
three LUT products instead of four blocks). A product by a constant may also be asked for in
LUTs as a whole (lut=True), where a ROM-like shift-and-add is cheaper than a column of blocks.
Every partial product is exact, so their sum is the exact product whatever the split, unless
the caller asks for a truncated product (drop_below): then the partial products that lie
wholly below the bits it keeps are not formed, and the C model leaves out the same ones.
"""
from __future__ import annotations

from .module import enabled_block

DSP_W = 18   # unsigned operand bits of one MULT18X18D
# Defined for ECP5 synthesis only (scripts/synth.py): registered block products become MULT18X18D
# instances whose output register holds the product (pipeline.StallPipe.product).
MULT18_DEFINE = "KH_ECP5_MULT18"
MULT18_W = DSP_W
LUT_MAX = 9  # a piece this narrow or narrower multiplies in LUTs (at most 9 rows to add)


def pieces(w: int) -> list[tuple[int, int]]:
    """(lo, hi) bit ranges of a w-bit operand: 18-bit pieces from the top, the rest at the bottom."""
    out = []
    hi = w
    while hi > 0:
        lo = max(0, hi - DSP_W)
        out.append((lo, hi))
        hi = lo
    return out[::-1]


def _slice(x: str, off: int, w: int, lo: int, hi: int) -> str:
    if (lo, hi) == (0, w) and off == 0:
        return x
    return f"{x}[{off + hi - 1}:{off + lo}]"


def _lut_product(x: str, wx: int, bit, wt: int) -> str:
    """x (wx bits) times a wt-bit t, whose bit i is bit(i), as the sum of x shifted by each set
    bit of t: wx + wt bits."""
    terms = []
    for i in range(wt):
        row = f"({{{wx}{{{bit(i)}}}}} & {x})"
        hi_pad = wt - i
        terms.append(f"{{{hi_pad}'d0, {row}, {i}'d0}}" if i else f"{{{hi_pad}'d0, {row}}}")
    return " + ".join(terms)


def kept(ahi: int, bhi: int, drop_below: int) -> bool:
    """Whether the partial product of pieces with tops ahi and bhi is formed: it is below
    2^(ahi + bhi), so with ahi + bhi <= drop_below it cannot reach the kept bits on its own."""
    return ahi + bhi > drop_below


def partial_products(a: str, aw: int, b: str, bw: int, a_off: int = 0, b_off: int = 0,
                     lut: bool = False, drop_below: int = 0,
                     square: bool = False) -> list[tuple[str, int, int, tuple | None]]:
    """The partial products of unsigned a[a_off +: aw] and b[b_off +: bw] (a and b names, so
    that they can be indexed): (expression, width, shift, dsp) for each, the expression to be
    registered as it is; dsp is None for a product in LUTs, else its operands (xa, wa, xb, wb)
    for one MULT18X18D (pipeline.StallPipe.product). lut: one shift-and-add over the narrower
    operand's bits, no block. drop_below: the caller keeps only the sum's bits from
    drop_below up, and the pairs of pieces that kept() turns down are left out (a truncated
    product: the sum's bits from drop_below up are then at most dropped(aw, bw, drop_below)
    units below the exact product's). square: a and b are one word, so the two equal products of
    two different pieces are formed once and counted twice (shift one more); still exact."""
    if square:
        assert (a, aw, a_off) == (b, bw, b_off), "square: a and b must be the same bits"
    out = []
    if lut:
        xa, xb = _slice(a, a_off, aw, 0, aw), _slice(b, b_off, bw, 0, bw)
        if bw <= aw:
            return [(_lut_product(xa, aw, lambda i: f"{b}[{b_off + i}]", bw), aw + bw, 0, None)]
        return [(_lut_product(xb, bw, lambda i: f"{a}[{a_off + i}]", aw), aw + bw, 0, None)]
    for ia, (alo, ahi) in enumerate(pieces(aw)):
        for ib, (blo, bhi) in enumerate(pieces(bw)):
            if not kept(ahi, bhi, drop_below) or (square and ib < ia):
                continue
            twice = 1 if square and ib > ia else 0
            wa, wb = ahi - alo, bhi - blo
            xa, xb = _slice(a, a_off, aw, alo, ahi), _slice(b, b_off, bw, blo, bhi)
            if min(wa, wb) <= LUT_MAX:
                if wb <= wa:
                    expr = _lut_product(xa, wa, lambda i: f"{b}[{b_off + blo + i}]", wb)
                else:
                    expr = _lut_product(xb, wb, lambda i: f"{a}[{a_off + alo + i}]", wa)
                out.append((expr, wa + wb, alo + blo + twice, None))
            else:
                out.append((f"{xa} * {xb}", wa + wb, alo + blo + twice, (xa, wa, xb, wb)))
    return out


def sum_expr(parts: list[tuple[str, int, int]], width: int) -> str:
    """The sum of registered partial products (name, width, shift), zero-extended to width bits."""
    terms = []
    for nm, w, sh in parts:
        ext = width - w - sh
        if ext < 0:
            raise ValueError("product wider than its sum")
        inner = f"{nm}, {sh}'d0" if sh else nm
        terms.append(f"{{{ext}'d0, {inner}}}" if ext else (f"{{{inner}}}" if sh else nm))
    return " + ".join(terms)


def dropped(aw: int, bw: int, drop_below: int) -> int:
    """The number of pairs of pieces that a truncated product leaves out. Each is below
    2^drop_below, so for any a < 2^aw and b < 2^bw the kept bits lie at most this many units of
    2^drop_below below floor(a b 2^-drop_below)."""
    return sum(1 for _, ahi in pieces(aw) for _, bhi in pieces(bw) if not kept(ahi, bhi, drop_below))


def dsp_count(aw: int, bw: int, drop_below: int = 0, square: bool = False) -> int:
    """MULT18X18D blocks of one aw x bw product split as above."""
    return sum(1 for *_, d in partial_products("a", aw, "a" if square else "b", bw, drop_below=drop_below,
                                               square=square) if d is not None)


def inferred_mult18(aw: int, bw: int) -> int:
    """MULT18X18D blocks that Yosys 0.23's synth_ecp5 spends on a plain `a * b` of an aw-bit and
    a bw-bit operand, signed or not: each operand is cut into 18-bit pieces, and a last piece of
    one bit is added in LUTs (19 x 19: one block, 20 x 20: four). Measured on 24 widths from
    1 x 10 to 54 x 54; tests/gen/test_mult18_rule.py checks it against Yosys."""
    def n(w: int) -> int:
        return w // DSP_W + (1 if w % DSP_W >= 2 else 0)
    return n(aw) * n(bw)


def mult18(name: str, width: int, a: str, aw: int, b: str, bw: int, signed: bool = False) -> list[str]:
    """One MULT18X18D, product in its output register (TN1267's REG_OUTPUT on CLK0,
    CE0; no reset, like the fabric register it stands for; GSR off for the same reason). The
    outputs other than P (cascade and register read-back) stay open, and so do the inputs of the
    other clocks and the cascade inputs SRIA/SRIB: those have no route from the fabric, so
    nextpnr cannot tie them to 0 (a run with them tied failed to route $PACKER_GND_NET, as in
    nextpnr bug report 208), and Yosys's own ECP5 multiplier map leaves them open too.
    Unsigned operands, or signed ones (two's complement, sign-extended to 18 bits; SIGNEDA and
    SIGNEDB high, a 36-bit two's-complement product, TN1267)."""
    def pad(x, w):
        if w >= MULT18_W:
            return x
        return f"{{{{{MULT18_W - w}{{{x}[{w - 1}]}}}}, {x}}}" if signed else f"{{{MULT18_W - w}'d0, {x}}}"
    sg = "1'b1" if signed else "1'b0"
    L = [f"    wire [{MULT18_W - 1}:0] {name}_ma = {pad(a, aw)};",
         f"    wire [{MULT18_W - 1}:0] {name}_mb = {pad(b, bw)};",
         "    /* verilator lint_off UNUSEDSIGNAL */  // above the product's width: zero",
         f"    wire [{2 * MULT18_W - 1}:0] {name}_mp;",
         "    /* verilator lint_on UNUSEDSIGNAL */",
         f"    assign {name} = {name}_mp[{width - 1}:0];",
         "    /* verilator lint_off PINMISSING */  // the other clocks and the cascade inputs: open",
         "    MULT18X18D #(.REG_OUTPUT_CLK(\"CLK0\"), .REG_OUTPUT_CE(\"CE0\"), .REG_OUTPUT_RST(\"RST0\"),",
         f"                 .GSR(\"DISABLED\")) {name}_m ("]
    pins = [f".A{i}({name}_ma[{i}])" for i in range(MULT18_W)] + \
           [f".B{i}({name}_mb[{i}])" for i in range(MULT18_W)] + \
           [f".C{i}(1'b0)" for i in range(MULT18_W)] + \
           [f".SIGNEDA({sg})", f".SIGNEDB({sg})", ".SOURCEA(1'b0)", ".SOURCEB(1'b0)",
            ".CLK0(clk)", ".CE0(en)", ".RST0(1'b0)"] + \
           [f".P{i}({name}_mp[{i}])" for i in range(2 * MULT18_W)]
    for i in range(0, len(pins), 9):
        L.append("        " + ", ".join(pins[i:i + 9]) + ("," if i + 9 < len(pins) else ");"))
    L.append("    /* verilator lint_on PINMISSING */")
    return L


def block_product(name: str, a: str, aw: int, b: str, bw: int, signed: bool = False) -> list[str]:
    """Lines that declare name, aw + bw bits, and hold a * b in it, loaded under en (a and b at
    most 18 bits, both signed or both unsigned): under KH_ECP5_MULT18 in the output register of
    one MULT18X18D (mult18), so that the block's delay ends at its own register instead of
    running on through the fabric to one; else a register after a plain multiplier."""
    assert aw <= MULT18_W and bw <= MULT18_W, (name, aw, bw)
    w = aw + bw
    s = "signed " if signed else ""
    return [f"`ifdef {MULT18_DEFINE}", f"    wire {s}[{w - 1}:0] {name};",
            *mult18(name, w, a, aw, b, bw, signed),
            "`else", f"    reg {s}[{w - 1}:0] {name};",
            *enabled_block([f"            {name} <= {a} * {b};"]), "`endif"]


def mul_pieces(P: Stages, name: str, a: str, aw: int, b: str, bw: int, a_off: int = 0,
               b_off: int = 0, lut: bool = False, drop_below: int = 0,
               square: bool = False) -> list[tuple[str, int, int]]:
    """Registers of this stage: the partial products of unsigned a[a_off +: aw] and
    b[b_off +: bw] (partial_products, also for drop_below and square). Returns (value
    name, width, shift) for mul_sum."""
    out = []
    for k, (expr, w, sh, dsp) in enumerate(partial_products(a, aw, b, bw, a_off, b_off, lut,
                                                                 drop_below, square)):
        nm = f"{name}_p{k}"
        if dsp is None:
            P.set(nm, w, expr)
        else:
            P.set_product(nm, *dsp)
        out.append((nm, w, sh))
    return out


def mul_sum(P: Stages, parts: list[tuple[str, int, int]], width: int) -> str:
    """An expression (for this stage) of the sum of the partial products, width bits."""
    expr = sum_expr([(P.v(nm), w, sh) for nm, w, sh in parts], width)
    P.drop(*(nm for nm, _, _ in parts))
    return expr
