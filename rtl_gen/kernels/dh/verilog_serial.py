"""Bit-serial DH forward-kinematics core for one robot (seed 001, section "Bit Serial", Figure 2):
the folded core's program (rtl_gen/kernels/dh/verilog_fold.py) with every arithmetic word processed one
bit per clock, least significant bit first; bit-exact with hls/kernels/kh_dh_fk.c.

Words. One word time of WT = max(IW, ZW) clocks for every word; the twelve vector components,
the angle Z and the eight gain accumulators are shift registers of sign-extended values (so the
two's-complement arithmetic modulo 2^WT gives the C model's integers). A register shifts right
once per clock, the bit written (a new result bit, or bit 0 again for a word that keeps its
value) entering at the top, so after WT clocks it holds the new word. The components shift on
every clock (outside a program they only rotate), Z and the accumulators in the words that write
them (these two keep WT - 1 bits: their bit 0 is read a clock ahead). The shifted operand
(x >> s), bit t, is old bit min(t + s, WT - 1).

Arithmetic. Every adder is a 1-bit full adder with a carry flip-flop; subtraction is b XOR sub
with carry-in sub at bit 0. Per operation, in word times (the folded core's clocks):
  translation      1: s = (q << LSH) + offset_p (or the constant), chained into p_k + s
  quarter turn     1: (u, v) <- (~v, u), (~u, ~v) or (v, ~u): the rotation adders with the
                   operand a = 0 and the operand b the (inverted) other component
  joint rotation   1 (Z = (q << AG) + offset) + n_red (Z -/+ 2 pi) + 1 (Z -/+ pi, pre flag)
                   + N (micro-rotations) + n_csd (gain terms into the accumulators; the last
                   one writes the components)
  const rotation   N + n_csd (directions and pre-rotation from the program)
The comparisons of Z with +-pi (or +-pi/2) are two serial subtractors behind the Z adder: their
sign bits, at its last clock, steer the next word time's add. The direction of micro-rotation
j + 1 is the sign bit of the Z just produced. The ones'-complement pi pre-rotation is an XOR on
the operand bits of the first micro-rotation; for a joint rotation its flag is gt | lt, which
holds from the last comparison through the micro-rotations. A vector whose pair is known to be
(0, 0) (op.live) is not written.

Logic depth per clock: about a full adder and the write-back multiplexer (Yosys ltp in NAND
levels: 14 for the four built-in robots at d12). Everything an adder takes in is a flip-flop:
operand a and operand b (the shifted operand XOR sub and the pre-rotation or quarter-turn
inversion; for Z the constant XOR sub) computed one clock ahead (stage 1), and the carry
flip-flop, which holds the carry into the current bit and takes the next word's carry-in (sub)
at the word boundary. The data decisions of the next clock (sub of the rotations, Z's operand
and carry-in) depend on the sign bit of Z, or a comparison with it, at the last clock of a word:
the new bit of Z arrives last, so both cases are computed from the flip-flops (with zsgn, gt, lt
as they will be) and it chooses. The shifted operand comes from a tap flip-flop per component
computed two clocks ahead (stage 2): a component's bit p at clock k is its bit p - 2 at clock
k + 2, so the tap reads position (s + 2) mod WT under a one-hot select, and keeps its bit once
t + s >= WT (the sign); the wrap (s >= WT - 2) reads a word that was not written, the previous
gain term's. The translation's first adder ((q << LSH) + offset) runs a clock ahead, its sum a
flip-flop.
Control. The program is data-independent: a sequencer runs three clocks ahead of the datapath,
its position one-hot (operation pc, phase ph, word count cnt, bit t), so that its next state is
a shift (the transition at a word's end registered from its clocks before) and its decode an OR
of position bits (Z's constant and the joint term: words loaded at bit 0, then shifted). The
decode is registered (k2_*) and delayed (k1_*, k0_*): k<d>_x at clock k is x of clock k + d. The
first program clock follows the three clocks of control-pipeline fill, in which the components
rotate: they are loaded with the initial words rotated left by 3.
Word-parallel (not the compared datapath): the joint-limit checks at the input (halves of q
compared at the handshake, combined a clock later: out of range stops the program, a zero pose),
and the output rounding (half to even, kh_round_shr) of the final words: the truncated words
and their increment bits into the output register, then the increment RB bits per clock.
Handshake as the folded core: s_ready while idle; the pose stays on m_* until m_ready.
"""
from __future__ import annotations

from ...hdl.signal import clog2, lit, mask, rne_up
from ...hdl.module import end_module, module_header, stream_ports

from ..cordic.spec import SpecError
from .arith import (DhCore, OP_ADD_CONST, OP_ADD_JOINT, OP_ROT_CONST, OP_ROT_JOINT,
                 OP_ROT_QUARTER)
from .verilog_pipe import ports
from .verilog_fold import COMPS, op_cycles, out_state_end, result_assigns, state_regs

