"""The modulo scheduler (rtl_gen/schedule/modulo.py): on random acyclic graphs and on the
floating-point kernels' graphs, every schedule is legal (operands ready before an operation
starts, no two operations in one unit's slot, no more units than given), II = 1 is the ASAP
pipeline, and the errors it must refuse are refused."""
from __future__ import annotations

import random
from math import ceil

import pytest

from rtl_gen.kernels.fp import flow as fp_flow
from rtl_gen.kernels.fp import fk5
from rtl_gen.schedule.modulo import Op, res_mii, schedule

KINDS = {"mul": 5, "add": 7, "sincos": 30, "cordic": 1}


def random_graph(rng: random.Random, n: int) -> tuple[list[Op], list[str]]:
    inputs = [f"i{k}" for k in range(rng.randint(1, 4))]
    ops, names = [], list(inputs)
    for k in range(n):
        kind = rng.choice(sorted(KINDS))
        reads = tuple(dict.fromkeys(rng.sample(names, min(len(names), rng.randint(0, 2)))))
        ops.append(Op(f"n{k}", kind, KINDS[kind] + rng.randint(0, 2), reads))
        names.append(f"n{k}")
    return ops, inputs


def assert_legal(ops: list[Op], s, inputs) -> None:
    ready = {x: 0 for x in inputs}
    ready.update({o.name: s.start[o.name] + o.latency for o in ops})
    taken = set()
    for o in ops:
        assert all(s.start[o.name] >= ready[r] for r in o.reads), o
        assert 0 <= s.unit[o.name] < s.units[o.kind], o
        slot = (o.kind, s.unit[o.name], s.start[o.name] % s.ii)
        assert slot not in taken, (o, slot)
        taken.add(slot)
    assert s.length == max((ready[o.name] for o in ops), default=0)
    assert s.ready == ready


def asap(ops: list[Op], inputs) -> dict[str, int]:
    ready = {x: 0 for x in inputs}
    out = {}
    for o in ops:
        out[o.name] = max((ready[r] for r in o.reads), default=0)
        ready[o.name] = out[o.name] + o.latency
    return out


@pytest.mark.parametrize("seed", range(40))
def test_random_graphs_are_scheduled_legally_at_every_ii(seed):
    rng = random.Random(seed)
    ops, inputs = random_graph(rng, rng.randint(1, 60))
    count = {k: sum(1 for o in ops if o.kind == k) for k in KINDS}
    for ii in sorted({1, 2, 3, rng.randint(4, 20), max(count.values())}):
        s = schedule(ops, ii, inputs=inputs)
        assert s.units == {k: ceil(n / ii) for k, n in count.items() if n}
        assert_legal(ops, s, inputs)


@pytest.mark.parametrize("seed", range(20))
def test_a_unit_budget_gives_its_res_mii_and_a_legal_schedule(seed):
    rng = random.Random(1000 + seed)
    ops, inputs = random_graph(rng, rng.randint(5, 60))
    kinds = {o.kind for o in ops}
    units = {k: rng.randint(1, 4) for k in kinds}
    ii = res_mii(ops, units)
    s = schedule(ops, ii, units, inputs=inputs)
    assert_legal(ops, s, inputs)
    assert s.units == units
    if ii > 1:
        with pytest.raises(ValueError, match="ResMII"):
            schedule(ops, ii - 1, units, inputs=inputs)


@pytest.mark.parametrize("seed", range(20))
def test_ii_1_is_the_asap_pipeline(seed):
    rng = random.Random(2000 + seed)
    ops, inputs = random_graph(rng, rng.randint(1, 60))
    assert schedule(ops, 1, inputs=inputs).start == asap(ops, inputs)


LAT = {"mul": 5, "add": 7, "sub": 7, "sincos": 30}


def test_seed_kernel_graph_at_ii_1_is_the_pipelines_own_schedule():
    """fp/flow.py's ASAP schedule, which the pipelined kernel is built on, is the II = 1 point."""
    f = fk5.flow({"d1": 1, "d2": 2, "l2": 3})
    ops = fp_flow.modulo_ops(f, LAT)
    start, _ = fp_flow.schedule(f, LAT)
    s = schedule(ops, 1, inputs=f.inputs)
    assert s.start == {o.name: start[o.name] for o in ops}
    assert_legal(ops, s, f.inputs)


def test_seed_kernel_graph_units_fall_as_ii_grows_and_stay_legal():
    f = fk5.flow({"d1": 1, "d2": 2, "l2": 3})
    ops = fp_flow.modulo_ops(f, LAT)
    n = {k: sum(1 for o in ops if o.kind == k) for k in ("mul", "add", "sincos")}
    assert n == {"mul": 36, "add": 16, "sincos": 4}   # fk5.py's OPS and TRIG
    last = None
    for ii in (1, 2, 3, 4, 8, 16, 36):
        s = schedule(ops, ii, inputs=f.inputs)
        assert_legal(ops, s, f.inputs)
        assert s.units == {k: ceil(v / ii) for k, v in n.items()}
        if last is not None:
            assert sum(s.units.values()) <= sum(last.units.values())
        last = s
    assert last.units == {"mul": 1, "add": 1, "sincos": 1}


def test_refuses_what_is_not_a_schedulable_graph():
    with pytest.raises(ValueError, match="reads 'x'"):
        schedule([Op("a", "add", 1, ("x",))], 1)
    with pytest.raises(ValueError, match="defined twice"):
        schedule([Op("a", "add", 1), Op("a", "add", 1)], 1)
    with pytest.raises(ValueError, match="at least 1"):
        schedule([Op("a", "add", 1)], 0)
    with pytest.raises(ValueError, match="no unit of kind 'mul'"):
        schedule([Op("a", "mul", 1)], 4, {"add": 1})


def test_a_late_kind_starts_where_its_first_reader_needs_it():
    """A value copied beside each reader (a kind with a unit per operation) is made as late as
    its readers allow: one latency before the earliest reader, so its operand, not each copy,
    is the value held across the gap. A kind that is shared, or not registered, is refused."""
    ops = [Op("a", "add", 3, ("x",)), Op("b", "add", 3, ("a",)), Op("c", "cp", 1, ("x",)),
           Op("d", "cp", 1, ("x",)), Op("e", "use", 1, ("b", "c")), Op("f", "use", 1, ("e", "d"))]
    early = schedule(ops, 1, inputs=["x"])
    assert (early.start["c"], early.start["d"]) == (0, 0)
    s = schedule(ops, 1, inputs=["x"], late={"cp"})
    assert_legal(ops, s, ["x"])
    assert s.start["e"] == 6 and s.start["f"] == 7, "the readers keep their ASAP starts"
    assert (s.start["c"], s.start["d"]) == (5, 6), "one cycle (the copy's latency) before each reader"
    s2 = schedule(ops, 2, {"add": 1, "cp": 2, "use": 1}, inputs=["x"], late={"cp"})
    assert_legal(ops, s2, ["x"])
    assert all(s2.ready[c] == min(s2.start[r.name] for r in ops if c in r.reads) for c in ("c", "d"))
    with pytest.raises(ValueError, match="unit per operation"):
        schedule(ops, 2, {"add": 1, "cp": 1, "use": 1}, inputs=["x"], late={"cp"})
    with pytest.raises(ValueError, match="registered"):
        schedule([Op("c", "cp", 0, ("x",)), Op("e", "use", 1, ("c",))], 1, inputs=["x"], late={"cp"})
