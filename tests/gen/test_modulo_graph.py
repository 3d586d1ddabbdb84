"""The integer dataflow layer (rtl_gen/hdl/modulo.py) and the CORDIC graph on it
(rtl_gen/kernels/cordic/graph.py): units shared as the II allows, the phase counter only where
there is a phase, parameters constant where every operation agrees, bad graphs refused, and the
CORDIC graph at II 1 as long as the pipeline. Bit-exactness is the cosimulations' job
(tests/cosim/test_cordic_cosim.cpp, built for every ii<N> variant)."""
from __future__ import annotations

import glob
import json
import os
import re
import shutil
import subprocess
from math import ceil

import pytest

from rtl_gen.hdl.modulo import Graph, Kind, Node, Val, emit_core, resources
from rtl_gen.kernels.cordic import graph as cordic_graph
from rtl_gen.kernels.cordic import spec as cordic_spec
from rtl_gen.kernels.cordic import verilog as cordic_verilog

import genhdr


def _add_kind() -> Kind:
    def build(u):
        k = u.by_slot("k", 8, lambda p: f"8'd{p['k']}")
        u.reg(0, f"{u.arg(0)} + {u.arg(1)} + {k}")
    return Kind("add", 1, (False, False), (False,), build)


def chain(n: int, ks=None) -> Graph:
    """s_0 = a + b + k_0, s_i = s_{i-1} + b + k_i: n additions, each needing the one before."""
    ks = ks or [i % 3 for i in range(n)]
    nodes, prev = [], "a"
    for i in range(n):
        nodes.append(Node(f"n{i}", "add", (prev, "b"), (Val(f"s{i}", 8),), {"k": ks[i]}))
        prev = f"s{i}"
    return Graph([Val("a", 8), Val("b", 8)], nodes, [("y", prev)], {"add": _add_kind()})


@pytest.mark.parametrize("ii", [1, 2, 3, 7])
def test_chain_shares_ceil_ops_over_ii_units(ii):
    b = emit_core(chain(7), "m", "banner", ii)
    assert b.units == {"add": ceil(7 / ii)}
    assert b.latency == 7, "a chain of 7 one-cycle additions, each on the result before it"
    assert ("reg [" in b.text and " ph;" in b.text) == (ii > 1)
    assert ("assign o_take = 1'b1;" in b.text) == (ii == 1)


def test_ii_1_has_no_multiplexer():
    text = emit_core(chain(5), "m", "banner", 1).text
    assert "case (ph)" not in text and "? " not in text.split("always @(posedge clk)")[0]


def test_parameters_shared_by_every_operation_stay_constants():
    text = emit_core(chain(4, ks=[5, 5, 5, 5]), "m", "banner", 4).text
    assert "wire [7:0] k_addu0 = 8'd5;" in text
    text = emit_core(chain(4, ks=[1, 2, 1, 2]), "m", "banner", 4).text
    assert re.search(r"wire \[7:0\] k_addu0 = \(ph == 2'd\d \|\| ph == 2'd\d\) \? 8'd\d : 8'd\d;", text), \
        "two values in four phases: one two-way multiplexer"
    text = emit_core(chain(4, ks=[1, 2, 3, 4]), "m", "banner", 4).text
    assert "case (ph)" in text, "more than two values: a case on the phase"


def test_a_value_read_later_is_held():
    # b is read by every addition, up to cycle 6: a holding chain, one register per II cycles
    text = emit_core(chain(7), "m", "banner", 2).text
    assert re.search(r"reg \[7:0\] h_b_0, h_b_1, h_b_2;", text), "b read at cycles 0..6 at II 2"


def test_refuses_a_read_of_nothing():
    g = chain(2)
    g.nodes[1] = Node("n1", "add", ("nope", "b"), (Val("s1", 8),), {"k": 0})
    with pytest.raises(ValueError, match="reads 'nope'"):
        emit_core(g, "m", "banner", 1)


def test_refuses_a_value_made_twice():
    g = chain(2)
    g.nodes[1] = Node("n1", "add", ("s0", "b"), (Val("s0", 8),), {"k": 0})
    with pytest.raises(ValueError, match="made twice"):
        emit_core(g, "m", "banner", 1)