AHEAD = 3  # clocks the sequencer runs ahead of the datapath (decode register, stages 2 and 1)



def _rotl(w: int, v: int, r: int) -> int:
    """The w-bit word v (two's complement) rotated left by r."""
    m = (1 << w) - 1
    v &= m
    return ((v << r) | (v >> (w - r))) & m


def _qbit(t: int, s: int, width: int) -> int:
    """The bit of a width-bit signed q that is bit t of q << s (s < 0: floor shift right);
    -1 below bit s (a zero)."""
    e = t - s
    return -1 if e < 0 else min(e, width - 1)


def _any(vec: str, width: int, idxs) -> str:
    """OR of the bits idxs of the one-hot vector vec."""
    idxs = sorted(set(idxs))
    if not idxs:
        return "1'b0"
    if len(idxs) == 1:
        return f"{vec}[{idxs[0]}]"
    if len(idxs) <= 4:
        return "(" + " | ".join(f"{vec}[{i}]" for i in idxs) + ")"
    return f"(|({vec} & {lit(width, mask(sum(1 << i for i in idxs), width))}))"


def _or(terms) -> str:
    """OR of Verilog terms, the constant zeros left out."""
    terms = [x for x in terms if x != "1'b0"]
    return " | ".join(terms) if terms else "1'b0"


def _cat(bits: list[str]) -> str:
    """Concatenation, bits[0] the least significant."""
    return "{" + ", ".join(reversed(bits)) + "}"


class _Adders:
    """Bit-serial full adders: a carry flip-flop each, which holds the carry into the current
    bit; before bit 0 (t0_next, the clock ahead) it takes the carry-in `cin_next` of the next
    word instead of the carry out."""

    def __init__(self, t0_next: str):
        self.t0_next = t0_next
        self.adders: list[tuple[str, str, str]] = []

    def add(self, L: list[str], nm: str, a: str, b: str, cin_next: str, t0_next: str = "") -> str:
        """a + b (+ the carry-in at bit 0), one bit per clock, its wires appended to L; t0_next
        for an adder a clock ahead of the others. Returns the name of the sum bit."""
        self.adders.append((nm, cin_next, t0_next or self.t0_next))
        L += [f"    wire {nm}_a = {a};",
              f"    wire {nm}_b = {b};",
              f"    wire {nm}_s = {nm}_a ^ {nm}_b ^ {nm}_cy;",
              f"    wire {nm}_co = ({nm}_a & {nm}_b) | ({nm}_a & {nm}_cy) | ({nm}_b & {nm}_cy);"]
        return f"{nm}_s"

    def decls(self) -> list[str]:
        return [f"    reg {nm}_cy;" for nm, _, _ in self.adders]

    def updates(self, indent: int) -> list[str]:
        return [f"{' ' * indent}{nm}_cy <= {t0} ? {cin} : {nm}_co;" for nm, cin, t0 in self.adders]


class _Ctl:
    """Control decoded from the sequencer, registered (stage 2) and delayed to the stage that
    uses it: k<d>_<name> at clock k is the decode of clock k + d."""

    def __init__(self):
        self.sigs: list[tuple[str, int, str, int, bool, int]] = []

    def add(self, name: str, width: int, expr: str, stage: int, reset: bool = False,
            first: int = 2) -> None:
        """A signal used down to stage `stage` (0..2), expr registered at stage `first` (2: a
        function of the sequencer; 1: of k2_* signals); `reset`: cleared by rst (the write
        enables and the end flag, so that no clock after a reset writes or ends a pose)."""
        self.sigs.append((name, width, expr, stage, reset, first))

    def decls(self) -> list[str]:
        L = []
        for nm, w, _, lo, _, hi in self.sigs:
            regs = ", ".join(f"k{d}_{nm}" for d in range(hi, lo - 1, -1))
            L.append(f"    reg {regs};" if w == 1 else f"    reg [{w - 1}:0] {regs};")
        return L

    def always(self) -> list[str]:
        L = ["    always @(posedge clk) begin"]
        for nm, _, expr, lo, _, hi in self.sigs:
            L.append(f"        k{hi}_{nm} <= {expr};")
            L += [f"        k{d}_{nm} <= k{d + 1}_{nm};" for d in range(hi - 1, lo - 1, -1)]
        L.append("        if (rst) begin")
        for nm, w, _, lo, rs, hi in self.sigs:
            if rs:
                L += [f"            k{d}_{nm} <= {w}'d0;" for d in range(hi, lo - 1, -1)]
        L += ["        end", "    end"]
        return L


