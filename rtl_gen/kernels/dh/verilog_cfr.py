"""Pipelined CFR-CORDIC DH core (II = 1) for one robot, constants folded: seed 001's "parallel
(CFR)" processing element, bit-exact with hls/kernels/kh_dh_fk_cfr.c (contract: rtl_gen/kernels/dh/cfr.py).

No carry propagates inside the chain: every component is a carry-save pair (s: CW bits, c:
CW - 2 bits), and every stage is at most two carry-save adders and a 2-bit fixup. Layout:
  stage 0      the joint values and their limit checks (as the conventional core)
  translations one carry-save adder and the fixup per component, a stage per group
  joint angle  offset, 2 pi steps and the pi pre-rotation (carry-propagate: the input side),
               then the redundant recurrence U, one micro-step per stage, running one stage
               ahead of the vectors: each stage estimates a few top bits of U (a short
               addition), selects sigma in {-1, 0, +1} and registers it with the next U
  micro-step   u -= sigma (v >> k), v += sigma (u >> k): two carry-save adders each (the
               shifted sum and carry words), then the fixup; a constant angle's directions
               are wiring
  gain         the chain of carry-save adders over the CSD terms, two per stage
  quarter turn wiring and a 2-bit decrement (the -x - 2 negation)
  output       one carry-propagate addition s + c, then round half to even (two stages)
Components known to be constant are folded with rtl_gen/kernels/dh/cfr.py's own word functions, so the
constants in the Verilog are the pairs the C model has at that point.
"""
from __future__ import annotations

from . import cfr
from .arith import DhCore, OP_ADD_CONST, OP_ROT_JOINT
from ...hdl.signal import lit, mask
from ...hdl.pipeline import StallPipe, ram_delay_module
from .verilog_pipe import (RAM_MIN_DELAY, Val, angle_input, angle_stages, joint_inputs, module_text,
                           output_stage, ProgramWalk)


class CsVal:
    """A carry-save component: a constant pair (ints) or a pair of signal names."""
    __slots__ = ("k", "s", "c")

    def __init__(self, k: tuple[int, int] | None = None, s: str | None = None, c: str | None = None):
        self.k, self.s, self.c = k, s, c

    def is_const(self) -> bool:
        return self.k is not None