def test_refuses_an_ii_below_the_budget():
    with pytest.raises(ValueError, match="ResMII"):
        emit_core(chain(6), "m", "banner", 2, units={"add": 1})


def _specs():
    return sorted(glob.glob(os.path.join(genhdr.ROOT, "specs", "cordic", "*.json")))


@pytest.mark.parametrize("path", _specs(), ids=os.path.basename)
def test_cordic_graph_at_ii_1_is_as_long_as_the_pipeline(path):
    c = cordic_spec.from_file(path)
    if not cordic_graph.supported(c):
        pytest.skip(f"{c.name}: {c.mode} with gain {c.gain} is built by verilog.py only")
    _, pipe_latency = cordic_verilog.emit_pipelined(c, "banner", bare=True)
    b = emit_core(cordic_graph.graph(c), "m", "banner", 1)
    assert b.latency == pipe_latency
    assert b.units[f"it{c.ips}"] == c.N // c.ips


@pytest.mark.parametrize("path", _specs(), ids=os.path.basename)
def test_cordic_graph_shares_iterations_as_the_ii_allows(path):
    c = cordic_spec.from_file(path)
    if not cordic_graph.supported(c):
        pytest.skip(f"{c.name}: {c.mode} with gain {c.gain} is built by verilog.py only")
    g = cordic_graph.graph(c)
    n_it = sum(1 for n in g.nodes if n.kind.startswith("it"))
    for ii in sorted({2, 3, n_it}):
        b = emit_core(g, "m", "banner", ii)
        assert sum(v for k, v in b.units.items() if k.startswith("it")) >= ceil(n_it / ii)
        assert b.units["pre"] == b.units["round"] == 1


def test_cordic_spec_ii_must_be_distinct_positive_integers():
    base = {"name": "t", "mode": "cv", "width": 8, "iterations": 8, "guard": 4}
    for bad in ([0], [2, 2], ["2"], [True]):
        with pytest.raises(cordic_spec.SpecError, match="'ii'"):
            cordic_spec.build({**base, "ii": bad})
    assert cordic_spec.build({**base, "ii": [1, 8]}).ii == (1, 8)


def test_every_generated_cordic_ii_variant_takes_one_item_every_ii_cycles(gen):
    """The manifests of make rtl: an ii<N> variant says II N, and at II 1 the latency of pipe."""
    seen = 0
    for m in glob.glob(os.path.join(gen.root, "cordic", "*", "manifest.json")):
        with open(m) as f:
            d = json.load(f)
        for name, v in d["variants"].items():
            mo = re.fullmatch(r"ii(\d+)", name)
            if not mo:
                continue
            seen += 1
            assert v["ii"] == int(mo.group(1))
            if v["ii"] == 1:
                assert v["latency"] == d["variants"]["pipe"]["latency"], d["name"]
    assert seen, "the shipped specs list IIs (specs/cordic/*.json, key ii)"


def test_ii_lists_take_integers_and_seq_and_refuse_other_scalars():
    from rtl_gen import emit
    assert emit.ii_list({"ii": [1, "seq", 8]}) == (1, "seq", 8)
    assert emit.ii_list({}) == ()
    for bad in ([0], [2, 2], ["2"], [True], ["seq", "seq"], "seq", [1.5]):
        with pytest.raises(ValueError, match="'ii'"):
            emit.ii_list({"ii": bad})


def test_seq_is_one_unit_of_every_kind():
    from rtl_gen.hdl.modulo import sequential_ii
    g = chain(5)
    assert sequential_ii(g) == 5
    assert emit_core(g, "m", "banner", sequential_ii(g)).units == {"add": 1}


def _dh_cores():
    from rtl_gen import robot
    from rtl_gen.kernels.dh import arith as dh_arith
    spec = dh_arith.load_spec(os.path.join(genhdr.ROOT, "specs", "dh", "d12.json"))
    for path in sorted(glob.glob(os.path.join(genhdr.ROOT, "specs", "robots", "*.yaml"))):
        yield os.path.basename(path), dh_arith.build(spec, robot.load_any(path))


