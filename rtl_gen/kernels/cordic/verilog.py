"""Verilog-2005 for a CORDIC core: a pipelined (II=1) and a folded (one iteration stage) variant.

Both implement the arithmetic contract of cordic.py bit for bit. Handshake: valid/ready with full
backpressure. The pipelined core's stages run free (no enable); results land in an output FIFO
whose credits drive s_ready (credit_fifo), so neither a stall nor m_ready reaches the stage
registers. The bare core (for kernels) keeps an enable port for composition.
"""
from __future__ import annotations

from ...hdl.module import clz_function, module_header, port, stream_ports
from ...hdl.pipeline import StallPipe, credit_fifo, valid_chain
from ...hdl.signal import clog2, lit, place, rne_up, round_shift, sext
from ...layout import layout as item_layout

from .spec import Cordic



class Ports:
    """Port lists, (name, width), of the mode's item layout (rtl_gen/layout.py)."""

    @staticmethod
    def layout(c: Cordic):
        return item_layout(f"cordic_{c.mode}")

    @staticmethod
    def params(c: Cordic) -> dict:
        return {"width": c.W, "out_width": c.out_width, "angle_frac": c.AF}

    @staticmethod
    def inputs(c: Cordic):
        return Ports.layout(c).ports(Ports.params(c))[0]

    @staticmethod
    def outputs(c: Cordic):
        return Ports.layout(c).ports(Ports.params(c))[1]


def _data_ports(c: Cordic) -> tuple[list[str], list[str]]:
    return ([port("input", n, w) for n, w in Ports.inputs(c)],
            [port("output", n, w) for n, w in Ports.outputs(c)])


def _header(c: Cordic, variant: str, banner: str) -> list[str]:
    return module_header(f"kh_cordic_{c.name}_{variant}", banner, stream_ports(Ports.inputs(c), Ports.outputs(c)))


def _out_bits(c: Cordic) -> int:
    return sum(w for _, w in Ports.outputs(c))


def _out_concat(c: Cordic) -> str:
    return "{" + ", ".join(n for n, _ in Ports.outputs(c)) + "}"


# ------------------------------------------------------------------------------------------------
# Combinational building blocks, written as expressions over named wires.
# ------------------------------------------------------------------------------------------------

def _pre_cv(c: Cordic, x: str, y: str, X: str, Y: str, Z: str, L: list[str]):
    IW, ZW, G = c.IW, c.ZW, c.G
    L.append(f"    wire signed [{IW - 1}:0] pre_x = {place(x, c.W, IW, G)};")
    L.append(f"    wire signed [{IW - 1}:0] pre_y = {place(y, c.W, IW, G)};")
    L.append(f"    wire pre_xneg = pre_x[{IW - 1}];")
    L.append(f"    wire pre_yneg = pre_y[{IW - 1}];")
    L.append(f"    wire signed [{IW - 1}:0] {X} = !pre_xneg ? pre_x : (!pre_yneg ? pre_y : -pre_y);")
    L.append(f"    wire signed [{IW - 1}:0] {Y} = !pre_xneg ? pre_y : (!pre_yneg ? -pre_x : pre_x);")
    L.append(f"    wire signed [{ZW - 1}:0] {Z} = !pre_xneg ? {lit(ZW, 0, signed=True)} : "
             f"(!pre_yneg ? {lit(ZW, c.pi_half_z, signed=True)} : {lit(ZW, -c.pi_half_z, signed=True)});")


def _hv_pre(c: Cordic, L: list[str]):
    """Range extension, first step: u = a + |b|, v = a - |b| and the domain test a >= |b|."""
    W = c.W
    L.append(f"    wire signed [{W}:0] h_a = {sext('s_a', W, W + 1)};")
    L.append(f"    wire signed [{W}:0] h_b = {sext('s_b', W, W + 1)};")
    L.append(f"    wire signed [{W}:0] h_babs = h_b[{W}] ? -h_b : h_b;")
    L.append("    wire h_ok = h_a >= h_babs;")
    L.append(f"    wire [{W - 1}:0] h_u = h_a[{W - 1}:0] + h_babs[{W - 1}:0];  // < 2^W when ok")
    L.append(f"    wire [{W}:0] h_v = h_a - h_babs;")


