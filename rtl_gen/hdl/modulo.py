"""A dataflow graph of integer operations built at any initiation interval II: the modulo schedule
of schedule/modulo.py bound to shared units, with the multiplexers, holding registers and phase
counter it needs.

A graph has inputs, nodes and outputs. A node is one operation of a unit kind: it reads values
(graph inputs or other nodes' outputs) and makes values, and it may carry integer parameters of
its own (a shift, a constant). A kind says how one unit is built: its latency, and its logic in
terms of its operands, its outputs and the parameters of the operation it runs (Unit). At II = 1
every node has a unit of its own and every parameter is a constant, so the graph is the
pipeline; at a larger II one unit runs up to II operations, one in each phase of the schedule,
its operands and parameters multiplexed on the phase counter ph.

Timing (the same contract as kernels/fp/modulo.py): an item is taken in a cycle with ph = 0,
its cycle 0; the counter waits at 0 while nothing is in flight, so an idle core takes an item at
once (a graph with phase copies, PHASE_COPY_UNITS, runs them free instead). A unit's output
register holds a value during its ready cycle only (the unit may run another operation in the
next cycle); a value read later comes from its holding chain, loaded in
phase ready mod II, each register holding the value II cycles. The outputs are read at the cycle
the last one is ready, which is the cycle o_valid is high: every output is a register.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from ..schedule.modulo import Op, Schedule, schedule as modulo_schedule
from .module import enabled_block, end_module, module_header, port
from .signal import clog2, lit, sext, zext


@dataclass(frozen=True)
class Val:
    name: str
    width: int
    signed: bool = False


@dataclass
class Node:
    name: str
    kind: str
    reads: tuple                  # value name per operand of the kind; None: not read
    outs: tuple                   # Val per output of the kind; None: not made
    params: dict = field(default_factory=dict)


@dataclass
class Kind:
    """A unit type. build(u) writes one unit (Unit). Operand i is extended to the unit's width
    by the signedness of the value read; ins says which operands the kind reads as signed."""
    name: str
    latency: object               # cycles, or a function of the II (a unit that is shared
                                  # registers its multiplexed operands first)
    ins: tuple                    # signedness of each operand
    outs: tuple                   # signedness of each output
    build: Callable
    # the ECP5 MULT18X18D blocks of one unit, from its operand widths (one per operand, 0 for
    # one it does not read): what a --max-mult18 budget counts (none: the kind has no product)
    mult18: Callable | None = None
    # ns from operands to result of one unit's logic on the target (hdl/delay.py), from its
    # operand widths: with a clock (emit_core's clock), a kind that has one is built without its
    # output register (latency 0) and the scheduler chains it within a cycle where it fits
    delay: Callable | None = None
    # False: every operation has a unit of its own at any II (a register copy placed beside its
    # one reader, which sharing would undo); such a kind sets no II, and its operations start as
    # late as their readers allow, so that the value is held once at its source, not per copy
    shared: bool = True
    # operand positions that a shared unit (II > 1, not chained) reads a cycle before the
    # operation starts, multiplexed on the phase then and registered in the unit: a control bit
    # that fans out across the unit's logic drives it from a register beside that logic, not
    # from the multiplexer of the units that make it (schedule/modulo.py Op.ahead)
    ahead: tuple = ()
    # a read-ahead operand registered per source, before the multiplexer of the operation's
    # cycle, rather than once after it: every source reaches the unit through a register of
    # its own, which placement can put between them (a wide multiplexer of sources across the
    # die is then two shorter hops)
    ahead_before_mux: bool = False
    # its registers sit in an always block that synthesis keeps: a copy of a value that another
    # register also holds (Yosys merges equal flip-flops, which would undo the copy)
    kept: bool = False


@dataclass
class Graph:
    inputs: list                  # Val
    nodes: list                   # Node, each after the nodes it reads
    outputs: list                 # (port name, value name)
    kinds: dict                   # name -> Kind
    note: str = ""
    consts: dict = field(default_factory=dict)   # name -> (Val, value): read as literals
    # read prefixes beside "~" (ones' complement): char -> fn(expression, Val) -> expression,
    # wiring applied to the value before the unit's multiplexer (a floating-point "-" flips the
    # sign bit)
    unary: dict = field(default_factory=dict)
    # a phase-counter copy per unit (PHASE_COPY_UNITS): None, past that many units; True or
    # False, whatever the count (a graph of few but large units spreads across the die too)
    phase_copies: bool | None = None
    # with phase copies, each holding chain on copies of its own (HOLD_COPY_STAGES)
    hold_copies: bool = False


def copy_kind(name: str) -> Kind:
    """A one-bit register copy for one reader: every operation has a unit of its own (shared
    False) beside its reader, in a block synthesis keeps (Yosys merges equal flip-flops)."""
    return Kind(name, 1, (False,), (False,), lambda U: U.reg(0, U.arg(0)), shared=False, kept=True)


def base(r: str) -> str:
    """A read "~x" is the ones' complement of x (wiring: -x - 1); other prefixes: Graph.unary."""
    return r[1:] if r[:1] in ("~", "-") else r