@pytest.mark.parametrize("name,core", list(_dh_cores()), ids=lambda x: x if isinstance(x, str) else "")
def test_dh_graph_gives_every_operation_a_unit_at_ii_1_and_shares_at_2(name, core):
    from rtl_gen.kernels.dh import graph as dh_graph
    from rtl_gen.kernels.dh.arith import OP_ROT_CONST, OP_ROT_JOINT
    g = dh_graph.graph(core, "t")
    count = {}
    for n in g.nodes:
        count[n.kind] = count.get(n.kind, 0) + 1
    assert emit_core(g, "m", "banner", 1).units == count
    # the joints' control-bit copies (sgc) keep a unit each at every II
    assert emit_core(g, "m", "banner", 2).units == {k: v if k == "sgc" else ceil(v / 2) for k, v in count.items()}
    assert emit_core(g, "m", "banner", 1).text.count("// sgcu") == count["sgc"] > 0
    # every joint rotation turns its live vectors through N iterations, one vit0 then vit
    n_rot = sum(1 for o in core.ops if o.kind in (OP_ROT_JOINT, OP_ROT_CONST))
    assert count["vit0"] * (core.N - 1) == count["vit"], "each turned pair: one first and N - 1 further iterations"
    assert count.get("zit", 0) == (core.N - 1) * sum(1 for j in core.joints if not j["prismatic"])
    assert n_rot >= 1


def _bind_kinds() -> dict:
    def add(u):
        k = u.by_slot("k", 8, lambda p: f"8'd{p['k']}")
        u.reg(0, f"{u.arg(0)} + {k}")

    def wait(u):
        u.reg(0, u.arg(0))
    return {"add": Kind("add", 1, (False,), (False,), add), "w": Kind("w", 1, (False,), (False,), wait)}


def test_binder_gives_a_unit_one_step_of_two_lagged_chains():
    """Chains A and B of six steps (step j adds j), B a cycle behind A; at II 2 the six adders
    can each run step j of both chains: one constant, and the operand from the unit of step
    j - 1 for both. Only step 0 multiplexes its operand (input a, or B's wait register)."""
    nodes, prev = [Node("w0", "w", ("b",), (Val("wb", 8),))], {"A": "a", "B": "wb"}
    for j in range(6):
        for c in "AB":
            nodes.append(Node(f"{c}{j}", "add", (prev[c],), (Val(f"{c}s{j}", 8),), {"k": j}))
            prev[c] = f"{c}s{j}"
    g = Graph([Val("a", 8), Val("b", 8)], nodes, [("ya", prev["A"]), ("yb", prev["B"])], _bind_kinds())
    b = emit_core(g, "m", "banner", 2)
    unit = b.schedule.unit
    assert all(unit[f"A{j}"] == unit[f"B{j}"] for j in range(6)), unit
    assert b.mux_bits == 8, "one 8-bit two-way multiplexer, step 0's operand"
    assert len(re.findall(r"wire \[7:0\] k_addu\d+ = 8'd\d;", b.text)) == 6


def test_binder_cuts_the_multiplexers_of_a_dh_d32_graph(monkeypatch):
    """sanchez5 at d32, II 2 and 3: the binder's multiplexer input bits against the lowest free
    unit's (operations without operand information). Measured 1,526 against 34,611 at II 2
    and 20,801 against 55,393 at II 3; asserted: at most a fifth and two fifths."""
    import dataclasses

    from rtl_gen import robot
    from rtl_gen.hdl import modulo as gm
    from rtl_gen.kernels.dh import arith as dh_arith
    from rtl_gen.kernels.dh import graph as dh_graph
    core = dh_arith.build(dh_arith.load_spec(os.path.join(genhdr.ROOT, "specs", "dh", "d32.json")),
                          robot.load_any(os.path.join(genhdr.ROOT, "specs", "robots", "sanchez5.yaml")))
    g = dh_graph.graph(core, "t")
    bound = {2: 0.2, 3: 0.4}
    bound_bits = {ii: emit_core(g, "m", "banner", ii).mux_bits for ii in bound}
    ops_of = gm.ops_of

    def blind(*a, **k):
        ops, vals, made = ops_of(*a, **k)
        return [dataclasses.replace(o, operands=(), params="") for o in ops], vals, made
    monkeypatch.setattr(gm, "ops_of", blind)
    for ii, f in bound.items():
        lowest = emit_core(g, "m", "banner", ii).mux_bits
        assert bound_bits[ii] <= f * lowest, (ii, bound_bits[ii], lowest)