def _pre_cr(c: Cordic, x: str, y: str, th: str, X: str, Y: str, Z: str, L: list[str]):
    IW, ZW, G, AG = c.IW, c.ZW, c.G, c.AG
    L.append(f"    wire signed [{IW - 1}:0] pre_x = {place(x, c.W, IW, G)};")
    L.append(f"    wire signed [{IW - 1}:0] pre_y = {place(y, c.W, IW, G)};")
    L.append(f"    wire signed [{ZW - 1}:0] pre_z = {place(th, c.AW, ZW, AG)};")
    L.append(f"    wire pre_hi = pre_z > {lit(ZW, c.pi_half_z, signed=True)};")
    L.append(f"    wire pre_lo = pre_z < {lit(ZW, -c.pi_half_z, signed=True)};")
    L.append(f"    wire signed [{IW - 1}:0] {X} = (pre_hi || pre_lo) ? -pre_x : pre_x;")
    L.append(f"    wire signed [{IW - 1}:0] {Y} = (pre_hi || pre_lo) ? -pre_y : pre_y;")
    L.append(f"    wire signed [{ZW - 1}:0] {Z} = pre_hi ? pre_z - {lit(ZW, c.pi_z, signed=True)} : "
             f"(pre_lo ? pre_z + {lit(ZW, c.pi_z, signed=True)} : pre_z);")


def _addsub(L: list[str], out: str, a: str, b: str, sub: str, width: int, top_unused: bool = False):
    """out = sub ? a - b : a + b on one carry chain: {a, 1} + {b ^ sub, sub} (the carry-in rides
    on an extra low bit), instead of two adders and a multiplexer. top_unused: the caller keeps
    only the low bits of out (the value fits fewer bits; the top ones are sign copies)."""
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // bit 0 only carries the carry-in" +
             ("; the top bits are sign copies" if top_unused else ""))
    L.append(f"    wire [{width}:0] {out}_c = {{{a}, 1'b1}} + {{{b} ^ {{{width}{{{sub}}}}}, {sub}}};")
    if not top_unused:
        L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append(f"    wire signed [{width - 1}:0] {out} = {out}_c[{width}:1];")
    if top_unused:
        L.append("    /* verilator lint_on UNUSEDSIGNAL */")


def _sub_exprs(c: Cordic, d: str) -> dict:
    """Subtract controls of the x, y and z adders of an iteration whose direction is d."""
    ox, oy = {"cv": ("+", "-"), "cr": ("-", "+"), "hv": ("-", "-")}[c.mode]
    oz = "+" if c.mode == "cv" else "-"
    f = {"+": f"!({d})", "-": f"({d})"}
    return {"x": f[ox], "y": f[oy], "z": f[oz]}


def _iter_expr(c: Cordic, X: str, Y: str, Z: str | None, s, binom, atan,
               oX: str, oY: str | None, oZ: str | None, L: list[str], tag: str,
               dreg: dict | None = None):
    """One iteration; s is an int (wired shift) or a signal name (barrel shift); binom is 0/1 or
    (flag signal, shift signal). oY / oZ None: not needed downstream, so not built."""
    IW, ZW = c.IW, c.ZW
    w = f"wire signed [{IW - 1}:0]"
    if oY is not None:
        L.append(f"    {w} {tag}_xs = {X} >>> {s};")
    L.append(f"    {w} {tag}_ys = {Y} >>> {s};")
    if dreg is not None:
        pass  # add/subtract controls registered by the previous stage (_sub_regs)
    elif c.mode == "cr":
        L.append(f"    wire {tag}_d = !{Z}[{ZW - 1}];  // z >= 0: rotate counter-clockwise")
    else:
        L.append(f"    wire {tag}_d = !{Y}[{IW - 1}];  // y >= 0: rotate towards y = 0")
    # (x op_x y>>s, y op_y x>>s) for d = 1; the opposite signs for d = 0
    ox, oy = {"cv": ("+", "-"), "cr": ("-", "+"), "hv": ("-", "-")}[c.mode]
    inv = {"+": "-", "-": "+"}
    # subtract when d selects '-'
    sub = {"+": f"!{tag}_d", "-": f"{tag}_d"}
    oz = "+" if c.mode == "cv" else "-"
    sx, sy, sz = sub[ox], sub[oy], sub[oz]
    if dreg is not None:
        sx, sy, sz = dreg["x"], dreg["y"], dreg["z"]
    _addsub(L, f"{tag}_x", X, f"{tag}_ys", sx, IW)
    if oY is not None:
        _addsub(L, f"{tag}_y", Y, f"{tag}_xs", sy, IW)
    if oZ is not None:
        _addsub(L, oZ, Z, atan, sz, ZW)
    op = "+" if c.mode == "hv" else "-"
    outs = [("x", oX)] + ([("y", oY)] if oY is not None else [])
    for v, o in outs:
        if not binom:
            L.append(f"    {w} {o} = {tag}_{v};")
        elif isinstance(binom, int):
            L.append(f"    {w} {o} = {tag}_{v} {op} ({tag}_{v} >>> {2 * s + 1});")
        else:
            bflag, bsh = binom
            L.append(f"    {w} {o}_t = {tag}_{v} >>> {bsh};")
            L.append(f"    {w} {o} = {tag}_{v} {op} ({bflag} ? {o}_t : {IW}'sd0);")


