"""Chaining operations within a clock: the scheduler's rule (schedule/modulo.py, clock), the
target's delay model against its own measurement (hdl/delay.py, rtl_gen/targets/ecp5_8.json),
and a CORDIC graph built for a clock (hdl/modulo.emit_core, clock)."""
from __future__ import annotations

import json
import os

import pytest

from rtl_gen.hdl import delay, modulo
from rtl_gen.kernels.cordic import graph as cordic_graph
from rtl_gen.kernels.cordic import spec as cordic_spec
from rtl_gen.schedule.modulo import Op, schedule

import genhdr


def _line(n: int, d: float) -> list:
    return [Op(f"o{i}", "a", 0, (f"o{i - 1}",) if i else ("x",), d) for i in range(n)]


@pytest.mark.parametrize("n,d,clock", [(12, 3.0, 10.0), (12, 3.0, 9.0), (7, 2.5, 5.0), (5, 4.0, 4.0), (9, 1.0, 100.0)])
def test_a_line_of_operations_takes_as_many_per_cycle_as_fit_the_clock(n, d, clock):
    s = schedule(_line(n, d), 1, inputs=["x"], clock=clock)
    m = int(clock // d)   # whole operations of d ns in one clock
    assert [s.start[f"o{i}"] for i in range(n)] == [i // m for i in range(n)]
    assert all(s.arrival[f"o{i}"] <= clock for i in range(n))


def test_without_a_clock_delays_count_nothing():
    s = schedule(_line(6, 3.0), 1, inputs=["x"])
    assert all(s.start[f"o{i}"] == 0 for i in range(6))   # latency 0, no clock: all in cycle 0


def test_a_registered_operation_starts_after_its_latency_whatever_its_delay():
    ops = [Op("a", "k", 1, ("x",), 2.0), Op("b", "k", 1, ("a",), 2.0), Op("c", "k", 0, ("b",), 3.0)]
    s = schedule(ops, 1, inputs=["x"], clock=10.0)
    assert (s.start["a"], s.start["b"], s.start["c"]) == (0, 1, 2)
    assert s.arrival["b"] == 0.0 and s.arrival["c"] == 3.0


def test_an_operation_longer_than_the_clock_is_refused():
    with pytest.raises(ValueError, match="longer than the 2.0 ns clock"):
        schedule(_line(3, 3.0), 1, inputs=["x"], clock=2.0)


def test_the_delay_model_is_its_measurement_within_the_stated_residual():
    with open(delay.FILE) as f:
        m = json.load(f)
    fit = m["fit"]
    # the fit's worst point is stated in the file; it is what a chain's estimate may miss by
    assert fit["worst_residual_ns"] <= 0.3
    # + 0.01: the stored constants' rounding (t0 and a to 1e-3, b to 1e-4: at most
    # 0.0005 + 4 (0.0005 + 36 x 0.00005) = 0.0097 ns at k = 4, W = 36)
    for p in m["points"]:
        model = fit["t0_ns"] + p["k"] * delay.addsub(p["w"])
        assert abs(model - p["ns"]) <= fit["worst_residual_ns"] + 0.01, p
    # the multiplexer's share: the muxed chains' periods less the plain ones', on average
    plain = {(p["w"], p["k"]): p["ns"] for p in m["points"]}
    extra = [p["ns"] - plain[(p["w"], p["k"])] for p in m["mux_points"]]
    assert delay.mux(4) == pytest.approx(sum(extra) / len(extra), abs=1e-3)
    assert delay.mux(1) == 0 and delay.mux(16) == 2 * delay.mux(4)


def _cv32():
    return cordic_graph.graph(cordic_spec.from_file(os.path.join(genhdr.ROOT, "specs", "cordic", "cv32.json")))


@pytest.mark.parametrize("mhz", [150, 100, 50])
def test_cv32_chained_for_a_clock_keeps_every_cycle_within_its_budget(mhz):
    g = _cv32()
    budget = delay.budget_ns(mhz)
    b = modulo.emit_core(g, "t_core", "test", 1, clock=budget)
    s = b.schedule
    assert all(a <= budget + 1e-9 for a in s.arrival.values())
    # as many iterations per cycle as fit: the 32 of the longest path take at least
    # 32 / floor(budget / one iteration's delay) cycles
    it = delay.addsub(max(v.width for v in g.inputs) + 12 + 2)
    assert b.latency < modulo.emit_core(g, "t_core", "test", 1).latency
    assert b.latency >= 32 // max(1, int(budget // it))
    # no unit of a chained kind has an output register: its outputs are assigned wires
    assert "assign y0_" in b.text


def test_chaining_a_kind_with_registers_of_its_own_is_refused():
    from rtl_gen.hdl.modulo import Graph, Kind, Node, Val

    def build(U):
        U.reg(0, U.inner("r", 8, U.arg(0)))
    k = Kind("k", 1, (False,), (False,), build, delay=lambda ws: 1.0)
    g = Graph([Val("x", 8)], [Node("n", "k", ("x",), (Val("y", 8),))], [("y", "y")], {"k": k})
    with pytest.raises(ValueError, match="cannot be chained"):
        modulo.emit_core(g, "t", "test", 1, clock=5.0)