class Unit:
    """What a kind's build sees of one unit: its operations by phase, its operands (already
    multiplexed and extended), parameters by phase, and its output registers."""

    def __init__(self, name: str, kind: Kind, slots: dict, ii: int, phase, lines: list, seq: list,
                 cleared: list, used: set, once: dict, comb: bool = False):
        self.name, self.kind, self.slots, self.ii, self._once = name, kind, slots, ii, once
        self.comb = comb   # chained: outputs are wires, valid in the cycle the operands are
        self._nets: set = set()
        self._inner: list = []
        self._early: set = set()
        self._phase, self._lines, self._seq, self._cleared, self._used = phase, lines, seq, cleared, used
        self.ops = [slots[p] for p in sorted(slots)]

    def t(self, base: str) -> str:
        """A name private to this unit."""
        return f"{base}_{self.name}"

    def early(self, i: int) -> str | None:
        """The multiplexed operand i in the cycle before the operation's, when the unit reads
        it ahead (Kind.ahead; its register is arg(i)): a kind may register more of it, such as a
        second copy for a second group of readers."""
        return self.t(f"e{i}") if i in self._early else None

    def in_width(self, i: int) -> int:
        return max(self.read_widths[i])

    def out_width(self, j: int) -> int:
        return max(o.outs[j].width for o in self.ops if o.outs[j] is not None)

    def used(self, j: int) -> bool:
        """Some operation of this unit makes output j and a reader takes it."""
        return j in self._used

    def reads(self, i: int) -> bool:
        return any(o.reads[i] is not None for o in self.ops)

    def arg(self, i: int) -> str:
        return self.t(f"a{i}")

    def out(self, j: int) -> str:
        return self.t(f"y{j}")

    def inner(self, base: str, width: int, expr: str, signed: bool = False) -> str:
        """A register of the unit's own, loaded with expr in every enabled cycle."""
        if self.comb:
            raise ValueError(f"kind '{self.kind.name}': a register of its own, so it cannot be chained")
        name = self.t(base)
        self._inner.append((f"    reg {'signed ' if signed else ''}[{width - 1}:0] {name};", f"{name} <= {expr};"))
        return name

    def net(self, j: int) -> str:
        """Output j as a wire the kind drives (an instance's output), not a register of ours."""
        self._nets.add(j)
        return self.out(j)

    @property
    def lines(self) -> list:
        return self._lines

    def wire(self, line: str) -> None:
        self._lines.append(line)

    def reg(self, j: int, expr: str, clear: bool = False) -> None:
        """Output j <= expr in every enabled cycle (clear: also reset to 0, a distinct cell that
        placement keeps next to its reader)."""
        if not self.used(j):
            return
        if self.comb:
            self._nets.add(j)
            self._lines.append(f"    assign {self.out(j)} = {expr};")
        elif clear:
            self._cleared.append((self.out(j), self.out_width(j), expr))
        else:
            self._seq.append(f"{self.out(j)} <= {expr};")

    def once(self, key: str, lines: list) -> None:
        """Module-level lines (a Verilog function) that every unit of every kind may share:
        written once, before the units."""
        self._once.setdefault(key, lines)

    def by_params(self, base: str, width: int, build: Callable[[dict, str], str], signed: bool = False) -> str:
        """build(params, tag) writes the wires of one parameter set (names ending in tag) and
        returns its result; one copy per distinct parameter set among the unit's operations,
        the results multiplexed on the phase."""
        groups: dict[str, list[int]] = {}
        for p in sorted(self.slots):
            groups.setdefault(repr(sorted(self.slots[p].params.items())), []).append(p)
        alts: dict[str, list[int]] = {}
        for g, (key, ps) in enumerate(groups.items()):
            alts.setdefault(build(self.slots[ps[0]].params, self.t(f"{base}{g}")), []).extend(ps)
        name = self.t(base)
        mux(self._lines, name, width, signed, alts, self._phase)
        return name

    def by_slot(self, base: str, width: int, fn: Callable[[dict], str], signed: bool = False) -> str:
        """fn(params) of the operation in each phase as a wire of that width and signedness (so
        that the expression is evaluated in its own context: inside a wider unsigned expression
        a >>> would shift in zeros): the expression itself when every operation gives the same
        text, else multiplexed on the phase."""
        alts: dict[str, list[int]] = {}
        for p in sorted(self.slots):
            alts.setdefault(fn(self.slots[p].params), []).append(p)
        name = self.t(base)
        mux(self._lines, name, width, signed, alts, self._phase)
        return name


