"""Bit-serial DH forward-kinematics core for one robot (seed 001, section "Bit Serial", Figure 2):
the folded core's program (rtl_gen/verilog_dh_fold.py) with every arithmetic word processed one
bit per clock, least significant bit first; bit-exact with hls/kernels/kh_dh_fk.c.

Words. One word time of WT = max(IW, ZW) clocks for every word; the twelve vector components,
the angle Z and the eight gain accumulators are WT-bit shift registers (sign-extended values,
so the two's-complement arithmetic modulo 2^WT gives the C model's integers). In a word time a
register shifts right once per clock: its bit 0 is bit t of the word at the start of the word
time, and the bit written (a new result bit, or bit 0 again for a word that keeps its value)
enters at the top, so after WT clocks the register holds the new word. The shifted operand
(x >> s), bit t, is old bit min(t + s, WT - 1); it sits at position min(s, WT - 1 - t): one tap
multiplexer per register with a shared index, which also repeats the sign bit for the top s bits.

Arithmetic. Every adder is a 1-bit full adder with a carry flip-flop; subtraction is b XOR sub
with carry-in sub at bit 0. Per operation, in word times (the folded core's clocks):
  translation      1: s = (q << LSH) + offset_p (or the constant), chained into p_k + s
  quarter turn     1: (u, v) <- (~v, u), (~u, ~v) or (v, ~u), bit by bit
  joint rotation   1 (Z = (q << AG) + offset) + n_red (Z -/+ 2 pi) + 1 (Z -/+ pi, pre flag)
                   + N (micro-rotations) + n_csd (gain terms into the accumulators; the last
                   one writes the components)
  const rotation   N + n_csd (directions and pre-rotation from the program ROM)
The comparisons of Z with +-pi (or +-pi/2) are two serial subtractors chained behind the Z adder
in the same word time: their sign bits, at its last clock, steer the next word time's add. The
direction of micro-rotation j + 1 is the sign bit of the Z just produced. The ones'-complement
pi pre-rotation is an XOR on the operand bits of the first micro-rotation. A vector whose pair
is known to be (0, 0) (op.live) is not written.
Word-parallel (not the compared datapath): the joint-limit checks at the input, and the output
rounding (half to even, kh_round_shr) of the final words at the output.
Handshake as the folded core: s_ready while idle; the pose stays on m_* until m_ready.
"""
from __future__ import annotations

from . import vpipe
from .dh import (DhCore, OP_ADD_CONST, OP_ADD_JOINT, OP_ROT_CONST, OP_ROT_JOINT,
                 OP_ROT_QUARTER)
from .verilog_dh import _lit, ports, rne_lines
from .verilog_dh_fold import op_cycles


def _bits(n: int) -> int:
    """Bits of a counter that takes the values 0 .. n - 1."""
    return max(1, (n - 1).bit_length())


def _ulit(w: int, v: int) -> str:
    """v as a w-bit unsigned literal (two's complement for v < 0)."""
    return f"{w}'h{v & ((1 << w) - 1):x}"


class _Adders:
    """Bit-serial full adders: a carry flip-flop each, carry-in `sub` at bit 0."""

    def __init__(self):
        self.names: list[str] = []

    def add(self, L: list[str], nm: str, a: str, b: str, sub: str) -> str:
        """sub ? a - b : a + b, one bit per clock, its wires appended to L; returns the name of
        the sum bit."""
        self.names.append(nm)
        L += [f"    wire {nm}_b = ({b}) ^ ({sub});",
                       f"    wire {nm}_a = {a};",
                       f"    wire {nm}_ci = t0 ? ({sub}) : {nm}_cy;",
                       f"    wire {nm}_s = {nm}_a ^ {nm}_b ^ {nm}_ci;",
                       f"    wire {nm}_co = ({nm}_a & {nm}_b) | ({nm}_a & {nm}_ci) | ({nm}_b & {nm}_ci);"]
        return f"{nm}_s"

    def decls(self) -> list[str]:
        return [f"    reg {nm}_cy;" for nm in self.names]

    def updates(self, indent: int) -> list[str]:
        return [f"{' ' * indent}{nm}_cy <= {nm}_co;" for nm in self.names]