class CfrPipe(StallPipe):
    """The pipeline (hdl.pipeline.StallPipe, every word signed) with the carry-save word
    operations of the CFR-CORDIC rotations on it."""

    def __init__(self, tag: str, cw: int):
        super().__init__(signed=True)
        self.cw = cw
        self.cs = cfr.CS(cw)

    # words as Verilog expressions (unsigned, CW bits)
    def s_text(self, x: CsVal) -> str:
        return lit(self.cw, mask(x.k[0], self.cw)) if x.is_const() else x.s

    def c_text(self, x: CsVal) -> str:
        """The carry word zero-extended to CW bits."""
        return lit(self.cw, mask(x.k[1], self.cw)) if x.is_const() else f"{{2'b00, {x.c}}}"

    def uwire(self, base: str, w: int, expr: str, partial: bool = False) -> str:
        """An unsigned wire; partial: only some of its bits are read (lint waiver)."""
        nm = self.name(base)
        line = f"    wire [{w - 1}:0] {nm} = {expr};"
        if partial:
            line = f"    /* verilator lint_off UNUSEDSIGNAL */{line[3:]}  /* verilator lint_on UNUSEDSIGNAL */"
        self.body.append(line)
        return nm

    def shr_words(self, x: CsVal, k: int) -> tuple[str, str]:
        """(s >>> k, c >> k) as CW-bit expressions."""
        W = self.cw
        if x.is_const():
            s, c = cfr.CS.shr(x.k, k)
            return lit(W, mask(s, W)), lit(W, mask(c, W))
        if k == 0:
            return x.s, f"{{2'b00, {x.c}}}"
        s = f"{{{{{k}{{{x.s}[{W - 1}]}}}}, {x.s}[{W - 1}:{k}]}}"
        c = f"{{{k + 2}'d0, {x.c}[{W - 3}:{k}]}}" if k <= W - 3 else lit(W, mask(0, W))
        return s, c

    def csa(self, a: str, b: str, d: str, cin: str) -> tuple[str, str]:
        """Raw carry-save adder of three CW-bit words: (sum, carry << 1 | cin) wires."""
        W = self.cw
        s = self.uwire("cs", W, f"{a} ^ {b} ^ {d}")
        # (the top majority bit leaves the word)
        m = self.uwire("cm", W, f"({a} & {b}) | ({a} & {d}) | ({b} & {d})", partial=True)
        c = self.uwire("cc", W, f"{{{m}[{W - 2}:0], {cin}}}")
        return s, c

    def fixup_reg(self, s: str, c: str) -> CsVal:
        """The invariant back (2-bit add of the top bits), registered."""
        W = self.cw
        top = self.uwire("ft", 2, f"{s}[{W - 1}:{W - 2}] + {c}[{W - 1}:{W - 2}]")
        cl = self.uwire("fc", W - 2, f"{c}[{W - 3}:0]")
        rs = self.new_reg("s", W, f"{{{top}, {s}[{W - 3}:0]}}")
        rc = self.new_reg("c", W - 2, cl)
        return CsVal(s=rs, c=rc)

    def neg(self, x: CsVal) -> CsVal:
        """-x - 2: wiring and a 2-bit decrement of s's top bits."""
        if x.is_const():
            return CsVal(k=self.cs.neg(x.k))
        W = self.cw
        top = self.uwire("nt", 2, f"~{x.s}[{W - 1}:{W - 2}] - 2'd1")
        s = self.uwire("ns", W, f"{{{top}, ~{x.s}[{W - 3}:0]}}")
        c = self.uwire("nc", W - 2, f"~{x.c}")
        return CsVal(s=s, c=c)

    def cond_neg(self, x: CsVal, pre: str) -> CsVal:
        """pre ? -x - 2 : x."""
        n = self.neg(x)
        W = self.cw
        if x.is_const():
            s = self.uwire("ps", W, f"{pre} ? {lit(W, mask(n.k[0], W))} : {lit(W, mask(x.k[0], W))}")
            c = self.uwire("pc", W - 2, f"{pre} ? {lit(W - 2, mask(n.k[1], W - 2))} : {lit(W - 2, mask(x.k[1], W - 2))}")
        else:
            s = self.uwire("ps", W, f"{pre} ? {n.s} : {x.s}")
            c = self.uwire("pc", W - 2, f"{pre} ? {n.c} : {x.c}")
        return CsVal(s=s, c=c)

    def add_cs(self, x: CsVal, y: tuple[str, str], nz: str, inv: str) -> CsVal:
        """x + (nz ? (inv ? -y : y) : 0), y a pair of CW-bit word expressions; nz and inv
        Verilog booleans (1'b0 / 1'b1 when constant)."""
        W = self.cw
        if nz == "1'b0":
            b1 = b2 = lit(W, mask(0, W))
            cin = "1'b0"
        elif nz == "1'b1" and inv in ("1'b0", "1'b1"):
            b1 = f"(~{y[0]})" if inv == "1'b1" else y[0]
            b2 = f"(~{y[1]})" if inv == "1'b1" else y[1]
            cin = inv
        else:
            b1 = f"({{{W}{{{nz}}}}} & ({y[0]} ^ {{{W}{{{inv}}}}}))"
            b2 = f"({{{W}{{{nz}}}}} & ({y[1]} ^ {{{W}{{{inv}}}}}))"
            cin = f"({nz} & {inv})"
        s1, c1 = self.csa(self.s_text(x), self.c_text(x), b1, cin)
        s2, c2 = self.csa(s1, c1, b2, cin)
        return self.fixup_reg(s2, c2)

    def add_word(self, x: CsVal, k: str) -> CsVal:
        s, c = self.csa(self.s_text(x), self.c_text(x), k, "1'b0")
        return self.fixup_reg(s, c)