# the multiplexer input bits written since the last emit_core began: width x (alternatives - 1)
# of every operand and parameter multiplexer (Built.mux_bits), the binder's measure
MUX_BITS = [0]


def mux(L: list, name: str, width: int, signed: bool, alts: dict, phase) -> None:
    """name = the expression of alts ({expression: phases}) for the phase ph: a plain wire for
    one expression; the last expression also covers the phases no operation uses. A case on ph:
    a balanced multiplexer, where a chain of ?: would put one level of logic per alternative in
    the path."""
    exprs = list(alts)
    MUX_BITS[0] += width * (len(exprs) - 1)
    if len(exprs) == 1:
        L.append(f"    wire {'signed ' if signed else ''}[{width - 1}:0] {name} = {exprs[0]};")
        return
    if len(exprs) == 2:
        a, b = exprs
        cond = " || ".join(phase(p) for p in alts[a])
        L.append(f"    wire {'signed ' if signed else ''}[{width - 1}:0] {name} = ({cond}) ? {a} : {b};")
        return
    L.append(f"    reg {'signed ' if signed else ''}[{width - 1}:0] {name};")
    L.append("    always @(*) begin")
    L.append(f"        case ({phase.name})")
    pw = phase.width
    for e in exprs[:-1]:
        L.append(f"        {', '.join(f'{pw}{chr(39)}d{p}' for p in alts[e])}: {name} = {e};")
    L.append(f"        default: {name} = {exprs[-1]};")
    L.append("        endcase")
    L.append("    end")


class _Phase:
    def __init__(self, ii: int, name: str = "ph"):
        self.ii, self.width, self.name = ii, max(clog2(ii), 1), name

    def __call__(self, p: int) -> str:
        return f"{self.name} == {self.width}'d{p}" if self.ii > 1 else "1'b1"


# Above this many units, each unit has a copy of the phase counter of its own. From one counter
# the phase reached every multiplexer of the sanchez5 d32 graph at II 2 (about 500 units): 6.07
# ns of routing, 91.55 MHz placed. A copy is an instance of a module Yosys keeps (identical
# registers in one module would be merged back into one), so placement can put each beside its
# unit. The copies run free from reset: with the counter's wait at 0 while idle, the idle test
# (a NOR of every valid bit) reached every copy instead, 4 LUT levels and 4.33 ns of routing,
# 101.70 MHz. So an idle core of this size takes an item when the phase comes round to 0, up to
# II - 1 cycles late. The smaller graphs (a CORDIC core, seed 002's kernel: up to 40 units) keep
# one counter that waits.
PHASE_COPY_UNITS = 64
# With copies and Graph.hold_copies, a chain holding a value for later readers is loaded on
# copies of its own, one per this many of its registers, not on the copy of the unit that makes
# the value (beside which it starts): an output's chain (34 bits, dozens of stages, toward the
# output) dragged that unit's copy 87 columns from the unit's multiplexers in the sanchez5 d32
# graph at II 2 (4.47 ns of routing, 133.6 MHz). With a copy per 8 registers, the UR5's d32
# graph at II 2 placed one copy 113 columns from the last register of its 8, the chain running
# across the die (6.57 ns of routing, 143.55 MHz); a copy per 2 keeps each beside its two (at
# II 2 a copy is one flip-flop, at II 3 two, against a chain register's 32 or more)
HOLD_COPY_STAGES = 2


def phase_module(name: str, banner: str, width: int, ii: int) -> str:
    """The phase counter as a module of its own: 0 after reset, then 0, 1, .., ii - 1 in turn,
    running free (an idle input would reach every copy: see PHASE_COPY_UNITS)."""
    L = module_header(name, banner, ["input  wire clk", "input  wire rst", "input  wire en",
                                     port("output", "ph", width).replace("wire", "reg")])
    L.insert(L.index(f"module {name} ("), "(* keep_hierarchy *)")
    L += ["    always @(posedge clk) begin",
          f"        if (rst) ph <= {width}'d0;",
          f"        else if (en) ph <= ph == {width}'d{ii - 1} ? {width}'d0 : ph + {width}'d1;",
          "    end"]
    L += end_module()
    return "\n".join(L) + "\n"