def test_a_large_graph_gives_each_multiplexing_unit_a_phase_counter_of_its_own():
    """Past PHASE_COPY_UNITS units one counter's fan-out reached every multiplexer of the die
    (docs/dataflow.md); each unit that reads the phase then has its own copy, a module instance
    (kept apart through synthesis); a smaller graph keeps the one counter."""
    from rtl_gen.hdl import modulo as gm
    small = emit_core(chain(2 * gm.PHASE_COPY_UNITS), "m", "banner", 2)
    assert small.files == {} and "m_ph " not in small.text
    big = emit_core(chain(2 * gm.PHASE_COPY_UNITS + 2), "m", "banner", 2)
    assert list(big.files) == ["m_ph.v"] and "(* keep_hierarchy *)" in big.files["m_ph.v"]
    copies = re.findall(r"m_ph (ph_addu\d+)_i \(", big.text)
    muxing = {u for u in re.findall(r"case \((ph_addu\d+)\)|\((ph_addu\d+) == ", big.text) for u in u if u}
    assert copies and set(copies) == muxing, "a copy for each unit that reads the phase, and only those"
    assert not re.search(r"\(ph == 1'd\d\) \?", big.text.split("// the phase counter's copies")[0]), \
        "no unit multiplexes on the shared counter"


def test_phase_copies_run_free_and_one_counter_waits_while_idle():
    """The idle test (a NOR of every valid bit) reached every copy and set the clock of the
    sanchez5 d32 core at II 2 (docs/dataflow.md), so the copies count from reset with no idle
    input; one shared counter still waits at 0 while nothing is in flight."""
    from rtl_gen.hdl import modulo as gm
    big = emit_core(chain(2 * gm.PHASE_COPY_UNITS + 2), "m", "banner", 2)
    ph = big.files["m_ph.v"]
    assert "idle" not in ph and "ph <= ph == 1'd1 ? 1'd0 : ph + 1'd1;" in ph
    assert "idle" not in big.text and ".idle(" not in big.text
    small = emit_core(chain(2 * gm.PHASE_COPY_UNITS), "m", "banner", 2)
    assert "ph <= ph == 1'd1 ? 1'd0 : ph + 1'd1;" in big.text, "the copies' source runs free too"
    assert re.search(r"ph <= .+ == \d+'d0 \|\| ph == 1'd1 \? 1'd0 : ph \+ 1'd1;", small.text), \
        "the one counter returns to 0 when nothing is in flight"


def test_dh_control_bit_copies_are_made_one_latency_before_their_reader():
    """The joints' control-bit copies (sgc, a unit each) start as late as their readers allow,
    so the bit is held once at its source instead of in every copy's chain; a shared rotation
    (II > 1) reads its direction bit a cycle ahead (Kind.ahead), so there its copy is ready a
    cycle before the rotation starts."""
    from rtl_gen.kernels.dh import graph as dh_graph
    core = dict(_dh_cores())["sanchez5.yaml"]
    g = dh_graph.graph(core, "t")
    reads = {}
    for nd in g.nodes:
        for r in nd.reads:
            reads.setdefault(r, []).append(nd.name)
    node = {nd.name: nd for nd in g.nodes}
    for ii in (1, 2, 3):
        b = emit_core(g, "m", "banner", ii)
        s = b.schedule
        copies = [nd for nd in g.nodes if nd.kind == "sgc"]
        assert copies
        for nd in copies:
            readers = [r for o in nd.outs if o for r in reads.get(o.name, [])]
            assert readers, nd.name
            ahead = {r for r in readers if ii > 1 and g.kinds[node[r].kind].ahead}
            assert s.ready[nd.name] == min(s.start[r] - (r in ahead) for r in readers), (ii, nd.name)


def _ahead_graph() -> Graph:
    """x + y with a control bit c that selects add or subtract, c from a copy of the input; two
    such operations share one unit at II 2."""
    def addsub(u):
        u.reg(0, f"{u.arg(2)} ? {u.arg(0)} - {u.arg(1)} : {u.arg(0)} + {u.arg(1)}")

    def copy(u):
        u.reg(0, u.arg(0))
    kinds = {"as": Kind("as", 1, (False, False, False), (False,), addsub, ahead=(2,)),
             "cp": Kind("cp", 1, (False,), (False,), copy, shared=False)}
    nodes = [Node("c0", "cp", ("p",), (Val("k0", 1),)), Node("c1", "cp", ("q",), (Val("k1", 1),)),
             Node("n0", "as", ("a", "b", "k0"), (Val("s0", 8),)),
             Node("n1", "as", ("s0", "b", "k1"), (Val("s1", 8),))]
    return Graph([Val("a", 8), Val("b", 8), Val("p", 1), Val("q", 1)], nodes, [("y", "s1")], kinds)


