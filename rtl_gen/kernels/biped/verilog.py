"""Pipelined biped leg IK (II = 1): the arithmetic of biped.py in hardware, bit-exact with
hls/kernels/kh_biped_ik.c.

kh_biped_<n>_leg (bare, one leg):
  st1 squares and l1 l2; the front-view vector (|y|, -z sgn y) and (-z, x)
  st2 q, c5, c6, A6          st3 reach test, u = A6 - c6, v = A6 + c6, 4 l1^2
  st4 M5 = 4 l1^2 q, bit lengths              st5 exponents e5, e6, e1, ex; D = u v
  st6 radicands D 4^e, scaled c5, c6 and integer vectors
  then two square-root pipelines (D 4^e5, D 4^e6) while the two integer vectors go through their
  CORDIC vectoring and wait; then the two square-root vectors through theirs; one final stage
  forms theta1, theta2 = pi - theta1, theta5 = a5 - ax, theta6, theta7 = pi - theta5 - theta6.
kh_biped_<n>_pipe: both legs (enable tied high: they run free) and the output FIFO whose credits
                  drive s_ready (credit_fifo); valid/ready with full backpressure.
"""
from __future__ import annotations

from ...hdl.module import end_module, module_header, priority_function, stream_ports
from ...hdl.pipeline import StallPipe, credit_fifo, valid_chain
from ...hdl.signal import clog2, sext, zext
from ...layout import layout as item_layout

from ..cordic import verilog as verilog_cordic
from . import isqrt as verilog_isqrt
from .arith import Biped



class _Widths:
    def __init__(self, b: Biped):
        WI, WL, Wn = b.WI, b.WL, b.Wn
        self.SQ = 2 * WI                     # x^2 (unsigned, < 2^(2WI-1)... fits 2WI)
        self.LL = 2 * WL                     # l^2, l1 l2
        self.Q = 2 * WI                      # q = x^2 + z^2 <= 2^(2WI-1)
        self.CW = max(2 * WI, 2 * WL) + 3    # c5, c6 signed
        self.AW6 = 2 * WL + 1                # A6 = 2 l1 l2
        self.UW = 2 * WL + 2                 # u, v when reachable (<= 2 A6)
        self.DW = 2 * self.UW                # D = u v
        self.M5W = (2 * WL + 2) + self.Q     # 4 l1^2 q
        self.VW = WI + 1                     # integer vector components
        self.CV = b.cv.W                     # CORDIC input width (norm_bits + 2)
        self.R = 2 * Wn                      # radicand bits
        self.EW = 8                          # signed exponents
        self.AF = b.AF
        self.AO = b.AF + 4                   # Q3.AF outputs
        self.AC = b.AF + 3                   # CORDIC angle outputs (Q2.AF)