def _tree_width(c: Cordic) -> int:
    return c.IW + 2


def _mult_chunks(c: Cordic):
    """x chunks (lo, width, signed) and k chunks of 17 bits for 18x18 signed multipliers."""
    xs, lo = [], 0
    while lo < c.IW:
        w = min(17, c.IW - lo)
        if lo + w >= c.IW:
            xs.append((lo, c.IW - lo, True))
            break
        xs.append((lo, w, False))
        lo += w
    kb = max(1, c.kmul.bit_length())
    ks = [(lo, min(17, kb - lo)) for lo in range(0, kb, 17)]
    return xs, ks, kb


def _mult_pp(c: Cordic, X: str, L: list[str], tag: str):
    """Partial products of X * KMUL; returns list of (expr name, shift, width)."""
    xs, ks, kb = _mult_chunks(c)
    pps = []
    for i, (xl, xw, xsgn) in enumerate(xs):
        if xsgn:
            L.append(f"    wire signed [{xw - 1}:0] {tag}_xc{i} = {X}[{xl + xw - 1}:{xl}];")
        else:
            L.append(f"    wire signed [{xw}:0] {tag}_xc{i} = {{1'b0, {X}[{xl + xw - 1}:{xl}]}};")
        for j, (kl, kw) in enumerate(ks):
            kv = (c.kmul >> kl) & ((1 << kw) - 1)
            # |unsigned chunk| < 2^xw, signed chunk in [-2^(xw-1), 2^(xw-1)), k chunk < 2^kw
            pw = xw + kw + (0 if xsgn else 1)
            L.append(f"    wire signed [{pw - 1}:0] {tag}_p{i}_{j} = {tag}_xc{i} * $signed({kw + 1}'d{kv});")
            pps.append((f"{tag}_p{i}_{j}", xl + kl, pw))
    return pps


# ------------------------------------------------------------------------------------------------
# Pipelined variant
# ------------------------------------------------------------------------------------------------

