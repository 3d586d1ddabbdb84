"""The target's delay model for chaining operations within a clock (schedule/modulo.py, clock):
the ECP5 LFE5U-85F-8 as Yosys 0.23 and nextpnr-ecp5 place it, measured by
scripts/calibrate_delay.py into rtl_gen/targets/ecp5_8.json (its points and their fit).

A clock period of T ns holds T0 of registers and wiring (clock to output, setup, the hops in and
out) and then chained operations: one add/subtract of W bits whose direction a sign bit picks
(a CORDIC iteration, and the gain and translation adders, which are simpler) takes
A + B W; a shared unit's 4:1 operand multiplexer adds MUX. The scheduler is given the period
less T0 as its budget (budget_ns), so that a chain it accepts is one the measurement says fits."""
from __future__ import annotations

import functools
import json
import os

FILE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "targets", "ecp5_8.json")


@functools.lru_cache(maxsize=None)
def _fit() -> dict:
    with open(FILE) as f:
        return json.load(f)["fit"]


def addsub(w: int) -> float:
    """ns of one chained add/subtract of w bits, its direction from a sign bit."""
    f = _fit()
    return f["a_ns"] + f["b_ns_per_bit"] * w


def mux(ii: int) -> float:
    """ns a shared unit's operand multiplexer of up to ii alternatives adds: the measured 4:1
    multiplexer per level of a tree of them (ceil(log4 ii) levels; the deeper trees are that
    measurement extended, not measured)."""
    levels, n = 0, 1
    while n < ii:
        levels, n = levels + 1, n * 4
    return _fit()["mux_ns"] * levels


def budget_ns(mhz: float) -> float:
    """The chaining budget of one cycle at mhz: its period less the registers' and wiring's T0."""
    b = 1000.0 / mhz - _fit()["t0_ns"]
    if b <= 0:
        raise ValueError(f"{mhz} MHz: its period is no longer than the registers' {_fit()['t0_ns']} ns")
    return b