def emit_leg(b: Biped, banner: str, cv_latency: int, sq_latency: int) -> tuple[str, int]:
    w = _Widths(b)
    WI, WL, Wn = b.WI, b.WL, b.Wn
    P = StallPipe()
    ports = ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid",
             f"input  wire [{WI - 1}:0] x", f"input  wire [{WI - 1}:0] y", f"input  wire [{WI - 1}:0] z",
             f"input  wire [{WL - 1}:0] l1", f"input  wire [{WL - 1}:0] l2", "output wire o_valid",
             f"output wire [{w.AO - 1}:0] th_front0", f"output wire [{w.AO - 1}:0] th_front1",
             f"output wire [{w.AO - 1}:0] th_side0", f"output wire [{w.AO - 1}:0] th_side1",
             f"output wire [{w.AO - 1}:0] th_side2", "output wire [3:0] flags"]
    body = P.body
    body += priority_function("bitlen_a6", w.AW6)
    # st5's offset o5 = ceil(M5W / 2) - ceil(bits of M5 / 2) straight from the encoder (encoder,
    # +1, shift and subtract in one stage were three carry chains in a row)
    h5max = (w.M5W + 1) // 2
    body += priority_function("o5_of_m5", w.M5W, lambda b: h5max - (b + 1) // 2)
    body += priority_function("bitlen_v", w.VW)
    # st1: exact squares and products; front-view and (-z, x) vectors
    P.wire(f"wire signed [{WI - 1}:0] xs = x;")
    P.wire(f"wire signed [{WI - 1}:0] ys = y;")
    P.wire(f"wire signed [{WI - 1}:0] zs = z;")
    P.wire(f"wire signed [{w.VW - 1}:0] xe = {sext('xs', WI, w.VW)};")
    P.wire(f"wire signed [{w.VW - 1}:0] ye = {sext('ys', WI, w.VW)};")
    P.wire(f"wire signed [{w.VW - 1}:0] ze = {sext('zs', WI, w.VW)};")
    P.wire("/* verilator lint_off UNUSEDSIGNAL */  // the squares' top bits are zero")
    P.wire(f"wire signed [{2 * w.VW - 1}:0] x2 = xe * xe;")
    P.wire(f"wire signed [{2 * w.VW - 1}:0] z2 = ze * ze;")
    P.wire("/* verilator lint_on UNUSEDSIGNAL */")
    P.reg("p1_x2", w.SQ, f"x2[{w.SQ - 1}:0]")
    P.reg("p1_z2", w.SQ, f"z2[{w.SQ - 1}:0]")
    P.reg("p1_L1", w.LL, f"{zext('l1', WL, w.LL)} * {zext('l1', WL, w.LL)}")
    P.reg("p1_L2", w.LL, f"{zext('l2', WL, w.LL)} * {zext('l2', WL, w.LL)}")
    P.reg("p1_P12", w.LL, f"{zext('l1', WL, w.LL)} * {zext('l2', WL, w.LL)}")
    P.reg("p1_fsing", 1, f"(y == {WI}'d0) && (z == {WI}'d0)")
    P.reg("p1_lz", 1, f"(l1 == {WL}'d0) || (l2 == {WL}'d0)")
    P.reg("p1_va", w.VW, "ye[" + str(w.VW - 1) + "] ? -ye : ye", signed=True)   # |y|
    P.reg("p1_vb", w.VW, "ye[" + str(w.VW - 1) + "] ? ze : -ze", signed=True)   # -z sgn y
    P.reg("p1_xa", w.VW, "-ze", signed=True)
    P.reg("p1_xb", w.VW, "xe", signed=True)
    # st2: q and the sums of squares that c5, c6, u and v need, so that st3 forms each of them
    # with one adder (q + L1 - L2 after q = x^2 + z^2 is three carry chains in a row):
    # c5 = q + (L1 - L2), c6 = q - (L1 + L2), u = A6 - c6 = (L1 + L2 + A6) - q,
    # v = A6 + c6 = q - (L1 + L2 - A6), with A6 = 2 l1 l2
    XW = w.CW + 1
    P.wire(f"wire [{XW - 1}:0] ls_e = {zext('p1_L1', w.LL, XW)} + {zext('p1_L2', w.LL, XW)};")
    P.wire(f"wire [{XW - 1}:0] a6_e = {{{zext('p1_P12', w.LL, XW - 1)}, 1'b0}};")
    P.reg("p2_q", w.Q, f"{zext('p1_x2', w.SQ, w.Q)} + {zext('p1_z2', w.SQ, w.Q)}")  # < 2^(2 WI - 1)
    P.reg("p2_ld", XW, f"{zext('p1_L1', w.LL, XW)} - {zext('p1_L2', w.LL, XW)}", signed=True)
    P.reg("p2_ls", XW, "ls_e", signed=True)
    P.reg("p2_sp", XW, "ls_e + a6_e", signed=True)
    P.reg("p2_sm", XW, "ls_e - a6_e", signed=True)
    P.reg("p2_A6", w.AW6, "{p1_P12, 1'b0}")
    P.reg("p2_L1", w.LL, "p1_L1")
    for n in ("fsing", "lz"):
        P.reg(f"p2_{n}", 1, f"p1_{n}")
    for n in ("va", "vb", "xa", "xb"):
        P.reg(f"p2_{n}", w.VW, f"p1_{n}", signed=True)
    # st3: reach test and the factors of D; 4 l1^2
    # st3: c5, c6, and the reach test. c6 > A6 <=> u < 0 and -c6 > A6 <=> v < 0, one bit wider
    # than c6 so that neither wraps: the reach test is the signs of the adders that make D's
    # factors. The signs are registered here and combined in st4 (negation, two compares, OR and
    # AND in one stage were the core's critical path, 126 MHz on ECP5)
    P.wire(f"wire signed [{XW - 1}:0] qx = {zext('p2_q', w.Q, XW)};")
    P.wire("/* verilator lint_off UNUSEDSIGNAL */  // c5, c6 fit CW bits; u, v < 2^UW whenever they are used")
    P.wire(f"wire signed [{XW - 1}:0] c5_e = qx + p2_ld;")
    P.wire(f"wire signed [{XW - 1}:0] c6_e = qx - p2_ls;")
    P.wire(f"wire signed [{XW - 1}:0] u_e = p2_sp - qx;")
    P.wire(f"wire signed [{XW - 1}:0] v_e = qx - p2_sm;")
    P.wire("/* verilator lint_on UNUSEDSIGNAL */")
    P.reg("p3_c5", w.CW, f"c5_e[{w.CW - 1}:0]", signed=True)
    P.reg("p3_c6", w.CW, f"c6_e[{w.CW - 1}:0]", signed=True)
    P.reg("p3_u", w.UW, f"u_e[{w.UW - 1}:0]")
    P.reg("p3_v", w.UW, f"v_e[{w.UW - 1}:0]")
    P.reg("p3_L14", w.LL + 2, "{p2_L1, 2'b00}")
    P.reg("p3_qz", 1, f"p2_q == {w.Q}'d0")
    P.reg("p3_uneg", 1, f"u_e[{XW - 1}]")
    P.reg("p3_vneg", 1, f"v_e[{XW - 1}]")
    P.reg("p3_lz", 1, "p2_lz")
    for n in ("q", "A6", "fsing"):
        wd = {"q": w.Q, "A6": w.AW6, "fsing": 1}[n]
        P.reg(f"p3_{n}", wd, f"p2_{n}")
    for n in ("va", "vb", "xa", "xb"):
        P.reg(f"p3_{n}", w.VW, f"p2_{n}", signed=True)
        # magnitudes one stage ahead of their bit lengths: negation, compare and priority
        # encoder in one stage were the core's critical path (107.8 MHz on ECP5)
        P.reg(f"p3_m{n}", w.VW, f"p2_{n}[{w.VW - 1}] ? -p2_{n} : p2_{n}")
    # st4: M5 = 4 l1^2 q (|(s, c5)|^2), bit lengths; u and v once more, for D in st5
    # (D is first used in st6; its factors' copies can sit by the multiplier, whose unregistered
    # path from the adders of st3 across the die limited the core to 125 MHz on ECP5)
    P.reg("p4_u", w.UW, "p3_u")
    P.reg("p4_v", w.UW, "p3_v")
    P.reg("p4_M5", w.M5W, f"{zext('p3_L14', w.LL + 2, w.M5W)} * {zext('p3_q', w.Q, w.M5W)}")
    KW6, KWV, KW5 = clog2(w.AW6 + 1), clog2(w.VW + 1), clog2(w.M5W + 1)
    # bits of max(|a|, |b|) = max(bits of |a|, bits of |b|): two encoders side by side, then a
    # compare of two short counts instead of a compare of the words before one encoder
    for n in ("va", "vb", "xa", "xb"):
        P.wire(f"wire [{KWV - 1}:0] k{n} = bitlen_v(p3_m{n});")
    P.reg("p4_b6", KW6, "bitlen_a6(p3_A6)")
    P.reg("p4_b1", KWV, "kva > kvb ? kva : kvb")
    P.reg("p4_bx", KWV, "kxa > kxb ? kxa : kxb")
    P.wire("wire unreach = p3_qz || p3_uneg || p3_vneg;")
    P.reg("p4_unreach", 1, "unreach")
    P.reg("p4_degen", 1, "!unreach && p3_lz")
    for n, wd, sg in (("c5", w.CW, True), ("c6", w.CW, True), ("fsing", 1, False)):
        P.reg(f"p4_{n}", wd, f"p3_{n}", signed=sg)
    for n in ("va", "vb", "xa", "xb"):
        P.reg(f"p4_{n}", w.VW, f"p3_{n}", signed=True)
    # st5: exponents e = norm_bits - (bits of the vector's length), kept as offsets o = e - e_min
    # from their smallest possible value, so that st6 shifts by a constant (wiring) and then by
    # a small variable amount: fewer barrel-shifter levels than a signed shift by e
    EW = w.EW
    emin = {"5": Wn - h5max, "6": Wn - w.AW6, "1": Wn - w.VW, "x": Wn - w.VW}
    omax = {"5": h5max, "6": w.AW6, "1": w.VW, "x": w.VW}
    OW = {k: clog2(v + 1) for k, v in omax.items()}
    P.reg("p5_o5", OW["5"], "o5_of_m5(p4_M5)")
    for k, bits, bw in (("6", "p4_b6", KW6), ("1", "p4_b1", KWV), ("x", "p4_bx", KWV)):
        ow = OW[k]
        P.wire(f"wire [{max(ow, bw)}:0] o{k}_e = {max(ow, bw) + 1}'d{omax[k]} - {zext(bits, bw, max(ow, bw) + 1)};")
        P.wire("/* verilator lint_off UNUSEDSIGNAL */")
        P.wire(f"wire [{max(ow, bw)}:0] o{k}_w = o{k}_e;")
        P.wire("/* verilator lint_on UNUSEDSIGNAL */")
        P.reg(f"p5_o{k}", ow, f"o{k}_w[{ow - 1}:0]")
    P.reg("p5_D", w.DW, f"{zext('p4_u', w.UW, w.DW)} * {zext('p4_v', w.UW, w.DW)}")
    for n, wd, sg in (("c5", w.CW, True), ("c6", w.CW, True), ("fsing", 1, False),
                      ("unreach", 1, False), ("degen", 1, False)):
        P.reg(f"p5_{n}", wd, f"p4_{n}", signed=sg)
    for n in ("va", "vb", "xa", "xb"):
        P.reg(f"p5_{n}", w.VW, f"p4_{n}", signed=True)
    # st6: scale by 2^e (radicand by 4^e); e < 0 shifts right, floor, as the model does
    for k in ("5", "6"):
        em, ow, om = emin[k], OW[k], omax[k]
        TW = w.DW + 2 * om + max(0, 2 * em) + 1
        P.wire("/* verilator lint_off UNUSEDSIGNAL */  // bits above the radicand are zero")
        if em >= 0:
            P.wire(f"wire [{TW - 1}:0] rt{k} = {{{zext('p5_D', w.DW, TW - 2 * em)}, {2 * em}'d0}} << {{p5_o{k}, 1'b0}};" if em else
                   f"wire [{TW - 1}:0] rt{k} = {zext('p5_D', w.DW, TW)} << {{p5_o{k}, 1'b0}};")
            P.wire(f"wire [{w.R - 1}:0] rs{k} = rt{k}[{w.R - 1}:0];")
        else:
            P.wire(f"wire [{TW - 1}:0] rt{k} = {zext('p5_D', w.DW, TW)} << {{p5_o{k}, 1'b0}};")
            P.wire(f"wire [{w.R - 1}:0] rs{k} = rt{k}[{w.R - 1 - 2 * em}:{-2 * em}];")
        CT = w.CW + om + max(0, em) + 1
        P.wire(f"wire signed [{CT - 1}:0] ct{k} = {sext(f'p5_c{k}', w.CW, CT)} <<< {em if em > 0 else 0};")
        P.wire(f"wire signed [{CT - 1}:0] cu{k} = ct{k} <<< p5_o{k};")
        if em >= 0:
            P.wire(f"wire signed [{w.CV - 1}:0] cs{k} = cu{k}[{w.CV - 1}:0];")
        else:
            P.wire(f"wire signed [{w.CV - 1}:0] cs{k} = cu{k}[{w.CV - 1 - em}:{-em}];")
        P.wire("/* verilator lint_on UNUSEDSIGNAL */")
        P.reg(f"p6_rad{k}", w.R, f"rs{k}")
        P.reg(f"p6_c{k}", w.CV, f"cs{k}", signed=True)
    for n, k in (("va", "1"), ("vb", "1"), ("xa", "x"), ("xb", "x")):
        em = emin[k]
        P.wire(f"wire signed [{w.CV - 1}:0] {n}_x = {sext(f'p5_{n}', w.VW, w.CV)} <<< {em};")
        P.reg(f"p6_{n}", w.CV, f"{n}_x <<< p5_o{k}", signed=True)
    for n in ("fsing", "unreach", "degen"):
        P.reg(f"p6_{n}", 1, f"p5_{n}")
    n_front = 6
    # square roots (c5, c6 and the flags ride along), integer vectors in parallel
    H = w.R // 2
    ins = []
    ins.append(f"    wire q5_valid, q6_valid;")
    ins.append(f"    wire [{H}:0] s5, s6;")
    ins.append(f"    wire [{w.CV - 1}:0] q5_c;")
    ins.append(f"    wire [{w.CV + 2}:0] q6_side;")
    ins.append(f"    kh_isqrt_{b.name}_c5_core sq5 (.clk(clk), .rst(rst), .en(en), .i_valid(v[{n_front - 1}]), "
               f".rad(p6_rad5), .side(p6_c5), .o_valid(q5_valid), .root(s5), .o_side(q5_c));")
    ins.append(f"    kh_isqrt_{b.name}_c6_core sq6 (.clk(clk), .rst(rst), .en(en), .i_valid(v[{n_front - 1}]), "
               f".rad(p6_rad6), .side({{p6_c6, p6_fsing, p6_unreach, p6_degen}}), .o_valid(q6_valid), "
               f".root(s6), .o_side(q6_side));")
    cvm = f"kh_cordic_{b.cv.name}_core"
    ins.append(f"    wire [{w.AC - 1}:0] a1, ax, a5, a6;")
    ins.append("    /* verilator lint_off UNUSEDSIGNAL */  // magnitudes and early valids are not needed")
    ins.append(f"    wire [{b.cv.out_width - 1}:0] m1, mx, m5, m6;")
    ins.append("    wire c1_valid, cx_valid, c6_valid, q6v_unused;")
    ins.append("    /* verilator lint_on UNUSEDSIGNAL */")
    ins.append("    wire c5_valid;")
    ins.append(f"    {cvm} cv1 (.clk(clk), .rst(rst), .en(en), .i_valid(v[{n_front - 1}]), .s_x(p6_va), "
               ".s_y(p6_vb), .o_valid(c1_valid), .m_mag(m1), .m_ang(a1));")
    ins.append(f"    {cvm} cvx (.clk(clk), .rst(rst), .en(en), .i_valid(v[{n_front - 1}]), .s_x(p6_xa), "
               ".s_y(p6_xb), .o_valid(cx_valid), .m_mag(mx), .m_ang(ax));")
    ins.append(f"    wire [{w.CV - 1}:0] s5x = {zext('s5', H + 1, w.CV)};")
    ins.append(f"    wire [{w.CV - 1}:0] s6x = {zext('s6', H + 1, w.CV)};")
    ins.append(f"    wire [{w.CV - 1}:0] q6_c = q6_side[{w.CV + 2}:3];")
    ins.append("    assign q6v_unused = q6_valid;")
    ins.append(f"    {cvm} cv5 (.clk(clk), .rst(rst), .en(en), .i_valid(q5_valid), .s_x(s5x), "
               ".s_y(q5_c), .o_valid(c5_valid), .m_mag(m5), .m_ang(a5));")
    ins.append(f"    {cvm} cv6 (.clk(clk), .rst(rst), .en(en), .i_valid(q5_valid), .s_x(q6_c), "
               ".s_y(s6x), .o_valid(c6_valid), .m_mag(m6), .m_ang(a6));")
    # the integer vectors' angles wait for the square roots; the flags wait for the CORDIC
    a1d = P.delay("a1w", w.AC, "a1", sq_latency)
    axd = P.delay("axw", w.AC, "ax", sq_latency)
    fl = P.delay("flw", 3, "q6_side[2:0]", cv_latency)
    # final stage
    PI = b.pi_q
    P.wire(f"wire signed [{w.AO - 1}:0] fa1 = {sext(a1d, w.AC, w.AO)};")
    P.wire(f"wire signed [{w.AO - 1}:0] fax = {sext(axd, w.AC, w.AO)};")
    P.wire(f"wire signed [{w.AO - 1}:0] fa5 = {sext('a5', w.AC, w.AO)};")
    P.wire(f"wire signed [{w.AO - 1}:0] fa6 = {sext('a6', w.AC, w.AO)};")
    P.wire(f"wire signed [{w.AO - 1}:0] th5 = fa5 - fax;")
    P.wire(f"wire f_sing = {fl}[2];")
    P.wire(f"wire f_unr = {fl}[1];")
    P.wire(f"wire f_deg = {fl}[0];")
    P.wire("wire side_ok = !f_unr && !f_deg;")
    z = f"{w.AO}'sd0"
    P.reg("o_f0", w.AO, f"f_sing ? {z} : fa1", signed=True)
    P.reg("o_f1", w.AO, f"f_sing ? {z} : {w.AO}'sd{PI} - fa1", signed=True)
    P.reg("o_s0", w.AO, f"side_ok ? th5 : {z}", signed=True)
    P.reg("o_s1", w.AO, f"side_ok ? fa6 : {z}", signed=True)
    # pi - th5 - th6 as (pi - a5) + (ax - a6): two carry chains in a row instead of three; the
    # same bits, all of it modulo 2^AO
    P.wire(f"wire signed [{w.AO - 1}:0] t5 = {w.AO}'sd{PI} - fa5;")
    P.wire(f"wire signed [{w.AO - 1}:0] t6 = fax - fa6;")
    P.reg("o_s2", w.AO, f"side_ok ? t5 + t6 : {z}", signed=True)
    P.reg("o_flags", 4, "{f_deg, f_unr, f_sing, 1'b0}")
    L = module_header(f"kh_biped_{b.name}_leg", banner, ports)
    L += valid_chain(n_front)
    L += P.decls()
    L.append("    reg vf;")
    L += P.body
    L += ins
    L += P.always()
    L += ["    always @(posedge clk) begin", "        if (rst)", "            vf <= 1'b0;",
          "        else if (en)", "            vf <= c5_valid;", "    end"]
    L += ["    assign o_valid = vf;", "    assign th_front0 = o_f0;", "    assign th_front1 = o_f1;",
          "    assign th_side0 = o_s0;", "    assign th_side1 = o_s1;", "    assign th_side2 = o_s2;",
          "    assign flags = o_flags;"]
    L += end_module()
    return "\n".join(L) + "\n", n_front + sq_latency + cv_latency + 1


def _top_ports(b: Biped) -> tuple[list[str], list[str]]:
    """Ports of both kernel variants (the same, so that one cosimulation drives either) and the
    names of the ten angle outputs."""
    names = [n for n, _ in top_outputs(b)][:10]
    return stream_ports(top_inputs(b), top_outputs(b)), names


LAYOUT = item_layout("biped")


def layout_params(b: Biped) -> dict:
    return {"in_width": b.WI, "len_width": b.WL, "angle_frac": b.AF}


def top_inputs(b: Biped) -> list:
    return LAYOUT.ports(layout_params(b))[0]


def top_outputs(b: Biped) -> list:
    return LAYOUT.ports(layout_params(b))[1]


def emit_top(b: Biped, banner: str, leg_latency: int) -> tuple[str, int]:
    w = _Widths(b)
    WI, WL = b.WI, b.WL
    legs = (("r", 1), ("l", 3))
    ports, names = _top_ports(b)
    L = module_header(f"kh_biped_{b.name}_pipe", banner, ports)
    OB = 10 * w.AO + 8
    cat = "{r_f0, r_f1, l_f0, l_f1, r_s0, r_s1, r_s2, l_s0, l_s1, l_s2, r_flags, l_flags}"
    outs = "{" + ", ".join(names) + ", m_flags_r, m_flags_l}"
    fifo, latency = credit_fifo(OB, leg_latency, "leg_valid", "leg_data", outs)
    L += fifo
    L.append("    wire leg_valid, leg_valid_l_unused;")
    for s, _ in legs:
        L.append(f"    wire [{w.AO - 1}:0] {s}_f0, {s}_f1, {s}_s0, {s}_s1, {s}_s2;")
        L.append(f"    wire [3:0] {s}_flags;")
    for s, _ in legs:
        ov = "leg_valid" if s == "r" else "leg_valid_l"
        L.append(f"    kh_biped_{b.name}_leg leg_{s} (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), "
                 f".x(s_x{s}), .y(s_y{s}), .z(s_z{s}), .l1(s_l1{s}), .l2(s_l2{s}), .o_valid({ov}), "
                 f".th_front0({s}_f0), .th_front1({s}_f1), .th_side0({s}_s0), .th_side1({s}_s1), "
                 f".th_side2({s}_s2), .flags({s}_flags));")
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // both legs run in lock step")
    L.append("    wire leg_valid_l;")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append("    assign leg_valid_l_unused = leg_valid_l;")
    # theta1..10: r front (1, 2), l front (3, 4), r side (5, 6, 7), l side (8, 9, 10)
    L.append(f"    wire [{OB - 1}:0] leg_data = {cat};")
    L += end_module()
    return "\n".join(L) + "\n", latency


def emit_all(b: Biped, banner: str):
    """The modules of the pipelined and of the folded kernel ({file name: text} each), the
    pipelined latency and the folded cycles per solution."""
    cvt, cv_lat = verilog_cordic.emit_pipelined(b.cv, banner, bare=True)
    sq5, sq_lat = verilog_isqrt.emit_core(f"kh_isqrt_{b.name}_c5_core", 2 * b.Wn, b.cv.W, banner)
    sq6, _ = verilog_isqrt.emit_core(f"kh_isqrt_{b.name}_c6_core", 2 * b.Wn, b.cv.W + 3, banner)
    leg, leg_lat = emit_leg(b, banner, cv_lat, sq_lat)
    top, lat = emit_top(b, banner, leg_lat)
    cvf, cvf_cycles = verilog_cordic.emit_folded(b.cv, banner)
    fold, fold_cycles = emit_fold(b, banner, cvf_cycles)
    pipe_files = {f"kh_cordic_{b.cv.name}_core.v": cvt, f"kh_isqrt_{b.name}_c5_core.v": sq5,
                  f"kh_isqrt_{b.name}_c6_core.v": sq6, f"kh_biped_{b.name}_leg.v": leg,
                  f"kh_biped_{b.name}_pipe.v": top}
    fold_files = {f"kh_cordic_{b.cv.name}_fold.v": cvf, f"kh_biped_{b.name}_fold.v": fold}
    return pipe_files, fold_files, lat, fold_cycles


# ------------------------------------------------------------------------------------------------
# Folded (hardware-sharing) variant: one sequential multiplier, one sequential square root and one
# folded CORDIC, shared by every product, root and vectoring of both legs under a micro-program.
# ------------------------------------------------------------------------------------------------

def emit_fold(b: Biped, banner: str, cv_fold_cycles: int) -> tuple[str, int]:
    w = _Widths(b)
    WI, WL, Wn, EW = b.WI, b.WL, b.Wn, w.EW
    MW = max(WI, WL, w.UW, w.LL + 2, w.Q)
    H, R = Wn, 2 * Wn
    XW = max(w.DW, R) + 1
    CX = max(w.CW, w.CV) + 1
    KW6, KWV, KW5 = clog2(w.AW6 + 1), clog2(w.VW + 1), clog2(w.M5W + 1)
    ports, names = _top_ports(b)

    # micro-program of one leg: (kind, args)
    prog = [("mul", "x2", "ax_u", "ax_u"), ("mul", "z2", "az_u", "az_u"), ("mul", "L1", "l1_u", "l1_u"),
            ("mul", "L2", "l2_u", "l2_u"), ("mul", "P12", "l1_u", "l2_u"), ("alu", 1), ("alu", 2),
            ("mul", "D", "u_m", "v_m"), ("mul", "M5", "l14_m", "q_m"), ("alu", 3), ("alu", 4),
            ("sqrt", "s5", "rad5"), ("sqrt", "s6", "rad6"),
            ("cv", "a1", "va", "vb"), ("cv", "ax", "xa", "xb"), ("cv", "a5", "s5x", "c5s"),
            ("cv", "a6", "c6s", "s6x"), ("alu", 5)]
    NP = len(prog)
    PCW = clog2(NP + 1)
    regs = {  # name: (width, signed)
        "x2": (2 * MW, False), "z2": (2 * MW, False), "L1": (2 * MW, False), "L2": (2 * MW, False),
        "P12": (2 * MW, False), "D": (2 * MW, False), "M5": (2 * MW, False),
        "q": (w.Q, False), "c5": (w.CW, True), "c6": (w.CW, True), "A6": (w.AW6, False),
        "u": (w.UW, False), "v": (w.UW, False), "l14": (w.LL + 2, False),
        "fsing": (1, False), "lz": (1, False), "unreach": (1, False), "degen": (1, False),
        "va": (w.CV, True), "vb": (w.CV, True), "xa": (w.CV, True), "xb": (w.CV, True),
        "e5": (EW, True), "e6": (EW, True), "e1": (EW, True), "ex": (EW, True),
        "rad5": (R, False), "rad6": (R, False), "c5s": (w.CV, True), "c6s": (w.CV, True),
        "s5": (H + 1, False), "s6": (H + 1, False),
        "a1": (w.AC, True), "ax": (w.AC, True), "a5": (w.AC, True), "a6": (w.AC, True)}
    L = module_header(f"kh_biped_{b.name}_fold", banner, ports)
    L.append("    localparam [1:0] S_IDLE = 2'd0, S_RUN = 2'd1, S_OUT = 2'd2;")
    L.append("    reg [1:0] state;")
    L.append(f"    reg [{PCW - 1}:0] pc;")
    L.append("    reg phase, leg;")
    for s in "rl":
        L.append(f"    reg [{WI - 1}:0] i{s}_x, i{s}_y, i{s}_z;")
        L.append(f"    reg [{WL - 1}:0] i{s}_l1, i{s}_l2;")
        L.append(f"    reg [{w.AO - 1}:0] {s}_f0, {s}_f1, {s}_s0, {s}_s1, {s}_s2;")
        L.append(f"    reg [3:0] {s}_fl;")
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // products keep their full width")
    for n, (wd, sg) in regs.items():
        L.append(f"    reg {'signed ' if sg else ''}[{wd - 1}:0] w_{n};" if wd > 1 else f"    reg w_{n};")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    OB = 10 * w.AO + 8
    L.append("    reg o_valid;")
    L.append(f"    reg [{OB - 1}:0] o_data;")
    L.append("    assign s_ready = (state == S_IDLE);")
    L.append("    assign m_valid = o_valid;")
    L.append("    assign {" + ", ".join(names) + ", m_flags_r, m_flags_l} = o_data;")
    L += priority_function("bitlen_a6", w.AW6)
    L += priority_function("bitlen_m5", w.M5W)
    L += priority_function("bitlen_v", w.VW)
    # the current leg's inputs
    for n, wd in (("x", WI), ("y", WI), ("z", WI), ("l1", WL), ("l2", WL)):
        L.append(f"    wire [{wd - 1}:0] c_{n} = leg ? il_{n} : ir_{n};")
    L.append(f"    wire signed [{w.VW - 1}:0] xe = {sext('c_x', WI, w.VW)};")
    L.append(f"    wire signed [{w.VW - 1}:0] ye = {sext('c_y', WI, w.VW)};")
    L.append(f"    wire signed [{w.VW - 1}:0] ze = {sext('c_z', WI, w.VW)};")
    L.append(f"    wire [{w.VW - 1}:0] xm = xe[{w.VW - 1}] ? -xe : xe;")
    L.append(f"    wire [{w.VW - 1}:0] zm = ze[{w.VW - 1}] ? -ze : ze;")
    L.append(f"    wire [{MW - 1}:0] ax_u = {zext('xm', w.VW, MW)};")
    L.append(f"    wire [{MW - 1}:0] az_u = {zext('zm', w.VW, MW)};")
    L.append(f"    wire [{MW - 1}:0] l1_u = {zext('c_l1', WL, MW)};")
    L.append(f"    wire [{MW - 1}:0] l2_u = {zext('c_l2', WL, MW)};")
    L.append(f"    wire [{MW - 1}:0] u_m = {zext('w_u', w.UW, MW)};")
    L.append(f"    wire [{MW - 1}:0] v_m = {zext('w_v', w.UW, MW)};")
    L.append(f"    wire [{MW - 1}:0] l14_m = {zext('w_l14', w.LL + 2, MW)};")
    L.append(f"    wire [{MW - 1}:0] q_m = {zext('w_q', w.Q, MW)};")
    L.append(f"    wire [{w.CV - 1}:0] s5x = {zext('w_s5', H + 1, w.CV)};")
    L.append(f"    wire [{w.CV - 1}:0] s6x = {zext('w_s6', H + 1, w.CV)};")
    # ALU 1: q, c5, c6, A6 and the integer vectors
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // wide intermediates")
    L.append(f"    wire [{w.CW - 1}:0] q_e = {zext(f'w_x2[{w.SQ - 1}:0]', w.SQ, w.CW)} + {zext(f'w_z2[{w.SQ - 1}:0]', w.SQ, w.CW)};")
    L.append(f"    wire [{w.CW - 1}:0] L1e = {zext(f'w_L1[{w.LL - 1}:0]', w.LL, w.CW)};")
    L.append(f"    wire [{w.CW - 1}:0] L2e = {zext(f'w_L2[{w.LL - 1}:0]', w.LL, w.CW)};")
    L.append(f"    wire signed [{w.CW - 1}:0] a6s = {zext('w_A6', w.AW6, w.CW)};")
    L.append(f"    wire [{w.CW - 1}:0] u_e = a6s - w_c6;")
    L.append(f"    wire [{w.CW - 1}:0] v_e = a6s + w_c6;")
    L.append(f"    wire [{KW5 - 1}:0] b5 = bitlen_m5(w_M5[{w.M5W - 1}:0]);")
    L.append(f"    wire [{KW5 - 1}:0] b5h = (b5 + {KW5}'d1) >> 1;")
    L.append(f"    wire [{w.CV - 1}:0] mva = w_va[{w.CV - 1}] ? -w_va : w_va;")
    L.append(f"    wire [{w.CV - 1}:0] mvb = w_vb[{w.CV - 1}] ? -w_vb : w_vb;")
    L.append(f"    wire [{w.CV - 1}:0] mxa = w_xa[{w.CV - 1}] ? -w_xa : w_xa;")
    L.append(f"    wire [{w.CV - 1}:0] mxb = w_xb[{w.CV - 1}] ? -w_xb : w_xb;")
    L.append(f"    wire [{w.VW - 1}:0] m1 = mva > mvb ? mva[{w.VW - 1}:0] : mvb[{w.VW - 1}:0];")
    L.append(f"    wire [{w.VW - 1}:0] mx = mxa > mxb ? mxa[{w.VW - 1}:0] : mxb[{w.VW - 1}:0];")
    L.append(f"    wire [{XW - 1}:0] dx = {zext(f'w_D[{w.DW - 1}:0]', w.DW, XW)};")
    for k in ("5", "6"):
        L.append(f"    wire [{EW - 1}:0] ne{k} = -w_e{k};")
        L.append(f"    wire [{XW - 1}:0] rs{k} = w_e{k}[{EW - 1}] ? (dx >> {{ne{k}, 1'b0}}) : (dx << {{w_e{k}, 1'b0}});")
        L.append(f"    wire signed [{CX - 1}:0] cx{k} = {sext(f'w_c{k}', w.CW, CX)};")
        L.append(f"    wire signed [{CX - 1}:0] cs{k} = w_e{k}[{EW - 1}] ? (cx{k} >>> ne{k}) : (cx{k} <<< w_e{k});")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append(f"    wire signed [{w.AO - 1}:0] fa1 = {sext('w_a1', w.AC, w.AO)};")
    L.append(f"    wire signed [{w.AO - 1}:0] fax = {sext('w_ax', w.AC, w.AO)};")
    L.append(f"    wire signed [{w.AO - 1}:0] fa5 = {sext('w_a5', w.AC, w.AO)};")
    L.append(f"    wire signed [{w.AO - 1}:0] fa6 = {sext('w_a6', w.AC, w.AO)};")
    L.append(f"    wire signed [{w.AO - 1}:0] th5 = fa5 - fax;")
    L.append("    wire side_ok = !w_unreach && !w_degen;")
    z = f"{w.AO}'sd0"
    # shared sequential multiplier (right-shift, radix 2) and square root (restoring)
    MCW = clog2(MW + 1)
    QCW = clog2(H + 1)
    L.append(f"    reg [{MW - 1}:0] mA, mB;")
    L.append(f"    reg [{2 * MW - 1}:0] mP;")
    L.append(f"    reg [{MCW - 1}:0] mcnt;")
    L.append(f"    wire [{MW}:0] msum = {{1'b0, mP[{2 * MW - 1}:{MW}]}} + (mB[0] ? {{1'b0, mA}} : {MW + 1}'d0);")
    L.append(f"    reg [{R - 1}:0] qN;")
    L.append(f"    reg [{H + 1}:0] qRem;")
    L.append(f"    reg [{H - 1}:0] qRoot;")
    L.append(f"    reg [{QCW - 1}:0] qcnt;")
    L.append(f"    wire [{H + 1}:0] q_in = {{qRem[{H - 1}:0], qN[{R - 1}:{R - 2}]}};")
    L.append(f"    wire [{H + 1}:0] q_tr = {{qRoot, 2'b01}};")
    L.append("    wire q_ge = q_in >= q_tr;")
    L.append(f"    wire [{H}:0] q_res = {{1'b0, qRoot}} + {{{H}'d0, qRem > {{2'b00, qRoot}}}};")
    # the shared folded CORDIC
    cvm = f"kh_cordic_{b.cv.name}_fold"
    L.append(f"    reg [{w.CV - 1}:0] cv_x, cv_y;")
    L.append("    wire cv_s_valid = (state == S_RUN) && !phase && op_is_cv;")
    L.append("    wire cv_s_ready, cv_m_valid;")
    L.append("    wire cv_m_ready = (state == S_RUN) && phase && op_is_cv;")
    L.append("    /* verilator lint_off UNUSEDSIGNAL */")
    L.append(f"    wire [{b.cv.out_width - 1}:0] cv_mag;")
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append(f"    wire [{w.AC - 1}:0] cv_ang;")
    L.append(f"    {cvm} cv (.clk(clk), .rst(rst), .s_valid(cv_s_valid), .s_ready(cv_s_ready), .s_x(cv_x), "
             ".s_y(cv_y), .m_valid(cv_m_valid), .m_ready(cv_m_ready), .m_mag(cv_mag), .m_ang(cv_ang));")
    cv_pcs = [i for i, op in enumerate(prog) if op[0] == "cv"]
    L.append("    wire op_is_cv = " + " || ".join(f"(pc == {PCW}'d{i})" for i in cv_pcs) + ";")
    # operand loads for the cv ops happen combinationally from the registers of the op
    L.append("    always @(*) begin")
    L.append(f"        cv_x = {w.CV}'d0;")
    L.append(f"        cv_y = {w.CV}'d0;")
    L.append("        case (pc)")
    for i, op in enumerate(prog):
        if op[0] == "cv":
            xs = op[2] if op[2].endswith("x") and op[2] in ("s5x", "s6x") else f"w_{op[2]}"
            ys = op[3] if op[3] in ("s5x", "s6x") else f"w_{op[3]}"
            L.append(f"            {PCW}'d{i}: begin cv_x = {xs}; cv_y = {ys}; end")
    L.append("            default: ;")
    L.append("        endcase")
    L.append("    end")
    # the sequencer
    A = []  # lines of the always block
    A.append("    always @(posedge clk) begin")
    A.append("        if (rst) begin")
    A.append("            state <= S_IDLE;")
    A.append("            o_valid <= 1'b0;")
    A.append(f"            pc <= {PCW}'d0;")
    A.append("            phase <= 1'b0;")
    A.append("            leg <= 1'b0;")
    A.append(f"            mcnt <= {MCW}'d0;")
    A.append(f"            qcnt <= {QCW}'d0;")
    A.append("        end else begin")
    A.append("            if (o_valid && m_ready)")
    A.append("                o_valid <= 1'b0;")
    A.append(f"            if (mcnt != {MCW}'d0) begin")
    A.append(f"                mP <= {{msum, mP[{MW - 1}:1]}};")
    A.append("                mB <= mB >> 1;")
    A.append(f"                mcnt <= mcnt - {MCW}'d1;")
    A.append("            end")
    A.append(f"            if (qcnt != {QCW}'d0) begin")
    A.append("                qRem <= q_ge ? q_in - q_tr : q_in;")
    A.append(f"                qRoot <= {{qRoot[{H - 2}:0], q_ge}};")
    A.append("                qN <= qN << 2;")
    A.append(f"                qcnt <= qcnt - {QCW}'d1;")
    A.append("            end")
    A.append("            case (state)")
    A.append("            S_IDLE: if (s_valid) begin")
    for s in "rl":
        for n in ("x", "y", "z", "l1", "l2"):
            A.append(f"                i{s}_{n} <= s_{n}{s};")
    A.append("                leg <= 1'b0;")
    A.append(f"                pc <= {PCW}'d0;")
    A.append("                phase <= 1'b0;")
    A.append("                state <= S_RUN;")
    A.append("            end")
    A.append("            S_RUN: begin")
    A.append("                case (pc)")
    nxt = f"pc <= pc + {PCW}'d1;"
    for i, op in enumerate(prog):
        A.append(f"                {PCW}'d{i}: begin")
        if op[0] == "mul":
            _, dst, a, bb = op
            A.append("                    if (!phase) begin")
            A.append(f"                        mA <= {a}; mB <= {bb}; mP <= {2 * MW}'d0; mcnt <= {MCW}'d{MW};")
            A.append("                        phase <= 1'b1;")
            A.append(f"                    end else if (mcnt == {MCW}'d0) begin")
            A.append(f"                        w_{dst} <= mP; phase <= 1'b0; {nxt}")
            A.append("                    end")
        elif op[0] == "sqrt":
            _, dst, rad = op
            A.append("                    if (!phase) begin")
            A.append(f"                        qN <= w_{rad}; qRem <= {H + 2}'d0; qRoot <= {H}'d0; qcnt <= {QCW}'d{H};")
            A.append("                        phase <= 1'b1;")
            A.append(f"                    end else if (qcnt == {QCW}'d0) begin")
            A.append(f"                        w_{dst} <= q_res; phase <= 1'b0; {nxt}")
            A.append("                    end")
        elif op[0] == "cv":
            dst = op[1]
            A.append("                    if (!phase) begin")
            A.append("                        if (cv_s_ready) phase <= 1'b1;")
            A.append("                    end else if (cv_m_valid) begin")
            A.append(f"                        w_{dst} <= cv_ang; phase <= 1'b0; {nxt}")
            A.append("                    end")
        else:
            k = op[1]
            if k == 1:
                A.append(f"                    w_q <= q_e[{w.Q - 1}:0];")
                A.append("                    w_c5 <= q_e + L1e - L2e;")
                A.append("                    w_c6 <= q_e - L1e - L2e;")
                A.append(f"                    w_A6 <= {{w_P12[{w.LL - 1}:0], 1'b0}};")
                A.append(f"                    w_fsing <= (c_y == {WI}'d0) && (c_z == {WI}'d0);")
                A.append(f"                    w_lz <= (c_l1 == {WL}'d0) || (c_l2 == {WL}'d0);")
                A.append(f"                    w_va <= {sext(f'(ye[{w.VW - 1}] ? -ye : ye)', w.VW, w.CV) if False else 'va_i'};")
                A.append("                    w_vb <= vb_i;")
                A.append("                    w_xa <= xa_i;")
                A.append("                    w_xb <= xb_i;")
            elif k == 2:
                A.append(f"                    w_unreach <= (w_q == {w.Q}'d0) || (w_c6 > a6s) || (-w_c6 > a6s);")
                A.append(f"                    w_degen <= !((w_q == {w.Q}'d0) || (w_c6 > a6s) || (-w_c6 > a6s)) && w_lz;")
                A.append(f"                    w_u <= u_e[{w.UW - 1}:0];")
                A.append(f"                    w_v <= v_e[{w.UW - 1}:0];")
                A.append(f"                    w_l14 <= {{w_L1[{w.LL - 1}:0], 2'b00}};")
            elif k == 3:
                A.append(f"                    w_e5 <= {EW}'sd{Wn} - $signed({zext('b5h', KW5, EW)});")
                A.append(f"                    w_e6 <= {EW}'sd{Wn} - $signed({zext('bitlen_a6(w_A6)', KW6, EW) if KW6 == EW else '{' + str(EW - KW6) + chr(39) + 'd0, bitlen_a6(w_A6)}'});")
                A.append(f"                    w_e1 <= {EW}'sd{Wn} - $signed({{{EW - KWV}'d0, bitlen_v(m1)}});")
                A.append(f"                    w_ex <= {EW}'sd{Wn} - $signed({{{EW - KWV}'d0, bitlen_v(mx)}});")
            elif k == 4:
                A.append(f"                    w_rad5 <= rs5[{R - 1}:0];")
                A.append(f"                    w_rad6 <= rs6[{R - 1}:0];")
                A.append(f"                    w_c5s <= cs5[{w.CV - 1}:0];")
                A.append(f"                    w_c6s <= cs6[{w.CV - 1}:0];")
                A.append("                    w_va <= w_va <<< w_e1;")
                A.append("                    w_vb <= w_vb <<< w_e1;")
                A.append("                    w_xa <= w_xa <<< w_ex;")
                A.append("                    w_xb <= w_xb <<< w_ex;")
            else:
                for s, lg in (("r", "1'b0"), ("l", "1'b1")):
                    A.append(f"                    if (leg == {lg}) begin")
                    A.append(f"                        {s}_f0 <= w_fsing ? {z} : fa1;")
                    A.append(f"                        {s}_f1 <= w_fsing ? {z} : {w.AO}'sd{b.pi_q} - fa1;")
                    A.append(f"                        {s}_s0 <= side_ok ? th5 : {z};")
                    A.append(f"                        {s}_s1 <= side_ok ? fa6 : {z};")
                    A.append(f"                        {s}_s2 <= side_ok ? {w.AO}'sd{b.pi_q} - th5 - fa6 : {z};")
                    A.append(f"                        {s}_fl <= {{w_degen, w_unreach, w_fsing, 1'b0}};")
                    A.append("                    end")
                A.append("                    if (!leg) begin")
                A.append("                        leg <= 1'b1;")
                A.append(f"                        pc <= {PCW}'d0;")
                A.append("                    end else")
                A.append("                        state <= S_OUT;")
            if op[0] == "alu" and op[1] != 5:
                A.append(f"                    {nxt}")
        A.append("                end")
    A.append("                default: state <= S_IDLE;")
    A.append("                endcase")
    A.append("            end")
    A.append("            S_OUT: if (!o_valid || m_ready) begin")
    A.append("                o_valid <= 1'b1;")
    A.append("                o_data <= {r_f0, r_f1, l_f0, l_f1, r_s0, r_s1, r_s2, l_s0, l_s1, l_s2, r_fl, l_fl};")
    A.append("                state <= S_IDLE;")
    A.append("            end")
    A.append("            default: state <= S_IDLE;")
    A.append("            endcase")
    A.append("        end")
    A.append("    end")
    # integer vectors of ALU 1
    L.append(f"    wire signed [{w.CV - 1}:0] va_i = {sext('vam', w.VW, w.CV)};")
    L.append(f"    wire signed [{w.CV - 1}:0] vb_i = {sext('vbm', w.VW, w.CV)};")
    L.append(f"    wire signed [{w.CV - 1}:0] xa_i = {sext('xam', w.VW, w.CV)};")
    L.append(f"    wire signed [{w.CV - 1}:0] xb_i = {sext('xe', w.VW, w.CV)};")
    L.append(f"    wire signed [{w.VW - 1}:0] vam = ye[{w.VW - 1}] ? -ye : ye;")
    L.append(f"    wire signed [{w.VW - 1}:0] vbm = ye[{w.VW - 1}] ? ze : -ze;")
    L.append(f"    wire signed [{w.VW - 1}:0] xam = -ze;")
    L += A
    L += end_module()
    # cycles: a product takes a load cycle, MW steps and a store cycle; a root H steps plus the
    # same two; a vectoring its handshake cycle and the folded CORDIC's cycles; an ALU step one.
    # Per solution: both legs, plus the accept and the output cycle.
    per_leg = 7 * (MW + 2) + 2 * (H + 2) + 4 * (cv_fold_cycles + 1) + 5
    return "\n".join(L) + "\n", 2 * per_leg + 2