def emit_pipelined(c: Cordic, banner: str, bare: bool = False) -> tuple[str, int]:
    """Returns (verilog text, latency in cycles from input handshake to output valid).
    bare: the module kh_cordic_<name>_core without handshake (en, i_valid, o_valid), for kernels;
    its latency is from the enabled cycle that takes the input to o_valid."""
    P = StallPipe(signed=True)  # the datapath's words are signed; the stages run on en (bare) or free
    B = P.body
    IW, ZW, G = c.IW, c.ZW, c.G
    has_z = c.mode in ("cv", "cr")
    pairs = ["x", "y"]
    st = 0  # stage index; registers of stage i are named r<i>_*

    def R(i, n):
        return f"r{i}_{n}"

    # --- pre-processing -------------------------------------------------------------------
    if c.mode == "cv":
        _pre_cv(c, "s_x", "s_y", "pre_X", "pre_Y", "pre_Z", B)
        P.reg(R(st, "x"), IW, "pre_X"); P.reg(R(st, "y"), IW, "pre_Y"); P.reg(R(st, "z"), ZW, "pre_Z")
        for v, e in _sub_exprs(c, f"!pre_Y[{IW - 1}]").items():
            P.reg(R(st, "s" + v), 1, e, signed=False, clear=v == "z")  # see the iterations
        # atan2(0, 0) is defined as 0: the iterations alone would sum the whole atan table
        P.reg(R(st, "zin"), 1, f"(s_x == {c.W}'d0) && (s_y == {c.W}'d0)", signed=False)
        st += 1
    elif c.mode == "cr":
        _pre_cr(c, "s_x", "s_y", "s_theta", "pre_X", "pre_Y", "pre_Z", B)
        P.reg(R(st, "x"), IW, "pre_X"); P.reg(R(st, "y"), IW, "pre_Y"); P.reg(R(st, "z"), ZW, "pre_Z")
        for v, e in _sub_exprs(c, f"!pre_Z[{ZW - 1}]").items():
            P.reg(R(st, "s" + v), 1, e, signed=False, clear=v == "z")  # see the iterations
        st += 1
    else:
        W = c.W
        KW = clog2(W + 1)
        _hv_pre(c, B)
        P.reg(R(0, "u"), W, "h_u", signed=False)
        P.reg(R(0, "v"), W, f"h_v[{W - 1}:0]", signed=False)
        P.reg(R(0, "zero"), 1, f"!h_ok || (h_v == {W + 1}'d0)", signed=False)
        P.reg(R(0, "ok"), 1, "h_ok", signed=False)
        # stage 1: leading zeros of u and v, k = (clz(v) - clz(u)) >> 1
        B.extend(clz_function(f"clz{W}", W))
        B.append(f"    wire [{KW - 1}:0] h_lu = clz{W}(r0_u);")
        B.append(f"    wire [{KW - 1}:0] h_lv = clz{W}(r0_v);")
        B.append(f"    wire [{KW - 1}:0] h_dk = h_lv - h_lu;")
        P.reg(R(1, "u"), W, "r0_u", signed=False)
        P.reg(R(1, "v"), W, "r0_v", signed=False)
        P.reg(R(1, "k"), KW, f"r0_zero ? {KW}'d0 : (h_dk >> 1)", signed=False)
        P.reg(R(1, "zero"), 1, "r0_zero", signed=False)
        P.reg(R(1, "ok"), 1, "r0_ok", signed=False)
        # stage 2: v' = v << 2k, X0 = (u + v') << G, Y0 = (u - v') << G
        B.append(f"    wire [{W - 1}:0] h_vs = r1_v << {{r1_k, 1'b0}};")
        B.append(f"    wire signed [{IW - 1}:0] h_x0 = $signed({{{IW - W}'d0, r1_u}} + {{{IW - W}'d0, h_vs}}) <<< {G};")
        B.append(f"    wire signed [{IW - 1}:0] h_y0 = $signed({{{IW - W}'d0, r1_u}} - {{{IW - W}'d0, h_vs}}) <<< {G};")
        P.reg(R(2, "x"), IW, "h_x0"); P.reg(R(2, "y"), IW, "h_y0")
        for v, e in _sub_exprs(c, f"!h_y0[{IW - 1}]").items():
            P.reg(R(2, "s" + v), 1, e, signed=False)
        SW = clog2(G + W + 2) + 1
        # the output shift G + 1 + k, formed here so that the output stages only shift and round
        P.reg(R(2, "sh"), SW, f"{SW}'d{G + 1} + {{{{{SW - KW}{{1'b0}}}}, r1_k}}", signed=False)
        P.reg(R(2, "zero"), 1, "r1_zero", signed=False)
        P.reg(R(2, "ok"), 1, "r1_ok", signed=False)
        st = 3
        side = [("sh", SW), ("zero", 1), ("ok", 1)]

    side = side if c.mode == "hv" else ([("zin", 1)] if c.mode == "cv" else [])

    def carry_side(i):
        for n, w in side:
            P.reg(R(i, n), w, R(i - 1, n), signed=False)

    # --- iterations -----------------------------------------------------------------------
    j = 0
    while j < c.N:
        X, Y, Z = R(st - 1, "x"), R(st - 1, "y"), R(st - 1, "z") if has_z else None
        dreg = {v: R(st - 1, "s" + v) for v in "xyz"}
        for _ in range(c.ips):
            if j >= c.N:
                break
            s = c.shifts[j]
            atan = lit(ZW, c.atan[j], signed=True) if has_z else None
            tag = f"it{j}"
            last_it = j == c.N - 1
            need_y = not last_it or c.mode == "cr"
            need_z = has_z and (not last_it or c.mode == "cv")
            sign_only = c.mode == "cr" and j == c.N - 2  # the last rotation reads only its sign
            _iter_expr(c, X, Y, Z, s, c.binom[j], atan, f"{tag}_X", f"{tag}_Y" if need_y else None,
                       f"{tag}_Z" if need_z else None, B, tag, dreg)
            if sign_only:
                k = next(i for i, ln in enumerate(B) if f" {tag}_Z = " in ln)
                B[k:k + 1] = ["    /* verilator lint_off UNUSEDSIGNAL */  // only its sign is read", B[k],
                              "    /* verilator lint_on UNUSEDSIGNAL */"]
            dreg = None
            X, Y, Z = f"{tag}_X", (f"{tag}_Y" if need_y else None), (f"{tag}_Z" if need_z else None)
            j += 1
        P.reg(R(st, "x"), IW, X)
        if j < c.N:  # the next stage's add/subtract controls, registered on their own
            d = f"!{Z}[{ZW - 1}]" if c.mode == "cr" else f"!{Y}[{IW - 1}]"
            for v, e in _sub_exprs(c, d).items():
                # z's control equals x's: Yosys merges equal registers, and the one left drove
                # the z adder from across the die (ik8 at 137.5 MHz on ECP5). Clearing it on rst
                # too makes it a different cell, so it stays next to its adder.
                P.reg(R(st, "s" + v), 1, e, signed=False, clear=v == "z")
        if Y is not None:
            P.reg(R(st, "y"), IW, Y)
        if Z is not None:
            P.reg(R(st, "z"), ZW, Z)
        carry_side(st)
        st += 1

    # --- gain -----------------------------------------------------------------------------
    gained = ["x"] if c.mode in ("cv", "hv") else ["x", "y"]
    TW = _tree_width(c)
    mw = IW  # width of the value that gets rounded
    def carry_through(i):
        for n, w in side:
            P.reg(R(i, n), w, R(i - 1, n), signed=False)
        if c.mode == "cv":
            P.reg(R(i, "z"), ZW, R(i - 1, "z"))

    def tree(leaves: dict, width: int, prefix: str) -> dict:
        """Signed-term adder trees (one per gained component), one register level per level."""
        nonlocal st
        trees = dict(leaves)
        while True:
            for v in gained:
                t, nt = trees[v], []
                for q in range(0, len(t), 2):
                    nm = f"r{st}_{prefix}{v}{q // 2}"
                    if q + 1 < len(t):
                        (a, sa), (b, sb) = t[q], t[q + 1]
                        if sa == sb:
                            expr, sg = f"{a} + {b}", sa
                        elif sa > 0:
                            expr, sg = f"{a} - {b}", 1
                        else:
                            expr, sg = f"{b} - {a}", 1
                    else:
                        expr, sg = t[q]
                    P.reg(nm, width, expr)
                    nt.append((nm, sg))
                trees[v] = nt
            carry_through(st)
            st += 1
            if all(len(t) == 1 for t in trees.values()):
                break
        for v in gained:
            assert trees[v][0][1] > 0, "adder tree root must be positive"
        return {v: trees[v][0][0] for v in gained}

    if c.gain in ("csd", "binomial"):
        mw = TW
        leaves = {}
        for v in gained:
            leaves[v] = []
            B.append(f"    wire signed [{TW - 1}:0] g{v}_e = {sext(R(st - 1, v), IW, TW)};")
            for q, (sh, sg) in enumerate(c.csd):
                nm = f"g{v}_t{q}"
                B.append(f"    wire signed [{TW - 1}:0] {nm} = g{v}_e >>> {sh};")
                leaves[v].append((nm, sg))
        roots = tree(leaves, TW, "g")
        for v in gained:
            B.append(f"    wire signed [{TW - 1}:0] gain_{v} = {roots[v]};")
    elif c.gain == "mult":
        xs, ks, kb = _mult_chunks(c)
        PW = IW + kb  # signed IW-bit times unsigned kb-bit
        mw = PW - c.kmul_frac
        leaves = {}
        for v in gained:
            # partial products, each registered (the multiplier block's output register)
            leaves[v] = []
            for (nm, sh, pw) in _mult_pp(c, R(st - 1, v), B, f"m{v}"):
                P.reg(f"r{st}_{nm}", pw, nm)
                B.append(f"    wire signed [{PW - 1}:0] {nm}_al = {place(f'r{st}_{nm}', pw, PW, sh)};")
                leaves[v].append((f"{nm}_al", 1))
        carry_through(st)
        st += 1
        roots = tree(leaves, PW, "m")
        for v in gained:
            B.append("    /* verilator lint_off UNUSEDSIGNAL */  // fraction bits of the product")
            B.append(f"    wire signed [{PW - 1}:0] prod_{v} = {roots[v]};")
            B.append("    /* verilator lint_on UNUSEDSIGNAL */")
            B.append(f"    wire signed [{mw - 1}:0] gain_{v} = prod_{v}[{PW - 1}:{c.kmul_frac}];")
    else:
        for v in gained:
            B.append(f"    wire signed [{IW - 1}:0] gain_{v} = {R(st - 1, v)};")

    # --- output rounding (one stage) -------------------------------------------------------
    ow = c.out_width
    if c.mode == "cv":
        round_shift(B, "gain_x", mw, G, ow, "rnd_mag", "rm", c.rounding)
        round_shift(B, R(st - 1, "z"), ZW, c.AG, c.AW, "rnd_ang", "ra", c.rounding) if c.AG > 0 else \
            B.append(f"    wire [{c.AW - 1}:0] rnd_ang = {R(st - 1, 'z')};")
        P.reg(R(st, "out"), _out_bits(c),
              f"{{rnd_mag, {R(st - 1, 'zin')} ? {c.AW}'d0 : rnd_ang}}", signed=False)
    elif c.mode == "cr":
        round_shift(B, "gain_x", mw, G, ow, "rnd_x", "rx", c.rounding)
        round_shift(B, "gain_y", mw, G, ow, "rnd_y", "ry", c.rounding)
        P.reg(R(st, "out"), _out_bits(c), "{rnd_x, rnd_y}", signed=False)
    else:
        # two stages: the variable shift (keeping the half bit and a sticky bit), then the rounding
        sh = R(st - 1, "sh")
        if c.rounding == "rne":
            B.append(f"    wire signed [{mw - 1}:0] rr_t = gain_x >>> ({sh} - 1);")
            B.append(f"    wire [{mw - 1}:0] rr_mask = ~({{{mw}{{1'b1}}}} << ({sh} - 1));")
            B.append("    wire rr_st = |(gain_x & rr_mask);")
        else:
            B.append(f"    wire signed [{mw - 1}:0] rr_t = gain_x >>> {sh};")
            B.append("    wire rr_st = 1'b0;")
        P.reg(R(st, "t"), mw, "rr_t", signed=True)
        P.reg(R(st, "st"), 1, "rr_st", signed=False)
        for n in ("zero", "ok"):
            P.reg(R(st, n), 1, R(st - 1, n), signed=False)
        st += 1
        t = R(st - 1, "t")
        B.append("    /* verilator lint_off UNUSEDSIGNAL */  // bits above the output are zero")
        if c.rounding == "rne":
            B.append(f"    wire signed [{mw - 1}:0] rr_q = {t} >>> 1;")
            B.append(f"    wire rr_inc = {rne_up(f'{t}[0]', R(st - 1, 'st'), 'rr_q[0]')};")
            B.append(f"    wire signed [{mw - 1}:0] rr_r = rr_q + {{{{{mw - 1}{{1'b0}}}}, rr_inc}};")
        else:
            B.append(f"    wire signed [{mw - 1}:0] rr_r = {t};")
        B.append("    /* verilator lint_on UNUSEDSIGNAL */")
        P.reg(R(st, "out"), _out_bits(c),
              f"{{{R(st - 1, 'zero')} ? {ow}'d0 : rr_r[{ow - 1}:0], {R(st - 1, 'ok')}}}", signed=False)
    last = st
    st += 1
    nstages = st
    P.prune({f"r{last}_out"})

    # --- assemble -------------------------------------------------------------------------
    if bare:
        L = _bare_header(c, banner)
        L.append(f"    // {nstages} pipeline stages, all advancing on en; valid travels with the data")
    else:
        L = _header(c, "pipe", banner)
        L.append(f"    // {nstages} free-running pipeline stages, then the output FIFO; one result per clock")
    L += P.decls()
    if bare:
        L.append("    wire s_valid = i_valid;")
        L += valid_chain(nstages, "s_valid")
    else:
        fifo, latency = credit_fifo(_out_bits(c), nstages, f"v[{nstages - 1}]", f"r{last}_out",
                                          _out_concat(c))
        L += fifo
        L += valid_chain(nstages, "acc", en=None)
    L.extend(B)
    L += P.always(enabled=bare)
    if bare:
        L.append(f"    assign o_valid = v[{nstages - 1}];")
        L.append(f"    assign {_out_concat(c)} = r{last}_out;")
        latency = nstages
    L.append("endmodule")
    L.append("`default_nettype wire")
    return "\n".join(L) + "\n", latency


