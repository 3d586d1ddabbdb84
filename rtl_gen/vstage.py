"""A pipeline described stage by stage, whose values ride along until they are last used.

    P = Stages({"x": ("i_x", 32, False)})   # inputs: name -> (expression, width, signed)
    P.begin()                               # stage 1
    P.wire("wire [7:0] e = ...;")           # combinational, reads P.v(...) of the stage before
    P.set("e", 8, "...")                    # a register of this stage
    P.end()                                 # everything live and not set is copied
    ...
P.v(name) is the register (or input) that holds a value at the boundary before the current
stage; P.drop(name) ends a value's ride. Registers are named s<stage>_<name>, so a stage's
wires should carry the stage in their names too (P.w(name) gives w<stage>_<name>)."""
from __future__ import annotations

from . import vmul, vpipe


class Stages:
    def __init__(self, inputs: dict):
        self.pipe = vpipe.StallPipe()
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
        """A register of this stage holding a * b (vpipe.StallPipe.product: one MULT18X18D)."""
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


def mul_pieces(P: Stages, name: str, a: str, aw: int, b: str, bw: int, a_off: int = 0,
               b_off: int = 0, lut: bool = False, drop_below: int = 0,
               square: bool = False) -> list[tuple[str, int, int]]:
    """Registers of this stage: the partial products of unsigned a[a_off +: aw] and
    b[b_off +: bw] (vmul.partial_products, also for drop_below and square). Returns (value
    name, width, shift) for mul_sum."""
    out = []
    for k, (expr, w, sh, dsp) in enumerate(vmul.partial_products(a, aw, b, bw, a_off, b_off, lut,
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
    expr = vmul.sum_expr([(P.v(nm), w, sh) for nm, w, sh in parts], width)
    P.drop(*(nm for nm, _, _ in parts))
    return expr
