"""Pipelines: named stage registers that all advance on one enable (or run free), a valid bit per
stage, and bare module ports (clk, rst, en, i_valid -> o_valid) for composition; and the output
side of a top-level core, whose stages run free behind an output FIFO with credits
(credit_fifo, and valid_chain with en=None).

The one pipeline builder is StallPipe: registers, wires, delay lines, block products, kept
registers, registers that reset clears, and the removal of registers nothing needs, decided on
the graph of which register reads which (Stages builds on it, value by value)."""
from __future__ import annotations

import re

from .module import core_ports, enabled_block, end_module, module_header
from .mul import MULT18_DEFINE, MULT18_W, mult18
from .signal import clog2


_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class StallPipe:
    def __init__(self, signed: bool = False):
        self.body: list[str] = []        # wires, instances
        self.regs: list[tuple[str, int, bool]] = []
        self.assigns: list[str] = []     # nonblocking, under en
        self.prods: list[tuple[str, int, str, int, str, int]] = []
        self.kept: list[str] = []        # nonblocking, under en, in the kept block
        self.cleared: list[str] = []     # registers that rst also clears
        self.reads: dict[str, set] = {}  # register -> the names its next value reads
        self.signed = signed             # the registers' and new wires' default
        self.rams: list[tuple[str, int, int, str]] = []  # block-RAM delay lines: name, width, delay, input
        self.partly_used: set[str] = set()  # registers of which only some bits are read (lint waiver)
        self.uid = 0
        self.funcs: list[str] = []       # Verilog functions the module's wires call
        self.stages = 0

    def next_stage(self):
        """One more stage (for a builder whose caller counts its stages)."""
        self.stages += 1

    def name(self, base: str) -> str:
        """A fresh name: base and a number no other name of this pipeline has."""
        self.uid += 1
        return f"{base}{self.uid}"

    def new_reg(self, base: str, w: int, src: str) -> str:
        """A register of a fresh name (of the pipeline's signedness) <= src; its name."""
        nm = self.name(base)
        self.reg(nm, w, src)
        return nm

    def new_wire(self, base: str, w: int, expr: str) -> str:
        """A wire of a fresh name (of the pipeline's signedness) = expr; its name."""
        nm = self.name(base)
        sgn = "signed " if self.signed and w > 1 else ""
        self.body.append(f"    wire {sgn}[{w - 1}:0] {nm} = {expr};" if w > 1 else f"    wire {nm} = {expr};")
        return nm

    def delay_lines(self, sigs: list[tuple[str, int]], d: int, ram_min: int) -> list[str]:
        """(signal, width) pairs delayed by d cycles: registers, or from ram_min cycles on one
        block-RAM delay line for all of them (ram_instances, ram_delay_module); the names that
        hold the delayed values."""
        if d <= 0 or not sigs:
            return [s for s, _ in sigs]
        if d < ram_min:
            out = []
            for s, w in sigs:
                prev = s
                for _ in range(d):
                    prev = self.new_reg("dl", w, prev)
                out.append(prev)
            return out
        width = sum(w for _, w in sigs)
        nm = self.name("ram")
        self.rams.append((nm, width, d, "{" + ", ".join(s for s, _ in reversed(sigs)) + "}"))
        out, lo = [], 0
        for _, w in sigs:
            out.append(self.new_wire("rd", w, f"{nm}_q[{lo + w - 1}:{lo}]") if w > 1 else
                       self.new_wire("rd", 1, f"{nm}_q[{lo}]"))
            lo += w
        return out

    def ram_instances(self, module: str) -> list[str]:
        """The block-RAM delay lines, instances of `module` (ram_delay_module)."""
        L = []
        for nm, w, d, src in self.rams:
            # the RAM's input as an unsigned wire of its own: Yosys 0.23 asserts on a signed
            # signal (a one-element concatenation) bound to an unsigned port
            L.append(f"    wire [{w - 1}:0] {nm}_d = {src};")
            L.append(f"    {module} #(.W({w}), .D({d})) {nm}_i (.clk(clk), .rst(rst), .d({nm}_d), .q({nm}_q));")
        return L

    def wire(self, line: str):
        self.body.append("    " + line)

    def reg(self, name: str, width: int, src: str, signed: bool | None = None, clear: bool = False):
        """name <= src each enabled clock (clear: rst sets it to 0 too)."""
        self.regs.append((name, width, self.signed if signed is None else signed))
        self.assigns.append(f"            {name} <= {src};")
        self.reads[name] = set(_IDENT.findall(src))
        if clear:
            self.cleared.append(name)

    def prune(self, keep: set) -> None:
        """Drop the registers that neither the wires and instances nor `keep` need, directly or
        through other registers (e.g. an angle no later iteration reads): those reachable from
        them on the graph of reads stay."""
        live, todo = set(), set(keep) | {n for line in self.body for n in _IDENT.findall(line)}
        while todo:
            n = todo.pop()
            if n in self.reads and n not in live:
                live.add(n)
                todo |= self.reads[n]
        dead = {n for n, _, _ in self.regs if n in self.reads and n not in live}
        self.regs = [r for r in self.regs if r[0] not in dead]
        self.assigns = [a for a in self.assigns if a.split("<=", 1)[0].strip() not in dead]
        self.cleared = [n for n in self.cleared if n not in dead]

    def kept_reg(self, name: str, width: int, src: str):
        """A register that synthesis keeps as it is, though another holds the same value: each
        unit's own copy of a shared operand, so that the copy (and the decode the unit builds
        on it) can be placed next to that unit. In Yosys 0.23 a keep on the reg itself does not
        hold (opt_merge still merges equal flip-flops); a keep on the always block does."""
        self.regs.append((name, width, False))
        self.kept.append(f"            {name} <= {src};")

    def delay(self, name: str, width: int, src: str, n: int, signed: bool = False) -> str:
        """src delayed by n enabled cycles; returns the name of the last register."""
        prev = src
        for i in range(n):
            self.reg(f"{name}_d{i}", width, prev, signed)
            prev = f"{name}_d{i}"
        return prev

    def product(self, name: str, width: int, a: str, aw: int, b: str, bw: int):
        """name <= a * b under en, a and b unsigned and at most 18 bits wide (width = aw + bw).
        Plain Verilog simulates and synthesizes it as a register after a multiplier. Under
        KH_ECP5_MULT18 it is one MULT18X18D whose own output register (CLK0, CE0 = en) holds
        the product: the block's delay then ends at that register instead of running on through
        the fabric to one, and Yosys 0.23 does not move fabric registers into the block itself."""
        assert aw <= MULT18_W and bw <= MULT18_W and width == aw + bw, (name, aw, bw, width)
        self.prods.append((name, width, a, aw, b, bw))

    def decls(self) -> list[str]:
        out = []
        for name, w, sgn in self.regs:
            decl = f"    reg {'signed ' if sgn else ''}[{w - 1}:0] {name};" if w > 1 else f"    reg {name};"
            if name in self.partly_used:
                decl = f"    /* verilator lint_off UNUSEDSIGNAL */{decl[3:]}  /* verilator lint_on UNUSEDSIGNAL */"
            out.append(decl)
        out += [f"    wire [{w - 1}:0] {nm}_q;" for nm, w, _, _ in self.rams]
        if self.prods:
            out.append(f"`ifdef {MULT18_DEFINE}")
            out += [f"    wire [{w - 1}:0] {name};" for name, w, *_ in self.prods]
            out.append("`else")
            out += [f"    reg [{w - 1}:0] {name};" for name, w, *_ in self.prods]
            out.append("`endif")
        return out

    def bare_module(self, name: str, banner: str, ins, outs: dict, widths: dict, stages: int, funcs=(),
                    note: str = "") -> str:
        """The text of a bare core (hdl.module.core_ports): ins (name, width) pairs; outs maps
        each output to the expression it is assigned, widths to its width; the valid chain of
        `stages` enabled stages from i_valid gives o_valid; funcs are Verilog functions it uses."""
        L = module_header(name, banner, core_ports(ins, [(o, widths[o]) for o in outs]))
        L.append(f"    // {stages} pipeline stages, all advancing on en; {note or 'valid travels with the data'}")
        L += [*funcs, *self.decls(), *valid_chain(stages, "i_valid"), *self.body, *self.always()]
        L += [f"    assign o_valid = v[{stages - 1}];"] + [f"    assign {o} = {e};" for o, e in outs.items()]
        return "\n".join(L + end_module()) + "\n"

    def always(self, enabled: bool = True) -> list[str]:
        """The registers' always blocks: under en (enabled) or every clock, with the reset of the
        cleared ones; then the kept registers and the block products."""
        out = ["    always @(posedge clk) begin"]
        out += ["        if (en) begin", *self.assigns, "        end"] if enabled else self.assigns
        if self.cleared:
            out += ["        if (rst) begin", *(f"            {n} <= 1'b0;" for n in self.cleared), "        end"]
        out.append("    end")
        if self.kept:
            out += ["    (* keep *)"] + enabled_block(self.kept)
        if self.prods:
            out.append(f"`ifdef {MULT18_DEFINE}")
            for p in self.prods:
                out += mult18(*p)
            out.append("`else")
            out += enabled_block([f"            {name} <= {a} * {b};" for name, _, a, _, b, _ in self.prods])
            out.append("`endif")
        return out


