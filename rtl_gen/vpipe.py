"""Pipelines as text: named stage registers that all advance on one enable, a valid bit per
stage, and bare module ports (clk, rst, en, i_valid -> o_valid) for composition; and the output
side of a top-level core, whose stages run free behind an output FIFO with credits
(credit_fifo, and valid_chain with en=None)."""
from __future__ import annotations


class StallPipe:
    def __init__(self):
        self.body: list[str] = []        # wires, instances
        self.regs: list[tuple[str, int, bool]] = []
        self.assigns: list[str] = []     # nonblocking, under en
        self.stages = 0

    def wire(self, line: str):
        self.body.append("    " + line)

    def reg(self, name: str, width: int, src: str, signed: bool = False):
        self.regs.append((name, width, signed))
        self.assigns.append(f"            {name} <= {src};")

    def delay(self, name: str, width: int, src: str, n: int, signed: bool = False) -> str:
        """src delayed by n enabled cycles; returns the name of the last register."""
        prev = src
        for i in range(n):
            self.reg(f"{name}_d{i}", width, prev, signed)
            prev = f"{name}_d{i}"
        return prev

    def decls(self) -> list[str]:
        out = []
        for name, w, sgn in self.regs:
            out.append(f"    reg {'signed ' if sgn else ''}[{w - 1}:0] {name};" if w > 1 else f"    reg {name};")
        return out

    def always(self) -> list[str]:
        return ["    always @(posedge clk) begin", "        if (en) begin", *self.assigns,
                "        end", "    end"]


def valid_chain(n: int, src: str = "i_valid", name: str = "v", en: str | None = "en") -> list[str]:
    """n valid registers that shift on en (every clock when en is None) and clear on rst."""
    L = [f"    reg [{n - 1}:0] {name};", "    always @(posedge clk) begin", "        if (rst)",
         f"            {name} <= {n}'d0;", f"        else if ({en})" if en else "        else"]
    L.append(f"            {name} <= {{{name}[{n - 2}:0], {src}}};" if n > 1 else f"            {name} <= {src};")
    L.append("    end")
    return L


def module(name: str, banner: str, ports: list[str], params: str = "") -> list[str]:
    """Module header: the banner as comments, ANSI ports; params e.g. "parameter W = 8"."""
    L = [f"// {line}" if line else "//" for line in banner.splitlines()]
    L.append("`default_nettype none")
    L.append(f"module {name} #({params}) (" if params else f"module {name} (")
    for i, p in enumerate(ports):
        L.append(f"    {p}{',' if i + 1 < len(ports) else ''}")
    L.append(");")
    return L


def end_module() -> list[str]:
    return ["endmodule", "`default_nettype wire"]


def priority_function(fname: str, W: int, of_bits=None) -> list[str]:
    """A priority encoder as a Verilog function: the bit length b of a W-bit word, or
    of_bits(b) when given (a value computed from b here, at generation time, instead of by
    adders after the encoder)."""
    f = of_bits or (lambda b: b)
    KW = _clog2(max(f(b) for b in range(W + 1)) + 1)
    L = [f"    function [{KW - 1}:0] {fname};", f"        input [{W - 1}:0] val;", "        begin",
         "            casez (val)"]
    for b in range(W, 0, -1):
        pat = "0" * (W - b) + "1" + "?" * (b - 1)
        L.append(f"            {W}'b{pat}: {fname} = {KW}'d{f(b)};")
    L += [f"            default: {fname} = {KW}'d{f(0)};", "            endcase", "        end", "    endfunction"]
    return L


def clz_function(fname: str, W: int) -> list[str]:
    """Leading zeros of a W-bit word (W when it is zero)."""
    return priority_function(fname, W, lambda b: W - b)


def _clog2(n: int) -> int:
    return max(1, (n - 1).bit_length())


def credit_fifo(width: int, stages: int, last_valid: str, last_data: str, out_concat: str) -> tuple[list[str], int]:
    """Output side of a free-running pipeline with full backpressure.

    The stages have no enable: a stall never reaches them, so no signal fans out to every
    register (the one global enable limited the placed cores to 91-99 MHz). Instead each result
    lands in an output FIFO, and s_ready is a register that stays high while fewer results are
    accepted-and-not-taken than the FIFO holds, so it can never overflow.

    stages: cycles from the accepting cycle (acc) to the cycle in which last_valid is high.
    Returns (lines, latency): latency from the accepting cycle to m_valid, stages + 2 (one
    cycle to write the FIFO, one to read it). The FIFO depth is the power of two >= latency + 1,
    the number of credits a result holds at one result per clock, so II = 1 while m_ready is
    high. The caller feeds `acc` (s_valid && s_ready) into the first stage."""
    latency = stages + 2
    depth = 1 << _clog2(latency + 1)
    aw = _clog2(depth)
    one_a, one_c = f"{{{{{aw - 1}{{1'b0}}}}, 1'b1}}", f"{{{{{aw}{{1'b0}}}}, 1'b1}}"
    L = [f"    // output FIFO, {depth} x {width}: written when {last_valid}, read first-word-fall-through",
         "    reg s_ready_r, o_valid, f_wrd;",
         "    wire acc = s_valid && s_ready_r;",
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
         "    assign s_ready = s_ready_r;",
         "    assign m_valid = o_valid;",
         f"    assign {out_concat} = o_data;"]
    return L, latency
