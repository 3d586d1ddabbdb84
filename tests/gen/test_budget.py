"""Resource budgets of the dataflow graphs: the MULT18X18D count of an inferred product against
Yosys itself, the count of a whole graph against a synthesized core's, and the II a budget picks
(hdl/modulo.py: resources, budget_ii; emit.py: ii_list)."""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from math import ceil

import pytest

from rtl_gen import emit
from rtl_gen.hdl import modulo
from rtl_gen.hdl.mul import inferred_mult18
from rtl_gen.kernels.biped import arith as biped_arith
from rtl_gen.kernels.biped import graph as biped_graph
from rtl_gen.kernels.cordic import graph as cordic_graph
from rtl_gen.kernels.cordic import spec as cordic_spec

import genhdr


def _yosys_mult18(tmp_path, signed: bool, aw: int, bw: int) -> int:
    s = "signed " if signed else ""
    v = tmp_path / f"m_{aw}_{bw}.v"
    v.write_text(f"module m(input clk, input {s}[{aw - 1}:0] a, input {s}[{bw - 1}:0] b,\n"
                 f"         output reg [{aw + bw - 1}:0] y);\n"
                 "    always @(posedge clk) y <= a * b;\nendmodule\n")
    out = subprocess.run(["yosys", "-q", "-p", f"read_verilog {v}; synth_ecp5 -top m; tee -o {v}.stat stat"],
                         capture_output=True, text=True, check=True)
    assert out.returncode == 0
    m = re.search(r"MULT18X18D\s+(\d+)", open(f"{v}.stat").read())
    return int(m.group(1)) if m else 0


# the rule's edges: no block for a 1-bit operand, a 1-bit last piece in LUTs, a 2-bit one in a block
@pytest.mark.parametrize("signed,aw,bw", [(False, 1, 10), (False, 2, 10), (True, 19, 19), (True, 20, 20),
                                          (True, 24, 17), (False, 37, 37), (False, 38, 38)])
def test_inferred_product_takes_the_mult18_blocks_yosys_gives_it(tmp_path, signed, aw, bw):
    assert inferred_mult18(aw, bw) == _yosys_mult18(tmp_path, signed, aw, bw)


def _ik8():
    return biped_graph.graph(biped_arith.from_file(os.path.join(genhdr.ROOT, "specs", "biped", "ik8.json")))


def test_ik8_graph_at_ii1_counts_the_14_mult18_of_the_synthesized_pipeline():
    # results/synth/ik8_pipe.json: Yosys 0.23 + nextpnr placed the hand pipeline with 14
    # MULT18X18D (14 multipliers); the graph at II 1 has the same products
    with open(os.path.join(genhdr.ROOT, "results", "synth", "ik8_pipe.json")) as f:
        placed = json.load(f)["ecp5"]["mult18"]
    assert modulo.resources(_ik8(), 1)["mult18"] == placed == 14


def test_mult18_budget_picks_the_smallest_ii_whose_multipliers_fit():
    g = _ik8()
    by_ii = {ii: modulo.resources(g, ii)["mult18"] for ii in range(1, 8)}
    for cap in (14, 13, 7, 4, 2):  # 2: one smul and one umul, the fewest
        ii = modulo.budget_ii(g, {"max_mult18": cap})
        assert by_ii.get(ii, modulo.resources(g, ii)["mult18"]) <= cap
        assert all(by_ii[j] > cap for j in range(1, min(ii, 8)))


def test_units_budget_gives_the_resmii_of_those_units():
    c = cordic_spec.from_file(os.path.join(genhdr.ROOT, "specs", "cordic", "cv32.json"))
    g = cordic_graph.graph(c)
    count = {}
    for n in g.nodes:
        count[n.kind] = count.get(n.kind, 0) + 1
    for k in sorted(count):
        for u in (1, 2, 3):
            want = ceil(count[k] / u)
            assert modulo.budget_ii(g, {"units": {k: u}}) == want
            assert modulo.resources(g, want)["units"][k] <= u