def _bare_header(c: Cordic, banner: str) -> list[str]:
    """Ports of the bare pipeline: no handshake of its own, for composition into kernels."""
    ins, outs = _data_ports(c)
    return module_header(f"kh_cordic_{c.name}_core", banner,
                        ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid",
                         *ins, "output wire o_valid", *outs])


# ------------------------------------------------------------------------------------------------
# Folded variant: one iteration stage, a counter and small ROMs
# ------------------------------------------------------------------------------------------------

def emit_folded(c: Cordic, banner: str) -> tuple[str, int]:
    """Returns (verilog text, cycles per result without stalls)."""
    IW, ZW, G, W = c.IW, c.ZW, c.G, c.W
    has_z = c.mode in ("cv", "cr")
    CW = clog2(max(c.N, len(c.csd), 2) + 1)
    SH = clog2(max(c.shifts) + 1) + 1
    KW = clog2(W + 1)
    TW = _tree_width(c)
    gained = ["x"] if c.mode in ("cv", "hv") else ["x", "y"]
    B: list[str] = []
    L = _header(c, "fold", banner)
    # states
    ngain = {"none": 0, "mult": 1}.get(c.gain, len(c.csd))
    S = ["IDLE"] + (["PRE"] if c.mode == "hv" else []) + ["ITER"] + (["GAIN"] if ngain else []) + ["OUT"]
    L.append("    localparam [2:0] " + ", ".join(f"S_{n} = 3'd{i}" for i, n in enumerate(S)) + ";")
    L.append("    reg [2:0] state;")
    L.append(f"    reg [{CW - 1}:0] cnt;")
    L.append(f"    reg signed [{IW - 1}:0] X, Y;")
    if has_z:
        L.append(f"    reg signed [{ZW - 1}:0] Z;")
    if c.mode == "cv":
        L.append("    reg zin;  // atan2(0, 0) is defined as 0")
    if c.mode == "hv":
        L.append(f"    reg [{W - 1}:0] hu, hv;")
        L.append(f"    reg [{KW - 1}:0] hk;")
        L.append("    reg hzero, hok;")
    if ngain:
        for v in gained:
            L.append(f"    reg signed [{TW - 1}:0] A{v};")
    OB = _out_bits(c)
    L.append("    reg o_valid;")
    L.append(f"    reg [{OB - 1}:0] o_data;")
    L.append("    assign s_ready = (state == S_IDLE);")
    L.append("    assign m_valid = o_valid;")
    L.append(f"    assign {_out_concat(c)} = o_data;")

    # ROMs
    L.append(f"    reg [{SH - 1}:0] rom_s;")
    if c.gain == "binomial":
        L.append("    reg rom_b;")
    if has_z:
        L.append(f"    reg signed [{ZW - 1}:0] rom_atan;")
    L.append("    always @(*) begin")
    L.append("        case (cnt)")
    for j, s in enumerate(c.shifts):
        at = f" rom_atan = {lit(ZW, c.atan[j], signed=True)};" if has_z else ""
        rb = f" rom_b = 1'b{c.binom[j]};" if c.gain == "binomial" else ""
        L.append(f"            {CW}'d{j}: begin rom_s = {SH}'d{s};{rb}{at} end")
    at = f" rom_atan = {lit(ZW, 0, signed=True)};" if has_z else ""
    rb = " rom_b = 1'b0;" if c.gain == "binomial" else ""
    L.append(f"            default: begin rom_s = {SH}'d0;{rb}{at} end")
    L.append("        endcase")
    L.append("    end")
    if c.gain in ("csd", "binomial"):
        CSH = clog2(max(sh for sh, _ in c.csd) + 1) + 1
        L.append(f"    reg [{CSH - 1}:0] csd_s;")
        L.append("    reg csd_neg;")
        L.append("    always @(*) begin")
        L.append("        case (cnt)")
        for q, (sh, sg) in enumerate(c.csd):
            L.append(f"            {CW}'d{q}: begin csd_s = {CSH}'d{sh}; csd_neg = 1'b{1 if sg < 0 else 0}; end")
        L.append(f"            default: begin csd_s = {CSH}'d0; csd_neg = 1'b0; end")
        L.append("        endcase")
        L.append("    end")

    # pre-processing from the input ports
    if c.mode == "cv":
        _pre_cv(c, "s_x", "s_y", "pre_X", "pre_Y", "pre_Z", B)
    elif c.mode == "cr":
        _pre_cr(c, "s_x", "s_y", "s_theta", "pre_X", "pre_Y", "pre_Z", B)
    else:
        _hv_pre(c, B)
        B.extend(clz_function(f"clz{W}", W))
        B.append(f"    wire [{KW - 1}:0] h_dk = clz{W}(hv) - clz{W}(hu);")
        B.append(f"    wire [{KW - 1}:0] h_k = hzero ? {KW}'d0 : (h_dk >> 1);")
        B.append(f"    wire [{W - 1}:0] h_vs = hv << {{h_k, 1'b0}};")
        B.append(f"    wire signed [{IW - 1}:0] h_x0 = $signed({{{IW - W}'d0, hu}} + {{{IW - W}'d0, h_vs}}) <<< {G};")
        B.append(f"    wire signed [{IW - 1}:0] h_y0 = $signed({{{IW - W}'d0, hu}} - {{{IW - W}'d0, h_vs}}) <<< {G};")
    # the shared iteration stage
    bsh = f"({{1'b0, rom_s, 1'b1}})"
    _iter_expr(c, "X", "Y", "Z" if has_z else None, "rom_s",
               ("rom_b", bsh) if c.gain == "binomial" else None,
               "rom_atan" if has_z else None, "it_X", "it_Y", "it_Z" if has_z else None, B, "it")
    # gain step
    if c.gain in ("csd", "binomial"):
        for v in gained:
            B.append(f"    wire signed [{TW - 1}:0] ge_{v} = {sext(v.upper(), IW, TW)};")
            B.append(f"    wire signed [{TW - 1}:0] gt_{v} = ge_{v} >>> csd_s;")
            B.append(f"    wire signed [{TW - 1}:0] gn_{v} = csd_neg ? A{v} - gt_{v} : A{v} + gt_{v};")
        mw = TW
        res = {v: f"A{v}" for v in gained}
    elif c.gain == "mult":
        kb = max(1, c.kmul.bit_length())
        PW = IW + kb
        mw = PW - c.kmul_frac
        for v in gained:
            B.append("    /* verilator lint_off UNUSEDSIGNAL */  // fraction bits of the product")
            B.append(f"    wire signed [{PW - 1}:0] gp_{v} = {sext(v.upper(), IW, PW)} * "
                     f"$signed({{{PW - kb}'d0, {kb}'d{c.kmul}}});")
            B.append(f"    wire signed [{PW - c.kmul_frac - 1}:0] gq_{v} = gp_{v}[{PW - 1}:{c.kmul_frac}];")
            B.append("    /* verilator lint_on UNUSEDSIGNAL */")
        # A holds the product's integer part after the GAIN cycle
        res = {v: f"A{v}" for v in gained}
        mw = TW
        assert PW - c.kmul_frac <= TW, "product does not fit the accumulator"
    else:
        mw = IW
        res = {v: v.upper() for v in gained}
    ow = c.out_width
    if c.mode == "cv":
        round_shift(B, res["x"], mw, G, ow, "rnd_mag", "rm", c.rounding)
        if c.AG > 0:
            round_shift(B, "Z", ZW, c.AG, c.AW, "rnd_ang", "ra", c.rounding)
        else:
            B.append(f"    wire [{c.AW - 1}:0] rnd_ang = Z;")
        outexpr = f"{{rnd_mag, zin ? {c.AW}'d0 : rnd_ang}}"
    elif c.mode == "cr":
        round_shift(B, res["x"], mw, G, ow, "rnd_x", "rx", c.rounding)
        round_shift(B, res["y"], mw, G, ow, "rnd_y", "ry", c.rounding)
        outexpr = "{rnd_x, rnd_y}"
    else:
        SW = clog2(G + W + 2) + 1
        B.append(f"    wire [{SW - 1}:0] h_sh = {SW}'d{G + 1} + {{{{{SW - KW}{{1'b0}}}}, hk}};")
        round_shift(B, res["x"], mw, "h_sh", ow, "rnd_r", "rr", c.rounding)
        outexpr = f"{{hzero ? {ow}'d0 : rnd_r, hok}}"
    L.extend(B)

    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append("            state <= S_IDLE;")
    L.append("            o_valid <= 1'b0;")
    L.append(f"            cnt <= {CW}'d0;")
    L.append("        end else begin")
    L.append("            if (o_valid && m_ready)")
    L.append("                o_valid <= 1'b0;")
    L.append("            case (state)")
    L.append("            S_IDLE: if (s_valid) begin")
    L.append(f"                cnt <= {CW}'d0;")
    if c.mode == "hv":
        L.append("                hu <= h_u;")
        L.append(f"                hv <= h_v[{W - 1}:0];")
        L.append(f"                hzero <= !h_ok || (h_v == {W + 1}'d0);")
        L.append("                hok <= h_ok;")
        L.append("                state <= S_PRE;")
    else:
        if c.mode == "cv":
            L.append(f"                zin <= (s_x == {W}'d0) && (s_y == {W}'d0);")
        L.append("                X <= pre_X;")
        L.append("                Y <= pre_Y;")
        L.append("                Z <= pre_Z;")
        L.append("                state <= S_ITER;")
    L.append("            end")
    if c.mode == "hv":
        L.append("            S_PRE: begin")
        L.append("                X <= h_x0;")
        L.append("                Y <= h_y0;")
        L.append("                hk <= h_k;")
        L.append("                state <= S_ITER;")
        L.append("            end")
    L.append("            S_ITER: begin")
    L.append("                X <= it_X;")
    L.append("                Y <= it_Y;")
    if has_z:
        L.append("                Z <= it_Z;")
    L.append(f"                if (cnt == {CW}'d{c.N - 1}) begin")
    L.append(f"                    cnt <= {CW}'d0;")
    for v in gained if ngain else []:
        L.append(f"                    A{v} <= {TW}'sd0;")
    L.append(f"                    state <= {'S_GAIN' if ngain else 'S_OUT'};")
    L.append("                end else")
    L.append(f"                    cnt <= cnt + {CW}'d1;")
    L.append("            end")
    if ngain:
        L.append("            S_GAIN: begin")
    if c.gain in ("csd", "binomial"):
        for v in gained:
            L.append(f"                A{v} <= gn_{v};")
        L.append(f"                if (cnt == {CW}'d{len(c.csd) - 1})")
        L.append("                    state <= S_OUT;")
        L.append("                else")
        L.append(f"                    cnt <= cnt + {CW}'d1;")
    elif c.gain == "mult":
        for v in gained:
            L.append(f"                A{v} <= {sext(f'gq_{v}', PW - c.kmul_frac, TW)};")
        L.append("                state <= S_OUT;")
    if ngain:
        L.append("            end")
    L.append("            S_OUT: if (!o_valid || m_ready) begin")
    L.append("                o_valid <= 1'b1;")
    L.append(f"                o_data <= {outexpr};")
    L.append("                state <= S_IDLE;")
    L.append("            end")
    L.append("            default: state <= S_IDLE;")
    L.append("            endcase")
    L.append("        end")
    L.append("    end")
    L.append("endmodule")
    L.append("`default_nettype wire")
    cycles = 1 + (1 if c.mode == "hv" else 0) + c.N + ngain + 1
    return "\n".join(L) + "\n", cycles
