"""Module text: the banner (spec and command line) as comments, ANSI ports, the end; and the
Verilog functions that several cores share."""
from __future__ import annotations

from .signal import clog2


def module_header(name: str, banner: str, ports: list[str], params: str = "") -> list[str]:
    """Module header: the banner as comments, ANSI ports; params e.g. "parameter W = 8"."""
    L = [f"// {line}" if line else "//" for line in banner.splitlines()]
    L.append("`default_nettype none")
    L.append(f"module {name} #({params}) (" if params else f"module {name} (")
    for i, p in enumerate(ports):
        L.append(f"    {p}{',' if i + 1 < len(ports) else ''}")
    L.append(");")
    return L


def port(direction: str, name: str, width: int) -> str:
    """One ANSI port: `input  wire [w-1:0] name` (no range for one bit)."""
    return f"{direction:<6} wire {f'[{width - 1}:0] ' if width > 1 else ''}{name}"


def stream_ports(ins, outs) -> list[str]:
    """The ports of a streaming core: clk, rst, the input handshake and data (ins: (name, width)
    pairs, s_*), the output handshake and data (outs, m_*). Valid/ready with full backpressure."""
    return (["input  wire clk", "input  wire rst", "input  wire s_valid", "output wire s_ready"]
            + [port("input", n, w) for n, w in ins]
            + ["output wire m_valid", "input  wire m_ready"]
            + [port("output", n, w) for n, w in outs])


def core_ports(ins, outs) -> list[str]:
    """The ports of a bare core for composition: clk, rst, en (every stage advances on it),
    i_valid and the data in (ins: (name, width) pairs), o_valid and the data out."""
    return (["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid"]
            + [port("input", n, w) for n, w in ins] + ["output wire o_valid"]
            + [port("output", n, w) for n, w in outs])


def end_module() -> list[str]:
    return ["endmodule", "`default_nettype wire"]


def priority_function(fname: str, W: int, of_bits=None) -> list[str]:
    """A priority encoder as a Verilog function: the bit length b of a W-bit word, or
    of_bits(b) when given (a value computed from b here, at generation time, instead of by
    adders after the encoder)."""
    f = of_bits or (lambda b: b)
    KW = clog2(max(f(b) for b in range(W + 1)) + 1)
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


def enabled_block(assigns: list[str]) -> list[str]:
    """An always block whose nonblocking assignments (indented as its body) take effect under en."""
    return ["    always @(posedge clk) begin", "        if (en) begin", *assigns, "        end", "    end"]