def test_budget_naming_an_unknown_kind_or_beyond_reach_is_refused():
    g = _ik8()
    with pytest.raises(ValueError, match="no unit kind"):
        modulo.budget_ii(g, {"units": {"dsp": 1}})
    with pytest.raises(ValueError, match="not met even at the sequential II"):
        modulo.budget_ii(g, {"max_mult18": 0})


@pytest.mark.parametrize("bad", [[{"units": {}}], [{"max_mult18": -1}], [{"units": {"mul": 0}}],
                                 [{"max_lut": 10}], [{}], [{"max_mult18": True}], [2, 2],
                                 [{"max_mult18": 4}, {"max_mult18": 4}]])
def test_ii_list_refuses_malformed_budgets(bad):
    with pytest.raises(ValueError, match="key 'ii'"):
        emit.ii_list({"ii": bad})


def test_ii_list_takes_iis_seq_and_budgets():
    x = [1, "seq", {"units": {"smul": 2}}, {"max_mult18": 48, "units": {"umul": 1}}]
    assert emit.ii_list({"ii": x}) == tuple(x)


def _gen(tmp_path, *ii):
    return subprocess.run([sys.executable, "-m", "rtl_gen", "biped", os.path.join(genhdr.ROOT, "specs", "biped", "ik8.json"),
                           "--ii", *ii, "--out", str(tmp_path)], capture_output=True, text=True, cwd=genhdr.ROOT)


def test_rtl_gen_ii_option_builds_budget_points_in_place_of_the_spec_list(tmp_path):
    g = _ik8()
    want = sorted({7, modulo.budget_ii(g, {"max_mult18": 4}), modulo.budget_ii(g, {"units": {"smul": 1, "umul": 1}})})
    r = _gen(tmp_path, "mult18=4", "smul=1,umul=1", "7")
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "ik8" / "manifest.json") as f:
        v = json.load(f)["variants"]
    # the hand pipeline and folded core, and only the asked points (not the spec's 1, 2, 16, seq)
    assert {k for k in v if k.startswith("ii")} == {f"ii{n}" for n in want}
    assert all(v[f"ii{n}"]["ii"] == n for n in want)
    assert modulo.resources(g, want[0])["mult18"] <= 4


@pytest.mark.parametrize("point,msg", [("0", "expected an II"), ("smul=0", "at least 1"), ("mult18", "expected an II"),
                                       ("mult18=1", "not met even at the sequential II"),
                                       ("dsp=2", "no unit kind dsp")])
def test_rtl_gen_ii_option_refuses_bad_points_with_status_2(tmp_path, point, msg):
    r = _gen(tmp_path, point)
    assert r.returncode == 2 and msg in r.stderr, (r.returncode, r.stderr)
    assert not (tmp_path / "ik8" / "manifest.json").exists()


def _fp32_points(tmp_path, *ii):
    args = [sys.executable, "-m", "rtl_gen", "fp", os.path.join(genhdr.ROOT, "specs", "fp", "fp32.json"),
            "--out", str(tmp_path)] + (["--ii", *ii] if ii else [])
    r = subprocess.run(args, capture_output=True, text=True, cwd=genhdr.ROOT)
    assert r.returncode == 0, r.stderr
    d = tmp_path / "fp32"
    with open(d / "manifest.json") as f:
        v = json.load(f)["variants"]
    blocks = {k: len(re.findall(r"^\s*MULT18X18D #", (d / f"kh_fp_fp32_{k}_core.v").read_text(), re.M))
              for k in ("mul", "add", "sincos")}
    return {x["ii"]: sum(n * blocks[k] for k, n in x["operators"].items()) for k, x in v.items()
            if k.startswith("fk5_ii")}


def test_fp32_kernel_within_the_seeds_48_mult18_at_the_smallest_ii_that_fits(tmp_path):
    # specs/fp/fp32.json asks for {"max_mult18": 48}, seed 002's Table 4 budget: the blocks of
    # the unit cores the chosen point instantiates fit, those of the II below do not
    points = _fp32_points(tmp_path / "spec")
    budget_ii = min(points)
    assert points[budget_ii] <= 48
    below = _fp32_points(tmp_path / "below", str(budget_ii - 1))
    assert below[budget_ii - 1] > 48
