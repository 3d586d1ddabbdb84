"""A stall pipeline as text: named stage registers that all advance on one enable, a valid bit
per stage, and bare module ports (clk, rst, en, i_valid -> o_valid) for composition."""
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


def valid_chain(n: int, src: str = "i_valid", name: str = "v") -> list[str]:
    """n valid registers that shift on en and clear on rst."""
    L = [f"    reg [{n - 1}:0] {name};", "    always @(posedge clk) begin", "        if (rst)",
         f"            {name} <= {n}'d0;", "        else if (en)"]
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