def latency(k: Kind, ii: int) -> int:
    return k.latency(ii) if callable(k.latency) else k.latency


def chained(k: Kind, clock: float | None) -> bool:
    """Whether units of kind k are built without output registers: a clock is given and the kind
    has a delay model."""
    return clock is not None and k.delay is not None


def ops_of(g: Graph, ii: int = 1, clock: float | None = None) -> tuple[list[Op], dict[str, Val], dict[str, str]]:
    """The graph as operations for the scheduler at interval ii, every value by name, and each
    node-made value's node; with clock (ns), the chained kinds' operations at latency 0 with
    their delays (a shared unit's operand multiplexer included: hdl/delay.mux)."""
    from . import delay as dl
    vals = {v.name: v for v in g.inputs}
    vals.update({n: v for n, (v, _) in g.consts.items()})
    made: dict[str, str] = {}
    out_index: dict[str, int] = {}
    ops = []
    for n in g.nodes:
        k = g.kinds[n.kind]
        assert len(n.reads) == len(k.ins) and len(n.outs) == len(k.outs), n.name
        for i, r in enumerate(n.reads):
            if r is None:
                continue
            r = base(r)
            if r not in vals:
                raise ValueError(f"node '{n.name}' reads '{r}', which nothing before it makes")
            assert vals[r].signed == k.ins[i] or not vals[r].signed, (n.name, r)
        for v in n.outs:
            if v is not None:
                if v.name in vals:
                    raise ValueError(f"value '{v.name}' made twice")
                vals[v.name], made[v.name] = v, n.name
        for j, v in enumerate(n.outs):
            if v is not None:
                out_index[v.name] = j
        reads = tuple(dict.fromkeys(made.get(base(r), base(r)) for r in n.reads
                                    if r is not None and base(r) not in g.consts))
        # the binder's view of each operand: the unit output (or input) it comes from, in which
        # form (a prefix, a narrower value of a wider output), and its bits
        operands = []
        for i, r in enumerate(n.reads):
            if r is None:
                continue
            b, v = base(r), vals[base(r)]
            pre = r[:1] if r != b else ""
            if b in g.consts:
                operands.append((i, None, (b, pre), v.width))
            else:
                operands.append((i, made.get(b, b), (out_index.get(b, 0), pre, v.width, v.signed), v.width))
        key = repr(sorted(n.params.items()))
        if chained(k, clock):
            ws = tuple(_read_width(vals[base(r)], k.ins[i]) if r is not None else 0 for i, r in enumerate(n.reads))
            ops.append(Op(n.name, n.kind, 0, reads, k.delay(ws) + (dl.mux(ii) if ii > 1 else 0.0),
                          tuple(operands), key))
        else:
            ahead = ahead_of(k, ii)
            early = frozenset(made.get(base(r), base(r)) for i, r in enumerate(n.reads)
                              if i in ahead and r is not None and base(r) not in g.consts)
            ops.append(Op(n.name, n.kind, latency(k, ii), reads, 0.0, tuple(operands), key, ahead, early))
    for _, v in g.outputs:
        if v not in vals:
            raise ValueError(f"output reads '{v}', which nothing makes")
    return ops, vals, made


def ahead_of(k: Kind, ii: int, clock: float | None = None) -> tuple:
    """The operand positions a unit of kind k reads a cycle ahead at interval ii (Kind.ahead):
    only a shared unit that is not chained."""
    return k.ahead if ii > 1 and not chained(k, clock) else ()


def kind_counts(g: Graph) -> dict[str, int]:
    """The operations of each kind."""
    count: dict[str, int] = {}
    for n in g.nodes:
        count[n.kind] = count.get(n.kind, 0) + 1
    return count


def sequential_ii(g: Graph) -> int:
    """The II at which every shared kind has one unit: the operations of the largest."""
    return max(n for k, n in kind_counts(g).items() if g.kinds[k].shared)


def _late(g: Graph) -> set:
    """The kinds whose operations start as late as their readers allow: those not shared."""
    return {k for k, kind in g.kinds.items() if not kind.shared}