def valid_chain(n: int, src: str = "i_valid", name: str = "v", en: str | None = "en") -> list[str]:
    """n valid registers that shift on en (every clock when en is None) and clear on rst."""
    L = [f"    reg [{n - 1}:0] {name};", "    always @(posedge clk) begin", "        if (rst)",
         f"            {name} <= {n}'d0;", f"        else if ({en})" if en else "        else"]
    L.append(f"            {name} <= {{{name}[{n - 2}:0], {src}}};" if n > 1 else f"            {name} <= {src};")
    L.append("    end")
    return L


def credit_fifo(width: int, stages: int, last_valid: str, last_data: str, out_concat: str,
                gate: str | None = None, ii: int = 1) -> tuple[list[str], int]:
    """Output side of a free-running pipeline with full backpressure.

    The stages have no enable: a stall never reaches them, so no signal fans out to every
    register (the one global enable limited the placed cores to 91-99 MHz). Instead each result
    lands in an output FIFO, and s_ready is a register that stays high while fewer results are
    accepted-and-not-taken than the FIFO holds, so it can never overflow.

    stages: cycles from the accepting cycle (acc) to the cycle in which last_valid is high.
    Returns (lines, latency): latency from the accepting cycle to m_valid, stages + 2 (one
    cycle to write the FIFO, one to read it). The caller feeds `acc` (s_valid && s_ready) into
    the first stage. gate: a signal that must be high too for an input to be taken (a core that
    takes one every ii cycles).

    The FIFO depth is the power of two >= ceil(latency / ii) + 1. A result holds its credit for
    latency cycles (from the cycle it is accepted until the cycle it is taken, m_ready high), and
    one is accepted every ii cycles, so up to ceil(latency / ii) credits are held just after an
    accept; s_ready_r then stays high while m_ready is, and the core keeps its rate. (At ii = 1:
    latency + 1.)"""
    latency = stages + 2
    depth = 1 << clog2(-(-latency // ii) + 1)
    aw = clog2(depth)
    one_a, one_c = f"{{{{{aw - 1}{{1'b0}}}}, 1'b1}}", f"{{{{{aw}{{1'b0}}}}, 1'b1}}"
    L = [f"    // output FIFO, {depth} x {width}: written when {last_valid}, read first-word-fall-through",
         "    reg s_ready_r, o_valid, f_wrd;",
         f"    wire acc = s_valid && s_ready_r{f' && {gate}' if gate else ''};",
         "    wire pop = o_valid && m_ready;",
         f"    reg [{width - 1}:0] f_mem [0:{depth - 1}];",
         f"    reg [{width - 1}:0] o_data;",
         f"    reg [{aw - 1}:0] f_wa, f_ra;",
         f"    reg [{aw}:0] f_cred, f_vis;   // accepted and not taken; readable in f_mem",
         f"    wire [{aw - 1}:0] f_ra_n = pop ? f_ra + {one_a} : f_ra;",
         f"    wire [{aw}:0] f_cred_n = acc == pop ? f_cred : acc ? f_cred + {one_c} : f_cred - {one_c};",
         # an entry becomes readable one cycle after its write, so the read never needs the
         # value being written in the same clock
         f"    wire [{aw}:0] f_vis_n = f_wrd == pop ? f_vis : f_wrd ? f_vis + {one_c} : f_vis - {one_c};",
         "    always @(posedge clk) begin",
         "        if (rst) begin",
         f"            f_wa <= {aw}'d0;",
         f"            f_ra <= {aw}'d0;",
         f"            f_cred <= {aw + 1}'d0;",
         f"            f_vis <= {aw + 1}'d0;",
         "            f_wrd <= 1'b0;",
         "            o_valid <= 1'b0;",
         "            s_ready_r <= 1'b0;",
         "        end else begin",
         f"            if ({last_valid})",
         f"                f_wa <= f_wa + {one_a};",
         "            f_ra <= f_ra_n;",
         "            f_cred <= f_cred_n;",
         "            f_vis <= f_vis_n;",
         f"            f_wrd <= {last_valid};",
         f"            o_valid <= f_vis_n != {aw + 1}'d0;",
         f"            s_ready_r <= f_cred_n != {aw + 1}'d{depth};",
         "        end",
         "    end",
         "    always @(posedge clk) begin",
         f"        if ({last_valid})",
         f"            f_mem[f_wa] <= {last_data};",
         "        o_data <= f_mem[f_ra_n];",
         "    end",
         f"    assign s_ready = s_ready_r{f' && {gate}' if gate else ''};",
         "    assign m_valid = o_valid;",
         f"    assign {out_concat} = o_data;"]
    return L, latency


class Stages:
    """A pipeline described stage by stage, whose values ride along until they are last used.

        P = Stages({"x": ("i_x", 32, False)})   # inputs: name -> (expression, width, signed)
        P.begin()                               # stage 1
        P.wire("wire [7:0] e = ...;")           # combinational, reads P.v(...) of the stage before
        P.set("e", 8, "...")                    # a register of this stage
        P.end()                                 # everything live and not set is copied
        ...
    P.v(name) is the register (or input) that holds a value at the boundary before the current
    stage; P.drop(name) ends a value's ride. Registers are named s<stage>_<name>, so a stage's
    wires should carry the stage in their names too (P.w(name) gives w<stage>_<name>).
    """

    def __init__(self, inputs: dict):
        self.pipe = StallPipe()
        self.cur = {n: e for n, (e, w, s) in inputs.items()}       # name -> expression now
        self.info = {n: (w, s) for n, (e, w, s) in inputs.items()}
        self.n = 0
        self.open = False
        self.new: dict = {}
        self.funcs: list[str] = []

    # --- reading ---------------------------------------------------------------------------
    def v(self, name: str) -> str:
        return self.cur[name]

    def w(self, name: str) -> str:
        return f"w{self.n}_{name}"

    def width(self, name: str) -> int:
        return self.info[name][0]

    # --- one stage -------------------------------------------------------------------------
    def begin(self):
        assert not self.open
        self.n += 1
        self.open = True
        self.new = {}

    def wire(self, line: str):
        self.pipe.wire(line)

    def set(self, name: str, width: int, expr: str, signed: bool = False):
        assert self.open and name not in self.new, name
        r = f"s{self.n}_{name}"
        self.pipe.reg(r, width, expr, signed)
        self.new[name] = r
        self.info[name] = (width, signed)

    def set_product(self, name: str, a: str, aw: int, b: str, bw: int):
        """A register of this stage holding a * b (StallPipe.product: one MULT18X18D)."""
        assert self.open and name not in self.new, name
        r = f"s{self.n}_{name}"
        self.pipe.product(r, aw + bw, a, aw, b, bw)
        self.new[name] = r
        self.info[name] = (aw + bw, False)

    def drop(self, *names: str):
        for n in names:
            self.cur.pop(n)

    def end(self):
        assert self.open
        for name, expr in list(self.cur.items()):
            if name not in self.new:
                w, s = self.info[name]
                r = f"s{self.n}_{name}"
                self.pipe.reg(r, w, expr, s)
                self.new[name] = r
        self.cur = dict(self.new)
        self.open = False

    def keep_only(self, *names: str):
        """Values not listed stop here (before the next stage copies them)."""
        for n in list(self.cur):
            if n not in names:
                self.cur.pop(n)


def ram_delay_module(name: str, banner: str) -> str:
    """The module of a block-RAM delay line (StallPipe.delay_lines): W-bit d delayed by D cycles."""
    L = module_header(name, banner, [
        "input  wire clk", "input  wire rst",
        "input  wire [W-1:0] d", "output reg  [W-1:0] q"], "parameter W = 8, parameter D = 8")
    L += [
        "    // d delayed by D cycles: D - 1 entries read before they are written, then q",
        "    localparam N = D - 1;",
        "    localparam AW = $clog2(N);",
        "    localparam [AW-1:0] LAST = N - 1;",
        "    reg [W-1:0] mem [0:N-1];",
        "    reg [AW-1:0] a;",
        "    always @(posedge clk) begin",
        "        if (rst)",
        "            a <= {AW{1'b0}};",
        "        else",
        "            a <= (a == LAST) ? {AW{1'b0}} : a + {{(AW-1){1'b0}}, 1'b1};",
        "    end",
        "    always @(posedge clk) begin",
        "        mem[a] <= d;",
        "        q <= mem[a];",
        "    end",
    ]
    L += end_module()
    return "\n".join(L) + "\n"