def test_an_operand_read_ahead_is_registered_in_the_unit_from_the_phase_before():
    """Kind.ahead at II 2: the control operand is multiplexed on the phase one cycle before the
    operation's (wire e2_..), registered in the unit (a2_..), and its copy is ready a cycle
    before the operation starts; at II 1 the operand is a plain wire and nothing moves."""
    g = _ahead_graph()
    b1 = emit_core(g, "m", "banner", 1)
    assert "e2_" not in b1.text and "wire [0:0] a2_asu0 = " in b1.text
    b = emit_core(g, "m", "banner", 2)
    s = b.schedule
    assert b.units["as"] == 1
    for op, cp in (("n0", "c0"), ("n1", "c1")):
        assert s.ready[cp] == s.start[op] - 1, (op, s.start[op], s.ready[cp])
    p0, p1 = s.start["n0"] % 2, s.start["n1"] % 2
    assert p0 != p1
    # n0 runs in phase p0: its bit is chosen when the phase is p0 - 1
    m = re.search(r"wire \[0:0\] e2_asu0 = \(ph == 1'd(\d)\) \? (\w+) : (\w+);", b.text)
    assert m, b.text
    chosen = {int(m.group(1)): m.group(2), 1 - int(m.group(1)): m.group(3)}
    assert chosen[(p0 - 1) % 2] == "y0_cpu0" and chosen[(p1 - 1) % 2] == "y0_cpu1"
    assert re.search(r"reg \[0:0\] a2_asu0;", b.text) and "a2_asu0 <= e2_asu0;" in b.text


def test_unit_early_names_the_operand_of_the_cycle_before_only_when_read_ahead():
    """Unit.early(i): the multiplexed operand a cycle ahead (e<i>_..), for a kind to register a
    second copy of (the DH rotation's complemented direction bit); None at II 1, where nothing
    is read ahead, and for an operand the kind does not read ahead."""
    g = _ahead_graph()
    seen = {}
    build = g.kinds["as"].build

    def spy(u):
        seen[u.ii] = (u.early(2), u.early(0))
        build(u)
    g.kinds["as"].build = spy
    emit_core(g, "m", "banner", 1)
    emit_core(g, "m", "banner", 2)
    assert seen[1] == (None, None)
    assert seen[2] == ("e2_asu0", None)


def _copies_graph(kept: bool) -> Graph:
    """Two copies (kind cp, a unit each) of input p, each the select of its own adder."""
    def addsub(u):
        u.reg(0, f"{u.arg(2)} ? {u.arg(0)} - {u.arg(1)} : {u.arg(0)} + {u.arg(1)}")

    def copy(u):
        u.reg(0, u.arg(0))
    kinds = {"as": Kind("as", 1, (False, False, False), (False,), addsub),
             "cp": Kind("cp", 1, (False,), (False,), copy, shared=False, kept=kept)}
    nodes = [Node("c0", "cp", ("p",), (Val("k0", 1),)), Node("c1", "cp", ("p",), (Val("k1", 1),)),
             Node("n0", "as", ("a", "b", "k0"), (Val("s0", 8),)),
             Node("n1", "as", ("b", "a", "k1"), (Val("s1", 8),))]
    return Graph([Val("a", 8), Val("b", 8), Val("p", 1)], nodes, [("x", "s0"), ("y", "s1")], kinds)


