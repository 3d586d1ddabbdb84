"""Modulo scheduling and binding of an acyclic dataflow graph for a target initiation interval.

A graph is a list of operations, each of a resource kind (a unit type: "mul", "add", a CORDIC
stage, ...) with a latency in cycles and the values it reads (other operations' results or the
graph's inputs, ready at cycle 0). Every unit is pipelined: it takes a new operation every cycle.
With an initiation interval II, a new input item enters every II cycles, so one unit serves up to
II operations of an item, one in each slot t mod II: the modulo reservation table.

    schedule(ops, ii, units=None) -> Schedule

units: unit count per kind; by default the fewest that II allows, ceil(operations / II). Every
operation starts once its operands are ready and a unit of its kind has its slot free, taken in
order of the longest path from the operation to the end (ties: the graph's order). Our kernels'
graphs have no recurrence (nothing carried from one item to the next), so this list schedule
always succeeds: a kind with u units and n <= u * II operations has a free slot within II
cycles of any start. II = 1 with the fewest units gives every operation a unit of its own at its
earliest cycle (the ASAP pipeline); a large II with one unit per kind, the folded core.

ResMII, the smallest II a unit budget allows, is max over kinds of ceil(n / u) (res_mii).

Binding: an operation goes to the unit of its kind, free in its slot, that adds the fewest
multiplexer input bits. A unit running several operations multiplexes each operand over the
distinct sources its operations read (a source: a unit's output register in the cycle its value
is ready, or the value's holding register; one read by all is a plain wire) and its parameters
(a CORDIC iteration's shift) over the distinct parameter sets. Cost of a unit: the bits of each
operand whose source the unit does not read there yet, and the operation's widest operand if its
parameters are new to the unit; a unit without operations half of what a unit with nothing in
common would, after a unit of the same cost; ties go to the lowest unit. A kind with a unit per
operation gives each its own. The operations that share a unit
then tend to be the same step of parallel chains (iteration j of several vectors rotated by
one angle), which reads its operands from the same units, rather than consecutive steps of one
chain, each with its own shift. Operations without operand information take the lowest free unit.

Reading ahead (Op.ahead, Op.early): an operation may read some operands a cycle before it
starts (a shared unit registers a multiplexed control bit beside the logic it drives); those
sources must be ready a cycle earlier, and the binder counts their sources in that cycle.

Chaining (clock given, in ns): an operation has a delay, the time of its logic from operands to
result, besides its latency, the registers after that logic. One of latency 0 makes its result
in the cycle it starts, delay ns after its last operand arrives there, so a reader may start in
the same cycle (chained) if its own logic still fits before the clock edge; otherwise the
reader starts in the next cycle and reads the value from a register (the binder's holding
chain), arriving at 0 ns. A value from a register or an input arrives at 0 ns of its ready
cycle. Without a clock every delay counts 0, as before."""
from __future__ import annotations

from dataclasses import dataclass, field
from math import ceil


@dataclass(frozen=True)
class Op:
    name: str
    kind: str
    latency: int
    reads: tuple[str, ...] = ()   # operation names or graph inputs
    delay: float = 0.0            # ns of logic before the first register or the result (chaining)
    # for the binder (below): per operand (position, source in reads or None for a constant,
    # which of the source's results and in what form, bits), and the parameters as a key
    operands: tuple = ()
    params: str = ""
    # operand positions read a cycle ahead of the start, into a register of the unit (a shared
    # unit's multiplexed control bit, registered beside the logic it drives; for the binder),
    # and their sources (in reads), which must be ready a cycle before the operation starts
    ahead: tuple = ()
    early: frozenset = frozenset()


@dataclass
class Schedule:
    ii: int
    units: dict[str, int]         # kind -> units
    start: dict[str, int]         # operation -> cycle it takes its operands
    unit: dict[str, int]          # operation -> the unit of its kind it runs on
    ready: dict[str, int]         # operation or input -> cycle its value is ready
    length: int = 0               # cycles from an item's start to its last result
    slots: dict = field(default_factory=dict)  # (kind, unit, start mod II) -> operation
    arrival: dict = field(default_factory=dict)  # value -> ns into its ready cycle it is there

    def lifetime(self, ops: list[Op]) -> dict[str, int]:
        """Cycles each value must be held after it is ready: until its last reader starts."""
        last = {v: self.ready[v] for v in self.ready}
        for o in ops:
            for r in o.reads:
                last[r] = max(last[r], self.start[o.name] - (r in o.early))
        return {v: last[v] - self.ready[v] for v in last}


def res_mii(ops: list[Op], units: dict[str, int]) -> int:
    count = _count(ops)
    for k in count:
        if units.get(k, 0) < 1:
            raise ValueError(f"no unit of kind '{k}' ({count[k]} operations)")
    return max((ceil(n / units[k]) for k, n in count.items()), default=1)


def _count(ops: list[Op]) -> dict[str, int]:
    out: dict[str, int] = {}
    for o in ops:
        out[o.kind] = out.get(o.kind, 0) + 1
    return out


def _check(ops: list[Op], inputs: set[str]) -> None:
    names = set()
    for o in ops:
        if o.name in names or o.name in inputs:
            raise ValueError(f"operation '{o.name}' defined twice")
        if o.latency < 0:
            raise ValueError(f"operation '{o.name}': latency {o.latency}")
        for r in o.reads:
            if r not in names and r not in inputs:
                raise ValueError(f"operation '{o.name}' reads '{r}', which no earlier operation or input gives")
        names.add(o.name)