def emit_cfr(c: DhCore, tag: str, banner: str) -> tuple[dict[str, str], int]:
    """{file name: text} (the core and its delay-line RAM) and the latency in cycles."""
    x = c.cfr
    IW, N, W = c.IW, c.N, x.CW
    P = CfrPipe(tag + "_cfr", W)
    top = f"kh_dh_{tag}_cfr"
    ram_mod = f"kh_dh_{tag}_cfr_dly"
    CS = P.cs

    # ---- stage 0: joint values and limit checks (as the conventional core) -----------------
    oor0, J = joint_inputs(P, c)

    state = [[CsVal(k=(v, 0)) for v in vec] for vec in c.init]

    def advance(keep: set, d: int):
        """Every signal component not in keep waits d stages."""
        sigs = [(i, k) for i in range(4) for k in range(3) if (i, k) not in keep and not state[i][k].is_const()]
        words = []
        for i, k in sigs:
            words += [(state[i][k].s, W), (state[i][k].c, W - 2)]
        outs = P.delay_lines(words, d, RAM_MIN_DELAY)
        for m, (i, k) in enumerate(sigs):
            state[i][k] = CsVal(s=outs[2 * m], c=outs[2 * m + 1])

    def ext(sig: str, w: int) -> str:
        """A w-bit signed signal sign-extended to CW bits."""
        return f"{{{{{W - w}{{{sig}[{w - 1}]}}}}, {sig}}}" if W > w else sig

    def translation(cur: CsVal, o, stage: int) -> CsVal:
        kw = lit(W, mask(o.value, W)) if o.kind == OP_ADD_CONST else ext(J.length(o.joint, stage), IW)
        return P.add_word(cur, kw)

    walk = ProgramWalk(c, state, advance, lambda cur, k: CsVal(k=CS.add_word(cur.k, k)), translation, P.neg)
    for k, op, u, v in walk.rotations():
        live = c.cfr_live[k]
        stage = walk.stage
        # ---- a rotation --------------------------------------------------------------------
        turning = [i for i in range(4) if (live >> i) & 1]
        if op.kind == OP_ROT_JOINT:
            jt = c.joints[op.joint]
            lead = angle_stages(jt["n_red"]) + 1  # angle_input, then the first sigma
            if stage < lead:
                advance(set(), lead - stage)
                stage = lead
            ZW, UW = c.ZW, x.UW
            pre_r, z0 = angle_input(P, c, op.joint, J.angle(op.joint, stage - lead))
            # the redundant recurrence: stage t computes sigma_t from U_t and U_(t+1)
            if UW > ZW:
                us = P.uwire("u0", UW, f"{{{{{UW - ZW}{{{z0}[{ZW - 1}]}}}}, {z0}}}")
            else:   # |Z_0| <= pi/2 needs fewer bits than the reductions before it
                P.partly_used.add(z0)
                us = P.uwire("u0", UW, f"{z0}[{UW - 1}:0]")
            uc = P.uwire("uc0", UW, lit(UW, mask(0, UW)))
            pre = P.delay_lines([(pre_r, 1)], 1, RAM_MIN_DELAY)[0]
            sig = []                       # (pos, neg) registers of each micro-step
            E, ES, EW = x.EW, x.ES, x.EW
            half = 1 << (x.t - 1)
            for m, (kk, corr, three) in enumerate(x.steps):
                e = P.uwire("e", E, f"{us}[{UW - 1}:{ES}] + {uc}[{UW - 1}:{ES}]", partial=not three)
                if three:
                    pos = P.new_wire("sp", 1, f"$signed({e}) >= {lit(EW, half, signed=True)}")
                    neg = P.new_wire("sn", 1, f"$signed({e}) < {lit(EW, -half, signed=True)}")
                else:
                    pos = P.new_wire("sp", 1, f"!{e}[{E - 1}]")
                    neg = P.new_wire("sn", 1, f"{e}[{E - 1}]")
                # delay each sigma to its micro-step's stage (micro-step m runs at stage + 1 + m)
                sig.append((P.new_reg("sgp", 1, pos), P.new_reg("sgn", 1, neg)))
                if m + 1 < len(x.steps):
                    A = x.const[m]
                    d = P.uwire("ud", UW, f"{pos} ? {lit(UW, mask(~A, UW))} : ({neg} ? {lit(UW, mask(A, UW))} : {lit(UW, mask(0, UW))})")
                    # (the doubling shifts the top bits out)
                    ts = P.uwire("ts", UW, f"{us} ^ {uc} ^ {d}", partial=True)
                    tm = P.uwire("tm", UW, f"({us} & {uc}) | ({us} & {d}) | ({uc} & {d})", partial=True)
                    tc = P.uwire("tc", UW, f"{{{tm}[{UW - 2}:0], {pos}}}", partial=True)
                    if corr:
                        us, uc = P.new_reg("us", UW, ts), P.new_reg("uc", UW, tc)
                    else:
                        us = P.new_reg("us", UW, f"{{{ts}[{UW - 2}:0], 1'b0}}")
                        uc = P.new_reg("uc", UW, f"{{{tc}[{UW - 2}:0], 1'b0}}")
                    if m + 2 == len(x.steps):   # the last U only gives its estimate
                        P.partly_used |= {us, uc}
            steps = [(kk, sig[m][0], sig[m][1], m) for m, (kk, _, _) in enumerate(x.steps)]
            csd = x.csd
        else:
            pre = "1'b1" if op.pre else "1'b0"
            steps = [(j, "1'b1" if (op.sigma >> j) & 1 else "1'b0", "1'b0" if (op.sigma >> j) & 1 else "1'b1", j)
                     for j in range(N)]
            csd = c.csd
        # micro-steps: stage + 1 .. stage + M
        cur = {i: [state[i][u], state[i][v]] for i in turning}
        for t, (kk, pos, neg, m) in enumerate(steps):
            nxt = {}   # (a joint's sigma_t registers are at stage + t already)
            for i in turning:
                U, V = cur[i]
                if t == 0 and pre != "1'b0":
                    if pre == "1'b1":
                        U, V = P.neg(U), P.neg(V)
                    else:
                        U, V = P.cond_neg(U, pre), P.cond_neg(V, pre)
                sg = 0 if pos == neg == "1'b0" else (1 if pos == "1'b1" else (-1 if neg == "1'b1" else None))
                if U.is_const() and V.is_const() and sg is not None:
                    nu, nv = CS.rotate(U.k, V.k, sg, kk)
                    nxt[i] = [CsVal(k=nu), CsVal(k=nv)]
                    continue
                nz = "1'b1" if sg in (1, -1) else ("1'b0" if sg == 0 else P.new_wire("nz", 1, f"{pos} | {neg}"))
                bu, bv = P.shr_words(U, kk), P.shr_words(V, kk)
                nu = P.add_cs(U, bv, nz, pos)    # u -= sigma (v >> k)
                nv = P.add_cs(V, bu, nz, neg)    # v += sigma (u >> k)
                nxt[i] = [nu, nv]
            cur = nxt
        M = len(steps)
        # gain: the carry-save chain over the CSD terms, two adders per stage
        nneg = sum(1 for _, g in csd if g < 0)
        assert len(csd) >= 2, "a gain of one CSD digit is a power of two"
        n_csa = 2 * len(csd) - 2
        gstages = (n_csa + 1) // 2
        for i in turning:
            for side in range(2):
                X = cur[i][side]
                if X.is_const():
                    cur[i][side] = CsVal(k=CS.gain(X.k, csd))
                    continue
                words = []
                for g, (sh, sgn) in enumerate(csd):
                    ws, wc = P.shr_words(X, sh)
                    if sgn < 0:
                        ws, wc = f"(~{ws})", f"(~{wc})"
                    words.append((ws, wc))
                acc_s, acc_c = P.uwire("gs", W, words[0][0]), P.uwire("gc", W, words[0][1])
                flat = [w for pair in words[1:] for w in pair]
                Xs, Xc = X.s, X.c
                for gst in range(gstages):
                    # this stage's words from X delayed by gst stages (one more register each)
                    if gst > 0:
                        Xs, Xc = P.delay_lines([(Xs, W), (Xc, W - 2)], 1, RAM_MIN_DELAY)
                        P.partly_used |= {Xs, Xc}   # later terms use only the shifted bits
                        Xd = CsVal(s=Xs, c=Xc)
                        words_d = []
                        for sh, sgn in csd:
                            ws, wc = P.shr_words(Xd, sh)
                            if sgn < 0:
                                ws, wc = f"(~{ws})", f"(~{wc})"
                            words_d += [ws, wc]
                        flat_d = words_d[2:]
                    else:
                        flat_d = flat
                    for r in range(2):
                        idx = 2 * gst + r
                        if idx >= n_csa:
                            break
                        acc_s, acc_c = P.csa(acc_s, acc_c, flat_d[idx], "1'b1" if idx < 2 * nneg else "1'b0")
                    if gst + 1 < gstages:
                        acc_s, acc_c = P.new_reg("gs", W, acc_s), P.new_reg("gc", W, acc_c)
                cur[i][side] = P.fixup_reg(acc_s, acc_c)
        for i in turning:
            state[i][u], state[i][v] = cur[i]
        depth = M + gstages
        advance({(i, u) for i in turning} | {(i, v) for i in turning}, depth)
        walk.stage = stage + depth

    # ---- output: one carry-propagate addition, then the rounding ------------------------------
    vals = [[None] * 3 for _ in range(4)]
    for i in range(4):
        for kk in range(3):
            xv = state[i][kk]
            if xv.is_const():
                vals[i][kk] = Val(const=CS.value(xv.k))
            else:
                P.body.append("    /* verilator lint_off UNUSEDSIGNAL */  // the sum fits IW bits")
                sm = P.uwire("sum", W, f"{xv.s} + {{2'b00, {xv.c}}}")
                P.body.append("    /* verilator lint_on UNUSEDSIGNAL */")
                vals[i][kk] = Val(expr=P.new_reg("v", IW, f"{sm}[{IW - 1}:0]"))
    outs, oor_out, stage = output_stage(P, c, vals, oor0, walk.stage + 1)
    nst = stage + 1
    L, latency = module_text(P, c, top, ram_mod, banner, nst, outs, oor_out)
    return {f"{top}.v": "\n".join(L) + "\n", f"{ram_mod}.v": ram_delay_module(ram_mod, banner)}, latency