@pytest.mark.skipif(shutil.which("yosys") is None, reason="yosys is not installed")
def test_kept_copies_of_one_value_stay_two_flip_flops_through_yosys(tmp_path):
    """Kind.kept: two copies of one input bit, each beside its own reader, are two flip-flops
    after Yosys's synth -flatten (opt_merge merges equal flip-flops); the same graph without
    kept comes out with one, so the check is known to see a merge."""
    ffs = {}
    for kept in (True, False):
        text = emit_core(_copies_graph(kept), "m", "banner", 1).text
        assert ("(* keep *)" in text) == kept
        src = tmp_path / f"m_{kept}.v"
        src.write_text(text)
        nets = tmp_path / f"n_{kept}.json"
        subprocess.run(["yosys", "-q", "-p", f"read_verilog {src}; synth -flatten -top m; write_json {nets}"],
                       check=True)
        net = json.loads(nets.read_text())["modules"]["m"]["netnames"]
        # a merged copy keeps its name as an alias of the other's bits
        ffs[kept] = len({tuple(net[n]["bits"]) for n in ("y0_cpu0", "y0_cpu1") if n in net})
    assert ffs == {True: 2, False: 1}, ffs


def test_an_operand_read_ahead_before_the_multiplexer_has_a_register_per_source():
    """Kind.ahead_before_mux at II 2: the two sources of the shared unit's operand each go into
    a register of the unit's own (t2_..) in the cycle before the operation, and the multiplexer
    picks among those registers on the operation's own phase; the sources are ready a cycle
    before the operations start, as with the register after the multiplexer."""
    g = _ahead_graph()
    g.kinds["as"].ahead_before_mux = True
    b = emit_core(g, "m", "banner", 2)
    s = b.schedule
    for op, cp in (("n0", "c0"), ("n1", "c1")):
        assert s.ready[cp] == s.start[op] - 1, (op, s.start[op], s.ready[cp])
    assert "e2_asu0" not in b.text
    loads = dict(re.findall(r"(t2_\d_asu0) <= (\w+);", b.text))
    assert sorted(loads.values()) == ["y0_cpu0", "y0_cpu1"], b.text
    m = re.search(r"wire \[0:0\] a2_asu0 = \(ph == 1'd(\d)\) \? (\w+) : (\w+);", b.text)
    assert m, b.text
    chosen = {int(m.group(1)): m.group(2), 1 - int(m.group(1)): m.group(3)}
    p0, p1 = s.start["n0"] % 2, s.start["n1"] % 2
    assert loads[chosen[p0]] == "y0_cpu0" and loads[chosen[p1]] == "y0_cpu1"