def emit_serial(c: DhCore, tag: str, banner: str) -> tuple[str, int, int]:
    """(Verilog text, latency, clocks per pose without stalls): the latency counts from the
    input handshake to the output handshake; a pose also takes the idle clock that accepts it."""
    IW, Wi, Wo, N, n, ZW, OS = c.IW, c.Wi, c.Wo, c.N, c.n_joints, c.ZW, c.OS
    WT = max(IW, ZW)
    NC = len(c.csd)
    ops = c.ops
    nops = len(ops)
    RMAX = max([c.joints[op.joint]["n_red"] for op in ops if op.kind == OP_ROT_JOINT], default=0)
    NCNT = max(N, NC, RMAX + 1)   # cnt: micro-rotation, gain term, reduction
    RB = max(b for b in (1, 2, 4) if Wo % b == 0)  # rounding: bits incremented per clock
    NB = Wo // RB
    # the taps read position (s + 2) mod WT two clocks ahead: within the word for the
    # micro-rotations and the first gain term (their word before was written), any shift
    # below WT for the later gain terms (their word before was not)
    if N + 1 > WT - 1 or c.csd[0][0] + 2 > WT - 1 or max(s for s, _ in c.csd) > WT - 1:
        raise SpecError(f"bit-serial core: shifts (N = {N}, gain terms {c.csd}) too large for"
                         f" a word of {WT} bits")
    if not 1 <= OS <= IW - 1 or Wi < 2:
        raise SpecError(f"bit-serial core: output shift {OS} outside 1 .. {IW - 1}, or {Wi} input bits")
    top = f"kh_dh_{tag}_serial"
    ins, outp = ports(c)
    L = module_header(top, banner, stream_ports(ins, outp))
    words = sum(op_cycles(c))
    # after the input handshake: control-pipeline fill, the program, the truncated words, the
    # increment, and the clock with m_valid
    total = AHEAD + WT * words + 1 + NB + 1
    L.append(f"    // robot '{c.robot.name}': {nops} operations, {words} word times of {WT} clocks,"
             f" latency {total}, {total + 1} clocks per pose")
    L.append("    // bit-serial datapath (LSB first, 1-bit full adders with carry flip-flops, operands")
    L.append("    // in flip-flops computed one and two clocks ahead, control decoded three clocks")
    L.append("    // ahead); the joint limits are checked and the outputs rounded word-parallel.")
    L.append("    // Z and the accumulators below hold their words without the current bit: bit 0 is the")
    L.append("    // next clock's")
    comps = COMPS
    L += state_regs(c, f"reg signed [{WT - 1}:0]", f"reg [{WT - 2}:0]", f"reg [{WT - 2}:0]",
                    "zsgn, gt, lt, o_valid, fin, chk, stop, bad")
    L.append("    // phases (bits of ph): the start of an operation (Z = q + offset for a joint rotation),")
    L.append("    // the 2 pi reductions, the pi pre-rotation, the micro-rotations, the gain terms")
    L.append("    localparam P_START = 0, P_RED = 1, P_PRE = 2, P_ITER = 3, P_GAIN = 4;")
    L.append("    // the sequencer: the program position three clocks ahead, one-hot")
    L.append(f"    reg [{nops}:0] pc;  // bit {nops}: no program")
    L.append("    reg [4:0] ph;")
    L.append(f"    reg [{NCNT - 1}:0] cnt;")
    L.append(f"    reg [{WT - 1}:0] t;  // bit of the word time")
    L.append(f"    reg [{12 * Wo - 1}:0] o_data;")
    L.append("    reg [11:0] o_cy;  // rounding: the carries into the low bits of the words in o_data")
    L.append(f"    reg [{clog2(NB) - 1}:0] o_blk;  // rounding: blocks of {RB} bits done")
    L += result_assigns(outp, "bad")   # bad: |oor, registered

    # ---- decode of the sequencer's position ---------------------------------------------------
    def P(pred) -> str:
        """The operations for which pred(op) holds: an OR of pc bits."""
        return _any("pc", nops + 1, [k for k, op in enumerate(ops) if pred(op)])

    def tbit(v: int) -> str:
        """Bit t of the WT-bit constant v."""
        v &= (1 << WT) - 1
        return _any("t", WT, [b for b in range(WT) if (v >> b) & 1])

    def nred(op) -> int:
        return c.joints[op.joint]["n_red"] if op.kind == OP_ROT_JOINT else 0

    L.append("    // the program:")
    for k, op in enumerate(ops):
        ax = "xyz"[op.axis]
        if op.kind == OP_ROT_JOINT:
            d = (f"joint rotation about {ax} by (q{op.joint} << {c.AG}) + {c.joints[op.joint]['offset']},"
                 f" n_red {nred(op)}, live {op.live:04b}")
        elif op.kind == OP_ROT_CONST:
            d = (f"rotation about {ax}, pre-rotation {op.pre}, sigma {op.sigma & ((1 << N) - 1):#x},"
                 f" live {op.live:04b}")
        elif op.kind == OP_ROT_QUARTER:
            d = f"{op.pre} quarter turn{'s' if op.pre != 1 else ''} about {ax}"
        elif op.kind == OP_ADD_CONST:
            d = f"translation along {ax} by {op.value}"
        else:
            d = f"translation along {ax} by (q{op.joint} << {c.LSH}) + {c.joints[op.joint]['offset']}"
        L.append(f"    //   pc[{k}]: {d}")
    L.append(f"    wire run = !pc[{nops}];  // pc leaves bit {nops} only for a program (S_RUN)")
    L.append("    wire t0 = t[0];")
    L.append(f"    wire wend = t[{WT - 1}];  // last clock of the word time")
    L.append(f"    wire is_jrot = {P(lambda o: o.kind == OP_ROT_JOINT)};")
    L.append(f"    wire is_crot = {P(lambda o: o.kind == OP_ROT_CONST)};")
    L.append(f"    wire is_add = {P(lambda o: o.kind in (OP_ADD_CONST, OP_ADD_JOINT))};")
    L.append(f"    wire qt_now = {P(lambda o: o.kind == OP_ROT_QUARTER)};")
    L.append("    wire zstart = ph[P_START];")
    L.append("    wire red_now = ph[P_RED];")
    L.append("    wire pre_now = ph[P_PRE];")
    L.append("    wire iter_now = ph[P_ITER] || (zstart && is_crot);")
    L.append("    wire gain_now = ph[P_GAIN];")
    L.append(f"    wire gain_last = gain_now && cnt[{NC - 1}];")
    L.append("    // the transition at the end of the word, from its clocks before (the same word at its")
    L.append("    // last clock): the operation ends; the next phase; cnt restarts (else counts)")
    L.append("    reg opend, nx_c0;")
    L.append("    reg [4:0] nx_ph;")
    L.append("    wire adv = wend && opend;  // the operation's last clock")
    L.append(f"    wire has_red = {P(lambda o: nred(o) >= 1)};")
    more = [f"(cnt[{r}] & {P(lambda o, r=r: nred(o) >= r + 2)})" for r in range(max(0, RMAX - 1))]
    L.append(f"    wire next_red = zstart ? has_red : ({_or(more)});  // a 2 pi step follows")
    L.append("    // one-hot component of the vector: by axis, its u (axis + 1) and v (axis + 2)")
    L.append(f"    wire [2:0] ax1h = {_cat([P(lambda o, a=a: o.axis == a) for a in range(3)])};")
    L.append("    wire [2:0] u1h = {ax1h[1:0], ax1h[2]};")
    L.append("    wire [2:0] v1h = {ax1h[0], ax1h[2:1]};")
    L.append(f"    wire b_is_u = gain_now || {P(lambda o: o.kind == OP_ROT_QUARTER and o.pre == 2)};"
             "  // operand b of the u adder is u")
    ti = [f"cnt[{p - 2}]" if 0 <= p - 2 < NCNT else "1'b0" for p in range(WT)]
    tg = [_any("cnt", NCNT, [k for k in range(NC) if (c.csd[k][0] + 2) % WT == p]) for p in range(WT)]
    L.append(f"    wire [{WT - 1}:0] tap_i = {_cat(ti)};  // tap positions (s + 2) mod WT: micro-rotation")
    L.append(f"    wire [{WT - 1}:0] tap_g = {_cat(tg)};  // ... gain term")
    L.append(f"    wire hit_i = {_or(f'(cnt[{k}] & t[{WT - 1 - k}])' for k in range(N))};  // t + s == WT - 1")
    L.append(f"    wire hit_g = {_or(f'(cnt[{k}] & t[{WT - 1 - s}])' for k, (s, _) in enumerate(c.csd))};")
    # the joint term's word: q << AG (a joint rotation), q << LSH (a joint translation)
    jw = []
    for k, op in enumerate(ops):
        if op.kind in (OP_ROT_JOINT, OP_ADD_JOINT):
            sh = c.AG if op.kind == OP_ROT_JOINT else c.LSH
            bits = [f"q{op.joint}[{_qbit(b, sh, Wi)}]" if _qbit(b, sh, Wi) >= 0 else "1'b0"
                    for b in range(WT)]
            jw.append(f"({{{WT}{{pc[{k}]}}}} & {_cat(bits)})")
    L.append(f"    wire [{WT - 1}:0] jw_w = {_or(jw) if jw else lit(WT, mask(0, WT))};")
    L.append(f"    wire cneg = {_any('cnt', NCNT, [k for k, (_, g) in enumerate(c.csd) if g < 0])};")
    sg = [f"(pc[{k}] & {_any('cnt', NCNT, [b for b in range(N) if (op.sigma >> b) & 1])})"
          for k, op in enumerate(ops) if op.kind == OP_ROT_CONST]
    L.append(f"    wire sigma = {_or(sg)};")
    # Z's constant word: the offset (START), 2 pi (RED), pi (PRE), atan 2^-cnt (ITER)
    zo = [f"({{{WT}{{pc[{k}]}}}} & {lit(WT, mask(c.joints[op.joint]['offset'], WT))})"
          for k, op in enumerate(ops) if op.kind == OP_ROT_JOINT and c.joints[op.joint]["offset"]]
    at = [f"({{{WT}{{cnt[{k}]}}}} & {lit(WT, mask(c.atan[k], WT))})" for k in range(N)]
    L.append(f"    wire [{WT - 1}:0] zoff_w = {_or(zo) if zo else lit(WT, mask(0, WT))};")
    L.append(f"    wire [{WT - 1}:0] atan_w = {_or(at)};")
    L.append(f"    wire [{WT - 1}:0] kz_w = zstart ? zoff_w : (red_now ? {lit(WT, mask(c.two_pi_z, WT))} :"
             f" (pre_now ? {lit(WT, mask(c.pi_z, WT))} : atan_w));")
    va = [f"(pc[{k}] & {tbit(op.value if op.kind == OP_ADD_CONST else c.joints[op.joint]['offset'])})"
          for k, op in enumerate(ops) if op.kind in (OP_ADD_CONST, OP_ADD_JOINT)]
    L.append(f"    wire value_t = {_or(va)};")
    live = [P(lambda o, i=i: o.kind in (OP_ROT_JOINT, OP_ROT_CONST) and (o.live >> i) & 1) for i in range(4)]
    L.append(f"    wire [3:0] live = {_cat(live)};")
    ctl = _Ctl()
    # stage 2: the taps and the joint term
    ctl.add("tsel", WT, "gain_now ? tap_g : tap_i", 2)
    # past the top (t + s >= WT): keep the sign bit, read where t + s == WT - 1
    ctl.add("hit", 1, "gain_now ? hit_g : hit_i", 2)
    ctl.add("keep", 1, "!t0 && (k2_keep || k2_hit)", 2)  # k2_* of the clock before, same word
    # the joint term: the word, loaded at bit 0 and shifted; its bit used at stage 1
    ctl.add("jw", WT, f"t0 ? jw_w : {{1'b0, k2_jw[{WT - 1}:1]}}", 2)
    ctl.add("qb", 1, "k2_jw[0]", 1, first=1)
    # stage 1: operands
    ctl.add("asu", 3, "iter_now ? u1h : 3'd0", 1)        # operand a of the u (v) adder, rotation
    ctl.add("asv", 3, "iter_now ? v1h : 3'd0", 1)
    ctl.add("acc", 1, "gain_now && !cnt[0]", 1)          # ... the accumulator, gain terms
    ctl.add("bsu", 3, "b_is_u ? u1h : v1h", 1)           # operand b (the tap) of the u (v) adder
    ctl.add("bsv", 3, "b_is_u ? v1h : u1h", 1)
    ctl.add("qinu", 1, P(lambda o: o.kind == OP_ROT_QUARTER and o.pre in (1, 2)), 1)  # ~b
    ctl.add("qinv", 1, P(lambda o: o.kind == OP_ROT_QUARTER and o.pre != 1), 1)
    ctl.add("flc", 1, f"iter_now && cnt[0] && {P(lambda o: o.kind == OP_ROT_CONST and o.pre & 1)}", 1)
    ctl.add("flj", 1, "iter_now && cnt[0] && is_jrot", 1)  # pre-rotation if gt | lt
    ctl.add("subcu", 1, "(gain_now && cneg) || (is_crot && iter_now && sigma)", 1)
    ctl.add("subcv", 1, "(gain_now && cneg) || (is_crot && iter_now && !sigma)", 1)
    ctl.add("subj", 1, "is_jrot && iter_now", 1)           # sub from the sign of Z
    ctl.add("zst", 1, "zstart", 1)
    ctl.add("zsg", 1, "red_now || pre_now", 1)            # Z's sub: gt (RED, PRE) or sigma
    # Z's constant: the word, loaded at bit 0 and shifted (bit 0 is bit t)
    ctl.add("kz", WT, f"t0 ? kz_w : {{1'b0, k2_kz[{WT - 1}:1]}}", 2)
    ctl.add("zkc", 1, "k2_kz[0]", 1, first=1)
    ctl.add("val", 1, "value_t", 1)                       # the translation's constant, bit t
    ctl.add("t0", 1, "t0", 1)   # bit 0 next: the carry flip-flops take the carry-in (k2: a clock ahead)
    # stage 0: the adders and the write-back
    ctl.add("ax", 3, "ax1h", 0)
    ctl.add("kc", 1, f"next_red ? {tbit(c.pi_z)} : {tbit(c.pi_half_z)}", 0)
    ctl.add("zwe", 1, "is_jrot && !gain_now", 0)
    ctl.add("zupd", 1, "is_jrot && !gain_now && wend", 0)
    ctl.add("cupd", 1, "is_jrot && (zstart || red_now) && wend", 0)
    ctl.add("gain", 1, "gain_now", 0)
    ctl.add("we", 4, "{4{qt_now}} | (live & {4{iter_now || gain_last}})", 0, reset=True)
    ctl.add("add", 1, "is_add", 0, reset=True)
    ctl.add("last", 1, f"run && adv && pc[{nops - 1}]", 0, reset=True)
    L += ctl.decls()
    L += ctl.always()

    # ---- stage 0: the adders and the write-back ----------------------------------------------
    ad = _Adders("k1_t0")
    L.append("    reg za, zb, pa, s1;")
    for i in range(4):
        L.append(f"    reg opa_u{i}, opa_v{i}, opb_u{i}, opb_v{i};")
    for i in range(4):
        ad.add(L, f"au{i}", f"opa_u{i}", f"opb_u{i}", "sub_u_n")
        ad.add(L, f"av{i}", f"opa_v{i}", f"opb_v{i}", "sub_v_n")
    zs = ad.add(L, "az", "za", "zb", "zsub_n")
    # compare the new Z with +-pi before a 2 pi step, with +-pi/2 before the pre-rotation
    chi = ad.add(L, "ch", "k0_kc", f"!{zs}", "1'b1")      # K - Z < 0: Z > K
    clo = ad.add(L, "cl", zs, "k0_kc", "1'b0")           # Z + K < 0: Z < -K
    # the translation's first adder, (q << LSH) + offset, runs one clock ahead (stage 1)
    s1n = ad.add(L, "aq", "k1_qb", "k1_val", "1'b0", t0_next="k2_t0")
    ps = ad.add(L, "ap", "pa", "s1", "1'b0")
    for i in range(4):
        for k in range(3):
            w = comps[i][k]
            terms = [(f"k0_ax[{(k + 2) % 3}] & k0_we[{i}]", f"au{i}_s"),
                     (f"k0_ax[{(k + 1) % 3}] & k0_we[{i}]", f"av{i}_s")]
            if i == 0:
                terms.append((f"k0_ax[{k}] & k0_add", ps))
            for m, (sel, _) in enumerate(terms):
                L.append(f"    wire {w}_w{m} = {sel};")
            ors = " | ".join(f"({w}_w{m} & {src})" for m, (_, src) in enumerate(terms))
            none = " | ".join(f"{w}_w{m}" for m in range(len(terms)))
            L.append(f"    wire {w}_d = {ors} | (!({none}) & {w}[0]);")

    # ---- stage 1: operand flip-flops for the next clock ----------------------------------------
    # the decisions of the next clock from zsgn, gt and lt as they will be then; the new bit
    # of Z arrives last: both cases (_1, _0) from the flip-flops, then chosen by it
    late = [("chi", "k0_kc ^ {nz} ^ ch_cy"), ("clo", "{z} ^ k0_kc ^ cl_cy"),
            ("gt", "k0_cupd ? chi{s} : gt"), ("lt", "k0_cupd ? clo{s} : lt"),
            ("zsgn", "k0_zupd ? {z} : zsgn"),
            ("sub_u", "k1_subcu | (k1_subj & !zsgn{s})"), ("sub_v", "k1_subcv | (k1_subj & zsgn{s})"),
            ("zsub", "k1_zsg ? gt{s} : (k1_subj & !zsgn{s})"),
            # Z's operand b: the constant XOR sub; a 2 pi or pi step (RED, PRE) subtracts if
            # gt, adds if lt, else leaves Z
            ("zb", "k1_zsg ? (gt{s} ? !k1_zkc : (lt{s} & k1_zkc)) : (k1_zkc ^ (k1_subj & !zsgn{s}))")]
    for v, zv, nzv in ((1, "1'b1", "1'b0"), (0, "1'b0", "1'b1")):
        for nm, e in late:
            L.append(f"    wire {nm}_{v} = " + e.format(z=zv, nz=nzv, s=f"_{v}") + ";")
    for nm in ("sub_u", "sub_v", "zsub", "zb"):
        L.append(f"    wire {nm}_n = {zs} ? {nm}_1 : {nm}_0;")
    L.append("    wire flip_n = k1_flc | (k1_flj & (gt | lt));  // ones'-complement pre-rotation")
    for i in range(4):
        x, y, zc = comps[i]
        L.append(f"    wire [2:0] v{i}_n = {{{zc}[1], {y}[1], {x}[1]}};  // bits 0 at the next clock")
        L.append(f"    wire [2:0] v{i}_tp = {{{zc}_tp, {y}_tp, {x}_tp}};")
    # ---- stage 2: taps ------------------------------------------------------------------------
    for vec in comps:
        L.append(f"    reg {', '.join(w + '_tp' for w in vec)};  // shifted-operand bit, next clock")

    # ---- output rounding: the truncated words and their increments into o_data and o_cy,
    # then the increment RB bits per clock: the low RB bits of a word plus its carry go to the
    # top, its carry out to o_cy; after Wo / RB clocks the words are back in place
    order = [(0, 0), (0, 1), (0, 2)] + [(1 + a, k) for k in range(3) for a in range(3)]
    trunc, inc, step = [], [], []
    for f, (i, k) in enumerate(order):
        w = comps[i][k]
        trunc.append(_cat([f"{w}[{min(b, WT - 1)}]" for b in range(OS, OS + Wo)]))
        st = f"(|{w}[{OS - 2}:0])" if OS >= 2 else "1'b0"
        inc.append(rne_up(f"{w}[{OS - 1}]", st, f"{w}[{OS}]"))   # kh_round_shr
        lo = f * Wo
        low = _cat([f"o_data[{lo + b}] ^ o_c{f}[{b}]" for b in range(RB)])
        step.append(f"{{{low}, o_data[{lo + Wo - 1}:{lo + RB}]}}" if RB < Wo else low)
        cys = [" & ".join([f"o_cy[{f}]"] + [f"o_data[{lo + b}]" for b in range(m)])
               for m in range(RB + 1)]
        L.append(f"    wire [{RB}:0] o_c{f} = {_cat(cys)};")

    # ---- joint limits: the high and low halves of q compared at the input (s_lim), their
    # combination one clock later (oor_n)
    H = Wi // 2
    for j, jt in enumerate(c.joints):
        lo_h, lo_l = jt["lo"] >> H, jt["lo"] & ((1 << H) - 1)
        hi_h, hi_l = jt["hi"] >> H, jt["hi"] & ((1 << H) - 1)
        qh, qlo = f"$signed(s_q{j}[{Wi - 1}:{H}])", f"s_q{j}[{H - 1}:0]"
        parts = [f"{qlo} < {H}'d{lo_l}" if lo_l > 0 else "1'b0",
                 f"{qh} == {lit(Wi - H, lo_h, signed=True)}",
                 f"{qh} < {lit(Wi - H, lo_h, signed=True)}" if lo_h > -(1 << (Wi - H - 1)) else "1'b0",
                 f"{qlo} > {H}'d{hi_l}" if hi_l < (1 << H) - 1 else "1'b0",
                 f"{qh} == {lit(Wi - H, hi_h, signed=True)}",
                 f"{qh} > {lit(Wi - H, hi_h, signed=True)}" if hi_h < (1 << (Wi - H - 1)) - 1 else "1'b0"]
        L.append(f"    wire [5:0] s_lim{j} = {_cat([f'({x})' for x in parts])};  // q > hi, q < lo")
        L.append(f"    reg [5:0] lim{j};")
    oor_bits = [f"(lim{j}[5] | (lim{j}[4] & lim{j}[3]) | lim{j}[2] | (lim{j}[1] & lim{j}[0]))"
                for j in range(n)]
    L.append(f"    wire [{n - 1}:0] oor_n = {_cat(oor_bits)};")

    # ---- datapath registers -----------------------------------------------------------------
    L.append("    wire load = (state == S_IDLE) && s_valid;")
    L += ad.decls()
    L.append("    always @(posedge clk) begin")
    L += ad.updates(8)
    L.append("        if (load) begin")
    for j in range(n):
        L.append(f"            q{j} <= s_q{j};")
        L.append(f"            lim{j} <= s_lim{j};")
    L.append(f"            // the initial words, rotated back by the {AHEAD} clocks before the program")
    for i in range(4):
        for k in range(3):
            L.append(f"            {comps[i][k]} <= {lit(WT, mask(_rotl(WT, c.init[i][k], AHEAD), WT))};")
    L.append("        end else begin")
    L += [f"            {w} <= {{{w}_d, {w}[{WT - 1}:1]}};" for vec in comps for w in vec]
    L.append("        end")
    L.append(f"        if (k0_zwe) z <= {{{zs}, z[{WT - 2}:1]}};")
    L.append("        if (k0_gain) begin")
    for i in range(4):
        L.append(f"            a{i}u <= {{au{i}_s, a{i}u[{WT - 2}:1]}};")
        L.append(f"            a{i}v <= {{av{i}_s, a{i}v[{WT - 2}:1]}};")
    L.append("        end")
    L.append(f"        if (k0_zupd) zsgn <= {zs};")
    L.append("        if (k0_cupd) begin")
    L.append(f"            gt <= {chi};")
    L.append(f"            lt <= {clo};")
    L.append("        end")
    L.append("        // stage 1")
    for i in range(4):
        L.append(f"        opa_u{i} <= ((|(v{i}_n & k1_asu)) ^ flip_n) | (a{i}u[0] & k1_acc);")
        L.append(f"        opa_v{i} <= ((|(v{i}_n & k1_asv)) ^ flip_n) | (a{i}v[0] & k1_acc);")
        L.append(f"        opb_u{i} <= (|(v{i}_tp & k1_bsu)) ^ flip_n ^ k1_qinu ^ sub_u_n;")
        L.append(f"        opb_v{i} <= (|(v{i}_tp & k1_bsv)) ^ flip_n ^ k1_qinv ^ sub_v_n;")
    L.append("        za <= k1_zst ? k1_qb : z[0];")
    L.append("        zb <= zb_n;")
    L.append("        pa <= |(v0_n & k1_ax);")
    L.append(f"        s1 <= {s1n};")
    L.append("        // stage 2")
    L += [f"        {w}_tp <= k2_keep ? {w}_tp : (|({w} & k2_tsel));" for vec in comps for w in vec]
    L.append("    end")

    # ---- control: the sequencer ----------------------------------------------------------
    cinc = f"{{cnt[{NCNT - 2}:0], 1'b0}}" if NCNT > 1 else "1'b0"
    L.append("    always @(posedge clk) begin")
    L.append("        opend <= is_add || qt_now || gain_last;")
    L.append("        nx_ph[P_START] <= is_add || qt_now || gain_last;")
    L.append("        nx_ph[P_RED] <= (zstart && is_jrot && has_red) || (red_now && next_red);")
    L.append("        nx_ph[P_PRE] <= (zstart && is_jrot && !has_red) || (red_now && !next_red);")
    L.append(f"        nx_ph[P_ITER] <= pre_now || (iter_now && !cnt[{N - 1}]);")
    L.append(f"        nx_ph[P_GAIN] <= (iter_now && cnt[{N - 1}]) || (gain_now && !gain_last);")
    L.append("        nx_c0 <= is_add || qt_now || gain_last || (zstart && is_jrot) || pre_now ||")
    L.append(f"                 (iter_now && cnt[{N - 1}]);")
    L.append("        if (load) begin")
    L.append(f"            pc <= {lit(nops + 1, mask(1, nops + 1))};")
    L.append("            ph <= 5'd1 << P_START;")
    L.append(f"            cnt <= {lit(NCNT, mask(1, NCNT))};")
    L.append(f"            t <= {lit(WT, mask(1, WT))};")
    L.append("        end else if (run) begin")
    L.append(f"            t <= {{t[{WT - 2}:0], t[{WT - 1}]}};")
    L.append("            if (wend) begin")
    L.append(f"                if (opend) pc <= {{pc[{nops - 1}:0], 1'b0}};")
    L.append("                ph <= nx_ph;")
    L.append(f"                cnt <= nx_c0 ? {lit(NCNT, mask(1, NCNT))} : {cinc};")
    L.append("            end")
    L.append("        end")
    L.append(f"        if (rst || stop) pc <= {lit(nops + 1, mask(1 << nops, nops + 1))};  // no program")
    L.append("    end")

    # ---- control: the handshake, the limits, the output -------------------------------------
    L.append("    always @(posedge clk) begin")
    L.append("        fin <= k0_last;  // the program's last clock was the previous one")
    L.append("        chk <= load;  // the clock after the input handshake: the limits are known")
    L.append("        if (chk) begin")
    L.append("            oor <= oor_n;")
    L.append("            bad <= |oor_n;")
    L.append("        end")
    L.append("        stop <= chk && (|oor_n);  // out of range: the program stops, a zero pose")
    L.append("        if (rst) begin")
    L.append("            state <= S_IDLE;")
    L.append("            o_valid <= 1'b0;")
    L.append("            fin <= 1'b0;")
    L.append("            chk <= 1'b0;")
    L.append("            stop <= 1'b0;")
    L.append("        end else begin")
    L.append("            case (state)")
    L.append("            S_IDLE: if (s_valid) state <= S_RUN;")
    L.append("            S_RUN: begin")
    L.append("                if (stop) state <= S_OUT;")
    L.append("                if (fin) begin")
    L.append(f"                    o_data <= {_cat(trunc)};")
    L.append(f"                    o_cy <= {_cat(inc)};")
    L.append(f"                    o_blk <= {clog2(NB)}'d0;")
    L.append("                    state <= S_OUT;")
    L.append("                end")
    L.append("            end")
    L.append("            S_OUT: begin")
    L.append("                if (!o_valid) begin")
    L.append("                    if (bad) begin")
    L.append(f"                        o_data <= {12 * Wo}'d0;")
    L.append("                        o_valid <= 1'b1;")
    L.append("                    end else begin")
    L.append(f"                        o_data <= {_cat(step)};")
    L.append(f"                        o_cy <= {_cat([f'o_c{f}[{RB}]' for f in range(12)])};")
    L.append(f"                        o_blk <= o_blk + {clog2(NB)}'d1;")
    L.append(f"                        if (o_blk == {clog2(NB)}'d{NB - 1}) o_valid <= 1'b1;")
    L.append("                    end")
    L += out_state_end()
    return "\n".join(L) + "\n", total, total + 1