def schedule(ops: list[Op], ii: int, units: dict[str, int] | None = None, inputs=(),
             clock: float | None = None, late=()) -> Schedule:
    """The modulo schedule of ops (in an order where every operand comes first) at interval ii;
    with clock (ns), operations chained within a cycle where their delays fit. late: kinds with
    a unit per operation whose operations start as late as their readers allow (a copy of a
    value made beside each reader: held once at its source rather than once per copy)."""
    inputs = set(inputs)
    _check(ops, inputs)
    if ii < 1:
        raise ValueError(f"II {ii}: at least 1")
    if clock is not None:
        if clock <= 0:
            raise ValueError(f"clock {clock} ns: more than 0")
        slow = [o.name for o in ops if o.delay > clock]
        if slow:
            raise ValueError(f"operations longer than the {clock} ns clock: {', '.join(slow[:5])}")
    count = _count(ops)
    units = dict(units) if units is not None else {k: ceil(n / ii) for k, n in count.items()}
    if res_mii(ops, units) > ii:
        raise ValueError(f"II {ii} below the units' ResMII {res_mii(ops, units)} ({units})")
    readers: dict[str, list[Op]] = {o.name: [] for o in ops}
    for o in ops:
        for r in o.reads:
            if r in readers:
                readers[r].append(o)
    # the path to the end in cycles, a chained operation counting its share of a clock
    step = {o.name: (o.latency or (o.delay / clock if clock else 0)) for o in ops}
    height: dict[str, float] = {}
    for o in reversed(ops):
        height[o.name] = step[o.name] + max((height[u.name] for u in readers[o.name]), default=0)
    order = {o.name: i for i, o in enumerate(ops)}
    ready = {x: 0 for x in inputs}
    arrival = {x: 0.0 for x in inputs}
    start, unit, slots = {}, {}, {}
    kind_of = {o.name: o.kind for o in ops}
    alts: dict = {}      # (kind, unit, operand position) -> the sources that operand reads
    psets: dict = {}     # (kind, unit) -> the parameter keys of its operations

    def source(r, tag, t: int):
        if r is None:
            return ("c", tag)    # a constant: a literal
        if r in kind_of and t == ready[r]:
            return ("u", kind_of[r], unit[r], tag)
        return ("h", r, tag, (t - ready[r] - 1) // ii if t > ready[r] else -1)

    def cost(o: Op, u: int, t: int):
        if (o.kind, u) not in psets:
            # an empty unit: every unit of the kind is filled in the end, and what an operation
            # saves by opening one, those that join it later may pay. Half the cost of a unit
            # with nothing in common (sanchez5 d32 at II 2, multiplexer input bits: lowest free
            # unit 34,564; an empty unit free 14,251; at full cost 21,875; at half 1,527, measured
            # before the DH graph's control-bit copies)
            return (0.5 * (sum(w for *_, w in o.operands) + max((w for *_, w in o.operands), default=1)), 1)
        c = sum(w for i, r, tag, w in o.operands
                if alts.get((o.kind, u, i)) and source(r, tag, t - (i in o.ahead)) not in alts[(o.kind, u, i)])
        if o.params not in psets[(o.kind, u)]:
            c += max((w for *_, w in o.operands), default=1)
        return (c, 0)

    pending = sorted(ops, key=lambda o: (-height[o.name], order[o.name]))
    # an operation waits for its operands: take them in priority order among those whose
    # operands are all scheduled (the graph's order guarantees one always is)
    while pending:
        o = next(p for p in pending if all(r in ready for r in p.reads))
        pending.remove(o)
        t = max((ready[r] + (r in o.early) for r in o.reads), default=0)
        # ns into cycle t at which the last operand is there
        at = max((arrival[r] for r in o.reads if ready[r] == t), default=0.0) if clock else 0.0
        if clock and at + o.delay > clock:
            t, at = t + 1, 0.0   # from the registers, in the next cycle
        for _ in range(ii):
            free = [u for u in range(units[o.kind]) if (o.kind, u, t % ii) not in slots]
            if free:
                break
            t, at = t + 1, 0.0
        else:
            raise AssertionError(f"no slot for {o.name}: {count[o.kind]} operations on {units[o.kind]} units at II {ii}")
        u = free[0]
        if units[o.kind] >= count[o.kind]:
            # a unit per operation: none shares (the lowest never used)
            u = next(x for x in free if (o.kind, x) not in psets)
            psets[(o.kind, u)] = {o.params}
        elif o.operands or o.params:
            u = min(free, key=lambda x: (cost(o, x, t), x))
            for i, r, tag, _ in o.operands:
                alts.setdefault((o.kind, u, i), set()).add(source(r, tag, t - (i in o.ahead)))
            psets.setdefault((o.kind, u), set()).add(o.params)
        start[o.name], unit[o.name] = t, u
        slots[(o.kind, u, t % ii)] = o.name
        ready[o.name] = t + o.latency
        arrival[o.name] = at + o.delay if clock and o.latency == 0 else 0.0
    for o in reversed(ops):
        if o.kind not in late or not readers[o.name]:
            continue
        if units[o.kind] < count[o.kind] or o.latency < 1:
            raise ValueError(f"kind '{o.kind}' starts late only with a unit per operation and registered results")
        t = min(start[u.name] - (o.name in u.early) for u in readers[o.name]) - o.latency
        if t > start[o.name]:
            del slots[(o.kind, unit[o.name], start[o.name] % ii)]
            start[o.name], ready[o.name] = t, t + o.latency
            slots[(o.kind, unit[o.name], t % ii)] = o.name
    length = max((ready[o.name] for o in ops), default=0)
    return Schedule(ii, units, start, unit, ready, length, slots, arrival)
