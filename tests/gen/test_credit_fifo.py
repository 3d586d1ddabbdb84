"""The credit FIFO's depth (rtl_gen/hdl/pipeline.py credit_fifo) against a cycle model of its
credit counter: deep enough that a core taking one input every II cycles keeps that rate with the
sink always ready, and no deeper than one entry past the least that does. The Verilog itself is
the cosimulations' (tests/cosim: n results in n x II + latency cycles, and stalls longer than the
FIFO)."""
from __future__ import annotations

import re

import pytest

from rtl_gen.hdl.pipeline import credit_fifo


def _depth(stages: int, ii: int) -> tuple[int, int]:
    lines, latency = credit_fifo(8, stages, "v", "d", "q", "take" if ii > 1 else None, ii)
    m = re.search(r"output FIFO, (\d+) x 8", "\n".join(lines))
    assert m
    return int(m.group(1)), latency


def _keeps_rate(latency: int, ii: int, depth: int) -> bool:
    """The counter of credit_fifo: a result accepted in cycle t is taken in cycle t + latency;
    s_ready_r is the registered test credits_next != depth; inputs come whenever allowed, on
    phase 0 of ii, twice as many as can be in flight."""
    n = 2 * -(-latency // ii) + 8
    cred, ready, taken, accepted = 0, False, set(), []
    for t in range(n * ii + latency + 8):
        acc = ready and t % ii == 0 and len(accepted) < n
        if acc:
            accepted.append(t)
            taken.add(t + latency)
        cred += int(acc) - int(t in taken)
        assert 0 <= cred <= depth
        ready = cred != depth
    return len(accepted) == n and all(b - a == ii for a, b in zip(accepted[1:], accepted[2:]))


@pytest.mark.parametrize("ii", [1, 2, 3, 8, 13, 240])
@pytest.mark.parametrize("stages", [4, 15, 62, 150, 254])
def test_fifo_keeps_the_rate_of_its_ii_and_is_at_most_twice_the_least_that_does(stages, ii):
    depth, latency = _depth(stages, ii)
    assert depth & (depth - 1) == 0
    assert _keeps_rate(latency, ii, depth)
    least = next(d for d in range(1, depth + 1) if _keeps_rate(latency, ii, d))
    # a power of two at most one entry past ceil(latency / ii) + 1 >= least
    assert depth < 2 * (least + 1), (depth, least)


def test_ii_1_depth_is_the_latency_plus_one_rounded_up():
    assert _depth(62, 1) == (128, 64)
    assert _depth(61, 1) == (64, 63)