def _shifted_bit_case(out: str, src: str, width: int, s: int, WT: int, TW: int) -> list[str]:
    """always block: out = bit t of (src << s) (s < 0: floor shift right), src a signed
    width-bit register, sign-extended; zeros below bit s."""
    L = ["    always @(*) begin", "        case (t)"]
    for t in range(WT):
        e = t - s
        bit = "1'b0" if e < 0 else f"{src}[{min(e, width - 1)}]"
        L.append(f"            {TW}'d{t}: {out} = {bit};")
    L += [f"            default: {out} = {src}[{width - 1}];", "        endcase", "    end"]
    return L


def emit_serial(c: DhCore, tag: str, banner: str) -> tuple[str, int, int]:
    """(Verilog text, latency, clocks per pose without stalls): the latency counts from the
    input handshake to the output handshake; a pose also takes the idle clock that accepts it."""
    IW, Wi, Wo, N, n, ZW = c.IW, c.Wi, c.Wo, c.N, c.n_joints, c.ZW
    WT = max(IW, ZW)
    TW = _bits(WT)
    NC = len(c.csd)
    nops = len(c.ops)
    PW = _bits(nops + 1)
    CW = _bits(max(N, NC, 5) + 1)
    SW = _bits(max(N, max(s for s, _ in c.csd) + 1))
    RW = 3  # n_red <= 4
    top = f"kh_dh_{tag}_serial"
    ins, outp = ports(c)
    plist = ["input  wire clk", "input  wire rst", "input  wire s_valid", "output wire s_ready"]
    plist += [f"input  wire [{w - 1}:0] {nm}" for nm, w in ins]
    plist += ["output wire m_valid", "input  wire m_ready"]
    plist += [f"output wire [{w - 1}:0] {nm}" if w > 1 else f"output wire {nm}" for nm, w in outp]
    L = vpipe.module(top, banner, plist)
    cyc = op_cycles(c)
    words = sum(cyc)
    total = 1 + WT * words + 2
    L.append(f"    // robot '{c.robot.name}': {nops} operations, {words} word times of {WT} clocks,"
             f" latency {total}, {total + 1} clocks per pose")
    L.append("    // bit-serial datapath (LSB first, 1-bit full adders with carry flip-flops); the joint")
    L.append("    // limits are checked word-parallel at the input, the outputs rounded word-parallel.")
    L.append("    localparam [1:0] S_IDLE = 2'd0, S_RUN = 2'd1, S_OUT = 2'd2;")
    L.append("    localparam [2:0] P_START = 3'd0, P_RED = 3'd1, P_PRE = 3'd2, P_ITER = 3'd3, P_GAIN = 3'd4;")
    L.append(f"    localparam [{WT - 1}:0] K_PI = {_ulit(WT, c.pi_z)}, K_PI_HALF = {_ulit(WT, c.pi_half_z)},"
             f" K_TWO_PI = {_ulit(WT, c.two_pi_z)};")
    L.append("    reg [1:0] state;")
    L.append("    reg [2:0] ph;")
    L.append(f"    reg [{PW - 1}:0] pc;")
    L.append(f"    reg [{CW - 1}:0] cnt;")
    L.append(f"    reg [{TW - 1}:0] t;  // bit of the word time")
    comps = [[f"c{i}{'xyz'[k]}" for k in range(3)] for i in range(4)]
    for vec in comps:
        L.append(f"    reg signed [{WT - 1}:0] {', '.join(vec)};")
    L.append(f"    reg [{WT - 1}:0] " + ", ".join(f"a{i}u, a{i}v" for i in range(4)) + ";")
    L.append(f"    reg [{WT - 1}:0] z;")
    L.append("    reg pre, zsgn, gt, lt;")
    for j in range(n):
        L.append(f"    reg signed [{Wi - 1}:0] q{j};")
    L.append(f"    reg [{n - 1}:0] oor;")
    L.append("    reg o_valid;")
    L.append(f"    reg [{12 * Wo - 1}:0] o_data;")
    L.append("    assign s_ready = (state == S_IDLE);")
    L.append("    assign m_valid = o_valid;")
    names = [nm for nm, _ in outp[:12]]
    L.append(f"    assign {{{', '.join(reversed(names))}}} = o_data;")
    L.append("    assign m_oor = |oor;")
    L.append("    assign m_oor_mask = oor;")

    # ---- program ROM (as the folded core's, constants as WT-bit words) ---------------------
    L.append("    reg [2:0] r_kind;")
    L.append("    reg [1:0] r_axis, r_pre;")
    L.append("    reg [3:0] r_live;")
    SG = 1 << CW
    L.append(f"    reg [{SG - 1}:0] r_sigma;")
    L.append(f"    reg [{RW - 1}:0] r_nred;")
    L.append(f"    reg [{WT - 1}:0] r_value, r_zoff;")
    L.append(f"    reg signed [{Wi - 1}:0] r_q;")
    L.append("    always @(*) begin")
    L.append("        r_kind = 3'd7; r_axis = 2'd0; r_pre = 2'd0; r_live = 4'd0;")
    L.append(f"        r_sigma = {SG}'d0; r_nred = {RW}'d0; r_value = {WT}'d0; r_zoff = {WT}'d0;")
    L.append(f"        r_q = {_lit(Wi, 0)};")
    L.append("        case (pc)")
    for k, op in enumerate(c.ops):
        a = [f"r_kind = 3'd{op.kind};", f"r_axis = 2'd{op.axis};"]
        if op.kind in (OP_ROT_CONST, OP_ROT_QUARTER):
            a.append(f"r_pre = 2'd{op.pre};")
        if op.kind in (OP_ROT_JOINT, OP_ROT_CONST):
            a.append(f"r_live = 4'd{op.live};")
        if op.kind == OP_ROT_CONST:
            a.append(f"r_sigma = {SG}'d{op.sigma & ((1 << N) - 1)};")
        if op.kind == OP_ROT_JOINT:
            jt = c.joints[op.joint]
            a += [f"r_nred = {RW}'d{jt['n_red']};", f"r_zoff = {_ulit(WT, jt['offset'])};",
                  f"r_q = q{op.joint};"]
        if op.kind == OP_ADD_CONST:
            a.append(f"r_value = {_ulit(WT, op.value)};")
        if op.kind == OP_ADD_JOINT:
            a.append(f"r_q = q{op.joint};")
            a.append(f"r_value = {_ulit(WT, c.joints[op.joint]['offset'])};")
        L.append(f"            {PW}'d{k}: begin {' '.join(a)} end")
    L.append("            default: ;")
    L.append("        endcase")
    L.append("    end")
    L.append(f"    reg [{SW - 1}:0] r_csh;")
    L.append("    reg r_cneg;")
    L.append(f"    reg [{WT - 1}:0] r_atan;")
    L.append("    always @(*) begin")
    L.append(f"        r_csh = {SW}'d0; r_cneg = 1'b0; r_atan = {WT}'d0;")
    L.append("        case (cnt)")
    for k in range(max(N, NC)):
        a = []
        if k < NC:
            a += [f"r_csh = {SW}'d{c.csd[k][0]};", f"r_cneg = 1'b{1 if c.csd[k][1] < 0 else 0};"]
        if k < N:
            a.append(f"r_atan = {_ulit(WT, c.atan[k])};")
        L.append(f"            {CW}'d{k}: begin {' '.join(a)} end")
    L.append("            default: ;")
    L.append("        endcase")
    L.append("    end")

    # ---- phase decode -----------------------------------------------------------------------
    jrot = f"(r_kind == 3'd{OP_ROT_JOINT})"
    crot = f"(r_kind == 3'd{OP_ROT_CONST})"
    L.append(f"    wire run = (state == S_RUN) && (pc != {PW}'d{nops});")
    L.append("    wire t0 = (t == 0);")
    L.append(f"    wire wend = (t == {TW}'d{WT - 1});  // last clock of the word time")
    L.append(f"    wire is_jrot = {jrot};")
    L.append(f"    wire is_add = (r_kind == 3'd{OP_ADD_CONST}) || (r_kind == 3'd{OP_ADD_JOINT});")
    L.append(f"    wire qt_now = (r_kind == 3'd{OP_ROT_QUARTER});")
    L.append(f"    wire iter_now = (ph == P_ITER) || (ph == P_START && {crot});")
    L.append("    wire gain_now = (ph == P_GAIN);")
    L.append(f"    wire gain_last = gain_now && (cnt == {CW}'d{NC - 1});")
    L.append("    wire pre_now = is_jrot ? pre : r_pre[0];")
    L.append("    wire flip = iter_now && (cnt == 0) && pre_now;  // ones'-complement pre-rotation")
    L.append("    wire sig = is_jrot ? !zsgn : r_sigma[cnt];")
    # shifted-operand tap: position min(sh, WT - 1 - t)
    L.append(f"    wire [{SW - 1}:0] sh = gain_now ? r_csh : cnt[{SW - 1}:0];" if SW <= CW else
             f"    wire [{SW - 1}:0] sh = gain_now ? r_csh : {{{{{SW - CW}{{1'b0}}}}, cnt}};")
    L.append(f"    wire [{TW - 1}:0] rem = {TW}'d{WT - 1} - t;")
    XW = max(SW, TW)
    shx = "sh" if SW == XW else f"{{{{{XW - SW}{{1'b0}}}}, sh}}"
    remx = "rem" if TW == XW else f"{{{{{XW - TW}{{1'b0}}}}, rem}}"
    L.append(f"    wire far = ({shx} >= {remx});  // past the top: the sign bit")
    L.append(f"    wire [{TW - 1}:0] idx = far ? rem : sh[{TW - 1}:0];" if SW >= TW else
             f"    wire [{TW - 1}:0] idx = far ? rem : {{{{{TW - SW}{{1'b0}}}}, sh}};")
    for vec in comps:
        for w in vec:
            L.append(f"    wire {w}_t = {w}[idx];")

    ad = _Adders()
    # ---- rotation datapath: per vector one u adder and one v adder ---------------------------
    for i in range(4):
        x, y, zc = comps[i]
        L.append(f"    wire u{i}b = (r_axis == 2'd0) ? {y}[0] : ((r_axis == 2'd1) ? {zc}[0] : {x}[0]);")
        L.append(f"    wire v{i}b = (r_axis == 2'd0) ? {zc}[0] : ((r_axis == 2'd1) ? {x}[0] : {y}[0]);")
        L.append(f"    wire u{i}s = flip ^ ((r_axis == 2'd0) ? {y}_t : ((r_axis == 2'd1) ? {zc}_t : {x}_t));")
        L.append(f"    wire v{i}s = flip ^ ((r_axis == 2'd0) ? {zc}_t : ((r_axis == 2'd1) ? {x}_t : {y}_t));")
        # iteration: u - sigma (v >> j), v + sigma (u >> j); gain: acc +- (c >> shift)
        su = ad.add(L, f"au{i}", f"gain_now ? (a{i}u[0] & (cnt != 0)) : (u{i}b ^ flip)",
                    f"gain_now ? u{i}s : v{i}s", "gain_now ? r_cneg : sig")
        sv = ad.add(L, f"av{i}", f"gain_now ? (a{i}v[0] & (cnt != 0)) : (v{i}b ^ flip)",
                    f"gain_now ? v{i}s : u{i}s", "gain_now ? r_cneg : !sig")
        L.append(f"    wire du{i} = qt_now ? ((r_pre == 2'd1) ? !v{i}b : ((r_pre == 2'd2) ? !u{i}b : v{i}b)) : {su};")
        L.append(f"    wire dv{i} = qt_now ? ((r_pre == 2'd1) ? u{i}b : ((r_pre == 2'd2) ? !v{i}b : !u{i}b)) : {sv};")
        L.append(f"    wire we{i} = qt_now || (r_live[{i}] && (iter_now || gain_last));")

    # ---- angle path -------------------------------------------------------------------------
    L.append("    reg qa;  // bit t of q << AG")
    L += _shifted_bit_case("qa", "r_q", Wi, c.AG, WT, TW)
    L.append("    reg ql;  // bit t of q << LSH (a prismatic joint)")
    L += _shifted_bit_case("ql", "r_q", Wi, c.LSH, WT, TW)
    L.append("    wire zstart = (ph == P_START);")
    L.append("    wire kz = zstart ? r_zoff[t] : ((ph == P_RED) ? (K_TWO_PI[t] & (gt | lt)) :"
             " ((ph == P_PRE) ? (K_PI[t] & (gt | lt)) : r_atan[t]));")
    L.append("    wire zsub = zstart ? 1'b0 : ((ph == P_ITER) ? sig : gt);")
    zs = ad.add(L, "az", "zstart ? qa : z[0]", "kz", "zsub")
    L.append("    wire z_we = is_jrot && !gain_now;")
    # compare the new Z with +-pi before a 2 pi step, with +-pi/2 before the pre-rotation
    L.append(f"    wire next_red = zstart ? (r_nred != 0) : ({{{{{max(0, CW - RW)}{{1'b0}}}}, r_nred}} > cnt + {CW}'d1);"
             if CW > RW else f"    wire next_red = zstart ? (r_nred != 0) : (r_nred > cnt + {CW}'d1);")
    L.append("    wire kc = next_red ? K_PI[t] : K_PI_HALF[t];")
    chi = ad.add(L, "ch", "kc", zs, "1'b1")      # K - Z < 0: Z > K
    clo = ad.add(L, "cl", zs, "kc", "1'b0")      # Z + K < 0: Z < -K

    # ---- translations -------------------------------------------------------------------------
    L.append("    wire pa = (r_axis == 2'd0) ? c0x[0] : ((r_axis == 2'd1) ? c0y[0] : c0z[0]);")
    s1 = ad.add(L, "aq", f"(r_kind == 3'd{OP_ADD_JOINT}) & ql", "r_value[t]", "1'b0")
    ps = ad.add(L, "ap", "pa", s1, "1'b0")

    # next bit of every component
    for i in range(4):
        for k in range(3):
            w = comps[i][k]
            alts = [f"(r_axis == 2'd{(k + 2) % 3} && we{i}) ? du{i}",
                    f"(r_axis == 2'd{(k + 1) % 3} && we{i}) ? dv{i}"]
            if i == 0:
                alts.append(f"(r_axis == 2'd{k} && is_add) ? {ps}")
            L.append(f"    wire {w}_d = {' : '.join(alts)} : {w}[0];")

    # rounding of the outputs
    rnd = []
    for i, k in [(0, 0), (0, 1), (0, 2)] + [(1 + a, k) for k in range(3) for a in range(3)]:
        lines, rounded = rne_lines(comps[i][k], WT, c.OS, Wo, f"o{i}{k}")
        L += lines
        rnd.append(rounded)

    # ---- datapath registers -----------------------------------------------------------------
    oor_bits = [f"($signed(s_q{j}) < {_lit(Wi, jt['lo'])}) | ($signed(s_q{j}) > {_lit(Wi, jt['hi'])})"
                for j, jt in enumerate(c.joints)]
    L.append(f"    wire [{n - 1}:0] s_oor = {{{', '.join(reversed(oor_bits))}}};")
    L += ad.decls()
    L.append("    always @(posedge clk) begin")
    L += ad.updates(8)
    L.append("        if (state == S_IDLE && s_valid) begin")
    for j in range(n):
        L.append(f"            q{j} <= s_q{j};")
    L.append("            oor <= s_oor;")
    for i in range(4):
        for k in range(3):
            L.append(f"            {comps[i][k]} <= {_lit(WT, c.init[i][k])};")
    L.append("        end else if (run) begin")
    for vec in comps:
        for w in vec:
            L.append(f"            {w} <= {{{w}_d, {w}[{WT - 1}:1]}};")
    L.append(f"            if (z_we) z <= {{{zs}, z[{WT - 1}:1]}};")
    L.append("            if (gain_now) begin")
    for i in range(4):
        L.append(f"                a{i}u <= {{au{i}_s, a{i}u[{WT - 1}:1]}};")
        L.append(f"                a{i}v <= {{av{i}_s, a{i}v[{WT - 1}:1]}};")
    L.append("            end")
    L.append("            if (wend && z_we) begin")
    L.append(f"                zsgn <= {zs};")
    L.append("                if (zstart || ph == P_RED) begin")
    L.append(f"                    gt <= {chi};")
    L.append(f"                    lt <= {clo};")
    L.append("                end")
    L.append("                if (ph == P_PRE) pre <= gt | lt;")
    L.append("            end")
    L.append("        end")
    L.append("    end")

    # ---- control ----------------------------------------------------------------------------
    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append("            state <= S_IDLE;")
    L.append("            o_valid <= 1'b0;")
    L.append("        end else begin")
    L.append("            case (state)")
    L.append("            S_IDLE: if (s_valid) begin")
    L.append(f"                pc <= {PW}'d0;")
    L.append("                ph <= P_START;")
    L.append(f"                cnt <= {CW}'d0;")
    L.append(f"                t <= {TW}'d0;")
    L.append("                state <= (|s_oor) ? S_OUT : S_RUN;  // out of range: no program, a zero pose")
    L.append("            end")
    L.append("            S_RUN: begin")
    L.append(f"                if (pc == {PW}'d{nops}) begin")
    L.append("                    state <= S_OUT;")
    L.append("                end else begin")
    L.append(f"                    t <= wend ? {TW}'d0 : t + {TW}'d1;")
    L.append("                    if (wend) begin")
    L.append("                        if (is_add || qt_now) begin")
    L.append(f"                            pc <= pc + {PW}'d1;")
    L.append("                        end else if (ph == P_START && is_jrot) begin")
    L.append("                            ph <= (r_nred != 0) ? P_RED : P_PRE;")
    L.append(f"                            cnt <= {CW}'d0;")
    L.append("                        end else if (ph == P_RED) begin")
    L.append("                            if (!next_red) ph <= P_PRE;")
    L.append(f"                            cnt <= cnt + {CW}'d1;")
    L.append("                        end else if (ph == P_PRE) begin")
    L.append("                            ph <= P_ITER;")
    L.append(f"                            cnt <= {CW}'d0;")
    L.append("                        end else if (iter_now) begin")
    L.append(f"                            if (cnt == {CW}'d{N - 1}) begin")
    L.append("                                ph <= P_GAIN;")
    L.append(f"                                cnt <= {CW}'d0;")
    L.append("                            end else begin")
    L.append("                                ph <= P_ITER;")
    L.append(f"                                cnt <= cnt + {CW}'d1;")
    L.append("                            end")
    L.append("                        end else if (gain_last) begin")
    L.append(f"                            pc <= pc + {PW}'d1;")
    L.append("                            ph <= P_START;")
    L.append(f"                            cnt <= {CW}'d0;")
    L.append("                        end else begin")
    L.append(f"                            cnt <= cnt + {CW}'d1;")
    L.append("                        end")
    L.append("                    end")
    L.append("                end")
    L.append("            end")
    L.append("            S_OUT: begin")
    L.append("                if (!o_valid) begin")
    L.append(f"                    o_data <= (|oor) ? {12 * Wo}'d0 : {{{', '.join(reversed(rnd))}}};")
    L.append("                    o_valid <= 1'b1;")
    L.append("                end else if (m_ready) begin")
    L.append("                    o_valid <= 1'b0;")
    L.append("                    state <= S_IDLE;")
    L.append("                end")
    L.append("            end")
    L.append("            default: state <= S_IDLE;")
    L.append("            endcase")
    L.append("        end")
    L.append("    end")
    L += vpipe.end_module()
    return "\n".join(L) + "\n", total, total + 1