def _units(g: Graph, ops: list, ii: int, units: dict | None) -> dict:
    """The units per kind: given (a budget's), or the fewest the II allows; a kind that is not
    shared has one per operation either way."""
    count: dict = {}
    for o in ops:
        count[o.kind] = count.get(o.kind, 0) + 1
    out = dict(units) if units is not None else {k: -(-n // ii) for k, n in count.items()}
    out.update({k: n for k, n in count.items() if not g.kinds[k].shared})
    return out


def _read_width(v: Val, signed: bool) -> int:
    """The width of value v as an operand read signed or not: an unsigned value read as signed
    needs a zero above it."""
    return v.width + (1 if signed and not v.signed else 0)


def resources(g: Graph, ii: int) -> dict:
    """What the graph takes at interval ii with the fewest units: {"units": kind -> units,
    "mult18": MULT18X18D blocks} (each unit's operand widths: the widest operation bound to it)."""
    ops, vals, _ = ops_of(g, ii)
    s = modulo_schedule(ops, ii, _units(g, ops, ii, None), inputs=[v.name for v in g.inputs], late=_late(g))
    node = {n.name: n for n in g.nodes}
    widths: dict = {}
    for (k, u, _), nn in s.slots.items():
        kind, n = g.kinds[k], node[nn]
        w = widths.setdefault((k, u), [0] * len(kind.ins))
        for i, r in enumerate(n.reads):
            if r is not None:
                w[i] = max(w[i], _read_width(vals[base(r)], kind.ins[i]))
    mult18 = sum(g.kinds[k].mult18(tuple(w)) for (k, _), w in widths.items() if g.kinds[k].mult18)
    return {"units": dict(s.units), "mult18": mult18}


def budget_ii(g: Graph, budget: dict, error=ValueError) -> int:
    """The smallest II whose fewest units fit budget: {"units": {kind: most units}, "max_mult18":
    most MULT18X18D blocks} (either or both). The units of a kind of n operations at II are
    ceil(n / II), which no other binding at that II undercuts, so the first II that fits is the
    fastest point of the budget; past the sequential II nothing gets smaller."""
    unknown = set(budget.get("units", {})) - set(g.kinds)
    if unknown:
        raise error(f"budget: no unit kind {', '.join(sorted(unknown))} in this graph "
                    f"(its kinds: {', '.join(sorted({n.kind for n in g.nodes}))})")
    count = kind_counts(g)
    seq = sequential_ii(g)

    def fits(r: dict) -> bool:
        return all(r["units"].get(k, 0) <= n for k, n in budget.get("units", {}).items()) and \
            r["mult18"] <= budget.get("max_mult18", r["mult18"])

    # one unit of every kind, each as wide as the widest operation of its kind, is the least any
    # II takes: a budget it does not fit is refused before any other II is scheduled
    r = resources(g, seq)
    if not fits(r):
        raise error(f"budget {budget}: not met even at the sequential II {seq} (units "
                    + ", ".join(f"{n} {k}" for k, n in sorted(r["units"].items())) + f", {r['mult18']} MULT18)")
    # no II below the units budget's ResMII fits it
    low = max([1] + [-(-count[k] // n) for k, n in budget.get("units", {}).items()])
    for ii in range(min(low, seq), seq):
        if fits(resources(g, ii)):
            return ii
    return seq


@dataclass
class Built:
    text: str
    latency: int                  # cycles from the taking cycle to o_valid
    units: dict                   # kind -> units
    schedule: Schedule
    mux_bits: int = 0             # multiplexer input bits (MUX_BITS)
    files: dict = field(default_factory=dict)   # modules it instantiates: {file name: text}
    take_wait: int = 0            # cycles an idle core may hold an offered item before taking it:
                                  # up to II - 1 when its phase copies run free, else 0


def emit_core(g: Graph, module: str, banner: str, ii: int, units: dict | None = None,
              clock: float | None = None) -> Built:
    """The bare core `module` at interval ii. Ports: clk, rst, en, i_valid, i_<input>, o_take
    (high in the cycles in which it takes an item: i_valid outside them is ignored), o_valid,
    o_<output>. clock (ns): the kinds with a delay model chained within a cycle where they fit
    (schedule/modulo.py), registers where they do not."""
    ops, vals, made = ops_of(g, ii, clock)
    s = modulo_schedule(ops, ii, _units(g, ops, ii, units), inputs=[v.name for v in g.inputs], clock=clock,
                        late=_late(g))
    MUX_BITS[0] = 0
    node = {n.name: n for n in g.nodes}
    ready = {v.name: 0 for v in g.inputs}
    src = {v.name: f"i_{v.name}" for v in g.inputs}
    for vn, nn in made.items():
        ready[vn] = s.ready[nn]
    t_out = max([ready[v] for _, v in g.outputs])
    if t_out < 1:
        if not any(chained(k, clock) for k in g.kinds.values()):
            raise ValueError("a graph whose outputs are its inputs has nothing to build")
        t_out = 1   # chained within the taking cycle: the outputs from registers in the next
    last = dict(ready)
    for n in g.nodes:
        k = g.kinds[n.kind]
        for i, r in enumerate(n.reads):
            if r is not None and base(r) not in g.consts:
                ahead = i in ahead_of(k, ii, clock)
                last[base(r)] = max(last[base(r)], s.start[n.name] - ahead)
    for _, v in g.outputs:
        last[v] = max(last[v], t_out)
    ph = _Phase(ii)
    # units: which outputs someone takes, and their names
    slots_of: dict[tuple[str, int], dict[int, Node]] = {}
    for (k, u, p), nn in s.slots.items():
        slots_of.setdefault((k, u), {})[p] = node[nn]
    copies = ii > 1 and (len(slots_of) > PHASE_COPY_UNITS if g.phase_copies is None else g.phase_copies)
    phase_of = {ku: (_Phase(ii, f"ph_{ku[0]}u{ku[1]}") if copies else ph) for ku in slots_of}
    phases_used: set = set()
    hold_copies: list = []   # the holding chains' own phase copies (HOLD_COPY_STAGES)
    taken = {base(r) for n in g.nodes for r in n.reads if r is not None} | {v for _, v in g.outputs}
    used_of: dict[tuple[str, int], set] = {}
    for (k, u), sl in slots_of.items():
        used_of[(k, u)] = {j for n in sl.values() for j, v in enumerate(n.outs) if v is not None and v.name in taken}

    def uname(k: str, u: int) -> str:
        return f"{k}u{u}"

    for (k, u), sl in slots_of.items():
        widths = {}
        for n in sl.values():
            for j, v in enumerate(n.outs):
                if v is not None:
                    widths[j] = max(widths.get(j, 0), v.width)
        for n in sl.values():
            for j, v in enumerate(n.outs):
                if v is not None:
                    y = f"y{j}_{uname(k, u)}"
                    src[v.name] = y if v.width == widths[j] else f"{y}[{v.width - 1}:0]"

    inverted: dict = {}   # (prefix, expression) -> the wire of the value so transformed
    inv_lines: list = []

    const_wires: dict[str, str] = {}

    def use(x: str, at: int) -> str:
        b, op = base(x), x[:1] if x != base(x) else ""
        v = vals[b]
        if b in g.consts:
            k = g.consts[b][1]
            if op in ("", "~"):
                k = ~k if op else k
                return lit(v.width, k, signed=True) if v.signed else lit(v.width, k & ((1 << v.width) - 1))
            if b not in const_wires:
                const_wires[b] = f"k_{b}"
                inv_lines.append(f"    wire [{v.width - 1}:0] k_{b} = {lit(v.width, k & ((1 << v.width) - 1))};")
            e = const_wires[b]
        else:
            assert at >= ready[b], (b, at, ready[b])
            e = src[b] if at == ready[b] else f"h_{b}_{(at - ready[b] - 1) // ii}"
        if not op:
            return e
        if (op, e) not in inverted:
            inverted[(op, e)] = f"n{len(inverted)}_{b}"
            rhs = f"~{e}" if op == "~" else g.unary[op](e, v)
            inv_lines.append(f"    wire {'signed ' if v.signed else ''}[{v.width - 1}:0] {inverted[(op, e)]} = {rhs};")
        return inverted[(op, e)]

    L = module_header(module, banner, ["input  wire clk", "input  wire rst", "input  wire en", "input  wire i_valid"]
                      + [port("input", f"i_{v.name}", v.width) for v in g.inputs]
                      + ["output wire o_take", "output wire o_valid"]
                      + [port("output", f"o_{p}", vals[v].width) for p, v in g.outputs])
    L.append(f"    // II {ii}, {t_out} cycles from the taking cycle to o_valid; units: "
             + ", ".join(f"{s.units[k]} {k}" for k in sorted(s.units)) + (f"; {g.note}" if g.note else ""))
    if ii > 1:
        L.append(f"    reg [{ph.width - 1}:0] ph;   // the phase of the modulo schedule")
        L.append(f"    assign o_take = ph == {ph.width}'d0;")
    else:
        L.append("    assign o_take = 1'b1;")
    once: dict = {}       # module-level lines the kinds share
    seq: list = []        # (condition, lines) under en
    kept: list = []       # lines under en of the kinds whose registers synthesis keeps (Kind.kept)
    cleared: list = []    # registers also cleared on rst
    body: list = []
    decl: list = []
    for (k, u) in sorted(slots_of):
        kind, sl, name = g.kinds[k], slots_of[(k, u)], uname(k, u)
        lines, uq, uc = [], [], []
        U = Unit(name, kind, sl, ii, phase_of[(k, u)], lines, uq, uc, used_of[(k, u)], once, chained(kind, clock))
        U.read_widths = {}
        for i, sg in enumerate(kind.ins):
            alts: dict[str, list[int]] = {}
            ws = []
            for p in sorted(sl):
                r = sl[p].reads[i]
                if r is not None:
                    ws.append(_read_width(vals[base(r)], sg))
            if not ws:
                continue
            W = max(ws)
            U.read_widths[i] = ws
            ahead = i in ahead_of(kind, ii, clock)
            before = ahead and kind.ahead_before_mux
            const = set()
            for p in sorted(sl):
                r = sl[p].reads[i]
                if r is None:
                    continue
                v, e = vals[base(r)], use(r, s.start[sl[p].name] - ahead)
                ext = e if v.width == W else (sext(e, v.width, W) if v.signed else zext(e, v.width, W))
                if base(r) in g.consts:
                    const.add(ext)
                # read ahead: chosen in the cycle before the operation's phase
                alts.setdefault(ext, []).append((p - 1) % ii if ahead and not before else p)
            if before:
                # each source into a register of the unit's own, then the multiplexer
                regs = {(x if x in const else U.inner(f"t{i}_{j}", W, x, sg)): ps
                        for j, (x, ps) in enumerate(alts.items())}
                mux(lines, U.arg(i), W, sg, regs, phase_of[(k, u)])
            elif ahead:
                U._early.add(i)
                mux(lines, U.t(f"e{i}"), W, sg, alts, phase_of[(k, u)])
                U.inner(f"a{i}", W, U.t(f"e{i}"), sg)
            else:
                mux(lines, U.arg(i), W, sg, alts, phase_of[(k, u)])
        kind.build(U)
        if copies and any(phase_of[(k, u)].name in x for x in lines):
            phases_used.add((k, u))
        regs_to = kept if kind.kept else seq
        decl += [d for d, _ in U._inner]
        regs_to.extend(a for _, a in U._inner)
        for j, sg in enumerate(kind.outs):
            if U.used(j) or j in U._nets:
                decl.append(f"    {'wire' if j in U._nets else 'reg'} {'signed ' if sg else ''}"
                            f"[{U.out_width(j) - 1}:0] {U.out(j)};")
        body += [f"    // {name}: " + ", ".join(f"{sl[p].name}" + (f" (phase {p})" if ii > 1 else "") for p in sorted(sl))]
        # the units sit in one UNUSEDSIGNAL region; a helper's own region would end it early
        body += [x for x in lines if "UNUSEDSIGNAL */" not in x]
        regs_to.extend(uq)
        cleared += uc
    hold = []
    for x in sorted(last, key=lambda v: (ready[v], v)):
        if last[x] <= ready[x]:
            continue
        K = (last[x] - ready[x] - 1) // ii + 1
        w = vals[x].width
        decl.append(f"    reg {'signed ' if vals[x].signed else ''}{f'[{w - 1}:0] ' if w > 1 else ''}"
                    + ", ".join(f"h_{x}_{j}" for j in range(K)) + ";")
        regs = [f"h_{x}_0 <= {src[x]};"] + [f"h_{x}_{j} <= h_{x}_{j - 1};" for j in range(1, K)]
        if copies and g.hold_copies:
            # a chain on copies of its own, one per HOLD_COPY_STAGES registers of it
            for g0 in range(0, K, HOLD_COPY_STAGES):
                hp = _Phase(ii, f"ph_h_{x}_{g0 // HOLD_COPY_STAGES}")
                hold_copies.append(hp.name)
                hold.append((hp(ready[x] % ii), regs[g0:g0 + HOLD_COPY_STAGES]))
            continue
        # loaded on the phase copy of the unit that makes the value (beside it), an input's on ph
        ku = (node[made[x]].kind, s.unit[made[x]]) if x in made else None
        hp = phase_of[ku] if ku is not None else ph
        if hp is not ph and ii > 1:
            phases_used.add(ku)
        hold.append((hp(ready[x] % ii), regs))
    n = t_out
    take = "i_valid && o_take" if ii > 1 else "i_valid"
    nxt = f"{{v[{n - 2}:0], {take}}}" if n > 1 else take
    files = {}
    if copies:
        files[f"{module}_ph.v"] = phase_module(f"{module}_ph", banner, ph.width, ii)
        body += ["    // the phase counter's copies, one beside each unit that reads it, all running free"
                 " (PHASE_COPY_UNITS)"]
        for pn in [phase_of[ku].name for ku in sorted(phases_used)] + hold_copies:
            body += [f"    wire [{ph.width - 1}:0] {pn};",
                     f"    {module}_ph {pn}_i (.clk(clk), .rst(rst), .en(en), .ph({pn}));"]
    L += decl
    L.append(f"    reg [{n - 1}:0] v;   // item valid, cycle by cycle")
    for x in once.values():
        L += x
    L += inv_lines
    L.append("    /* verilator lint_off UNUSEDSIGNAL */  // a shared unit makes every bit of its kind; an operation may use fewer")
    L += body
    L.append("    /* verilator lint_on UNUSEDSIGNAL */")
    L.append("    always @(posedge clk) begin")
    L.append("        if (rst) begin")
    L.append(f"            v <= {n}'d0;")
    if ii > 1:
        L.append(f"            ph <= {ph.width}'d0;")
    L += [f"            {r} <= {w}'d0;" for r, w, _ in cleared]
    L.append("        end else if (en) begin")
    L.append(f"            v <= {nxt};")
    if ii > 1:
        idle = "" if copies else f"{nxt} == {n}'d0 || "
        L.append(f"            ph <= {idle}ph == {ph.width}'d{ii - 1} ? {ph.width}'d0 : ph + {ph.width}'d1;")
    L += [f"            {r} <= {e};" for r, _, e in cleared]
    L.append("        end")
    L.append("    end")
    L.append("    always @(posedge clk) begin")
    L.append("        if (en) begin")
    L += [f"            {x}" for x in seq]
    for cond, lines in hold:
        if cond == "1'b1":
            L += [f"            {x}" for x in lines]
        else:
            L.append(f"            if ({cond}) begin")
            L += [f"                {x}" for x in lines]
            L.append("            end")
    L.append("        end")
    L.append("    end")
    if kept:
        L += ["    (* keep *)"] + enabled_block([f"            {x}" for x in kept])
    L.append(f"    assign o_valid = v[{n - 1}];")
    L += [f"    assign o_{p} = {use(v, t_out)};" for p, v in g.outputs]
    L += end_module()
    return Built("\n".join(L) + "\n", n, dict(s.units), s, MUX_BITS[0], files, ii - 1 if copies else 0)


def emit_top(module: str, core: str, banner: str, ins: list, outs: list, g: Graph, core_latency: int,
             what: str, ii: int = 1) -> tuple[str, int]:
    """`module`: the core built at interval ii running free behind the output FIFO with credits
    (full backpressure, depth for one result every ii cycles), taking an input only while its
    o_take is high. ins, outs: the streaming ports (name, width), s_<input> and m_<output> of
    the graph's names. Returns (text, latency from the input handshake to m_valid)."""
    from .module import stream_ports
    from .pipeline import credit_fifo
    assert [n for n, _ in ins] == [f"s_{v.name}" for v in g.inputs], (ins, g.inputs)
    assert [n for n, _ in outs] == [f"m_{p}" for p, _ in g.outputs], (outs, g.outputs)
    L = module_header(module, banner, stream_ports(ins, outs))
    L.append(f"    // {what}")
    W = sum(w for _, w in outs)
    fifo, latency = credit_fifo(W, core_latency, "c_valid", "c_data", "{" + ", ".join(n for n, _ in outs) + "}", "c_take",
                                ii)
    L += ["    wire c_take;"] + fifo
    L += ["    wire c_valid;"] + [f"    wire {f'[{w - 1}:0] ' if w > 1 else ''}c_{n[2:]};" for n, w in outs]
    L.append(f"    wire [{W - 1}:0] c_data = {{" + ", ".join(f"c_{n[2:]}" for n, _ in outs) + "};")
    L.append(f"    {core} core (.clk(clk), .rst(rst), .en(1'b1), .i_valid(acc), "
             + ", ".join(f".i_{n[2:]}({n})" for n, _ in ins) + ", .o_take(c_take), .o_valid(c_valid), "
             + ", ".join(f".o_{n[2:]}(c_{n[2:]})" for n, _ in outs) + ");")
    L += end_module()
    return "\n".join(L) + "\n", latency