def test_hold_copies_give_a_holding_chain_a_phase_copy_per_hold_copy_stages_registers():
    """Graph.hold_copies with phase copies: input b, read by 40 additions in turn, is held in a
    chain of registers loaded once per II; the chain's loads are on phase copies of its own,
    one per HOLD_COPY_STAGES registers, so no unit's copy drives them; without hold_copies the
    chain is loaded on the main counter's copy (ph) and no such copy exists."""
    from rtl_gen.hdl import modulo as gm
    g = chain(40)
    g.phase_copies = True
    plain = emit_core(g, "m", "banner", 2).text
    assert "ph_h_" not in plain
    g.hold_copies = True
    text = emit_core(g, "m", "banner", 2).text
    K = len(re.findall(r"\bh_b_(\d+) <= ", text))
    assert K > 2 * gm.HOLD_COPY_STAGES, K
    copies = sorted(set(re.findall(r"\bph_h_b_\d+\b", text)))
    assert len(copies) == -(-K // gm.HOLD_COPY_STAGES), (K, copies)
    for c in copies:
        assert f"m_ph {c}_i (" in text, c
    # each register of the chain is loaded under exactly one of those copies
    blocks = re.findall(r"if \((ph_h_b_\d+) == 1'd\d\) begin\n((?:\s+h_b_\d+ <= \w+;\n)+)", text)
    loaded = [int(j) for _, body in blocks for j in re.findall(r"h_b_(\d+) <= ", body)]
    assert sorted(loaded) == list(range(K))
    assert all(len(re.findall(r"h_b_\d+ <= ", body)) <= gm.HOLD_COPY_STAGES for _, body in blocks)


def _z_copy_graph(c) -> Graph:
    inputs = [Val(n[2:], w, True) for n, w in cordic_verilog.Ports.inputs(c)]
    nodes, res = cordic_graph.subgraph(c, "", tuple(v.name for v in inputs), z_copy=True)
    outs = [n[2:] for n, _ in cordic_verilog.Ports.outputs(c)]
    return Graph(inputs, nodes, list(zip(outs, res)), cordic_graph.kinds(c, z_copy=True))


@pytest.mark.parametrize("name", ["cv8", "cv32"])
def test_z_copy_puts_each_angle_update_a_cycle_behind_on_a_kept_copy_of_its_direction(name):
    """subgraph z_copy at II 1: iteration j's x/y (it<j>) and its angle update (iz<j>) are
    nodes of their own; the angle update reads a copy (dz<j>, a unit each, in a kept block) of
    the x control that it<j> reads, made in it<j>'s cycle, so it starts one cycle later; the
    copies are one per iteration."""
    c = cordic_spec.from_file(os.path.join(genhdr.ROOT, "specs", "cordic", f"{name}.json"))
    g = _z_copy_graph(c)
    node = {nd.name: nd for nd in g.nodes}
    b = emit_core(g, "m", "banner", 1)
    s = b.schedule
    assert b.units["zcp"] == b.units["itz"] == b.units["itxy"] == c.N
    for j in range(c.N):
        it, dz, iz = node[f"it{j}"], node[f"dz{j}"], node[f"iz{j}"]
        assert dz.reads == (it.reads[2],) and iz.reads[1] == f"dz{j}", j
        assert s.start[dz.name] == s.start[it.name] and s.start[iz.name] == s.start[it.name] + 1, j
    assert "(* keep *)" in b.text
    # the angle lags by one cycle; the magnitude's gain tree is longer than that, so the
    # rounding waits no longer than in the plain graph
    assert b.latency == emit_core(cordic_graph.graph(c), "m", "banner", 1).latency


@pytest.mark.parametrize("name", ["cr32", "cv16"])
def test_z_copy_is_refused_where_the_angle_is_not_a_follower_of_one_iteration(name):
    """Rotation takes its direction from z, and two iterations per stage chain z inside one
    unit: neither has an angle update to split off."""
    c = cordic_spec.from_file(os.path.join(genhdr.ROOT, "specs", "cordic", f"{name}.json"))
    assert not cordic_graph.z_copy_supported(c)
    with pytest.raises(cordic_graph.SpecError):
        cordic_graph.subgraph(c, "", ("x", "y", "z")[:2 if c.mode == "cv" else 3], z_copy=True)


def test_biped_graph_copies_direction_bits_at_ii_1_only():
    """The biped's vectorings split their angle updates off at II 1, where every iteration is
    a unit of its own; shared (II > 1) and for budgets (ii None) the graph is the plain one."""
    from rtl_gen.kernels.biped import arith as biped_arith
    from rtl_gen.kernels.biped import graph as biped_graph
    b = biped_arith.from_file(os.path.join(genhdr.ROOT, "specs", "biped", "ik8.json"))
    count = lambda g: sum(nd.kind == "zcp" for nd in g.nodes)  # noqa: E731
    assert count(biped_graph.graph(b, 1)) == 8 * b.cv_angle.N
    assert count(biped_graph.graph(b, 2)) == count(biped_graph.graph(b)) == 0


@pytest.mark.parametrize("ii", [1, 2, 8])
def test_biped_ik8_products_are_one_block_each_with_the_product_in_its_own_register(ii):
    """ik8's products all fit one MULT18X18D (18 x 18 bits at most): for ECP5 each mul unit is
    one block instance whose output register holds the product (signed for the squares), so
    the instances are as many as the budget's count of blocks (resources), and the plain branch
    keeps one register per product loaded under en."""
    from rtl_gen.kernels.biped import arith as biped_arith
    from rtl_gen.kernels.biped import graph as biped_graph
    b = biped_arith.from_file(os.path.join(genhdr.ROOT, "specs", "biped", "ik8.json"))
    g = biped_graph.graph(b, ii)
    text = emit_core(g, "m", "banner", ii).text
    blocks = re.findall(r"MULT18X18D #\(.*?\) (p_(\w+mul)u\d+)_m \(", text, re.S)
    assert len(blocks) == resources(g, ii)["mult18"] > 0
    for inst, kind in blocks:
        sg = re.search(rf"\.SIGNEDA\((1'b[01])\), \.SIGNEDB\((1'b[01])\)[^;]*\b{inst}_mp\[0\]", text, re.S)
        assert sg and sg.group(1) == sg.group(2) == ("1'b1" if kind == "smul" else "1'b0"), inst
        assert re.search(rf"^\s+{inst} <= \w+ \* \w+;$", text, re.M), inst
