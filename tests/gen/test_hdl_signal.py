"""The hardware-construction layer's words (rtl_gen/hdl/signal.py) against Python integers.

The Verilog text each helper writes is evaluated by Yosys (`eval`, the same front end that
synthesizes the cores), so what is checked is what a tool reads, not our reading of it."""
from __future__ import annotations

import random
import re
import shutil
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from rtl_gen.hdl import signal as sig  # noqa: E402

YOSYS = shutil.which("yosys")
needs_yosys = pytest.mark.skipif(YOSYS is None, reason="yosys is not installed")


def to_signed(v: int, w: int) -> int:
    v &= (1 << w) - 1
    return v - (1 << w) if v >> (w - 1) else v


def yosys_eval(tmp_path: Path, ports: list[str], body: list[str], cases: list[dict], shows: list[str]) -> list[dict]:
    """Evaluate the combinational module (ports, body) for each case (input name -> value);
    returns the unsigned values of the shown outputs per case."""
    src = tmp_path / "t.v"
    src.write_text("module t(\n    " + ",\n    ".join(ports) + ");\n" + "\n".join(body) + "\nendmodule\n")
    show = " ".join(f"-show {s}" for s in shows)
    cmds = [f"read_verilog {src}", "proc"]
    for case in cases:
        sets = " ".join(f"-set {k} {v}" for k, v in case.items())
        cmds.append(f"eval {sets} {show} t")
    out = subprocess.run([YOSYS, "-p", "; ".join(cmds)], capture_output=True, text=True, check=True).stdout
    vals = re.findall(r"Eval result: \\(\w+) = (\d+)'([01xz]+)\.", out)
    assert len(vals) == len(cases) * len(shows), out[-2000:]
    res = []
    for k in range(len(cases)):
        chunk = vals[k * len(shows):(k + 1) * len(shows)]
        assert all(c in "01" for _, _, b in chunk for c in b), chunk
        res.append({name: int(b, 2) for name, _, b in chunk})
    return res


def test_clog2_is_the_bits_of_an_index():
    for n in range(0, 5000):
        # the least b >= 1 with 2^b >= n: the bits of a counter over 0 .. n - 1
        b = 1
        while (1 << b) < n:
            b += 1
        assert sig.clog2(n) == b, n


def test_signed_bits_is_the_least_twos_complement_width():
    for lo in range(-300, 301, 7):
        for hi in range(lo, 301, 11):
            w = sig.signed_bits(lo, hi)
            assert -(1 << (w - 1)) <= lo and hi < (1 << (w - 1))
            assert w == 1 or not (-(1 << (w - 2)) <= lo and hi < (1 << (w - 2)))


def test_rne_rounds_to_nearest_ties_to_even():
    rng = random.Random(1)
    for _ in range(20000):
        x = Fraction(rng.randrange(-10**6, 10**6), rng.choice([1, 2, 4, 8, 3, 7, 1 << 20]))
        fl = x.numerator // x.denominator
        rem = x - fl
        want = fl + 1 if rem > Fraction(1, 2) or (rem == Fraction(1, 2) and fl % 2) else fl
        assert sig.rne(x) == want, x
        frac = rng.randrange(-8, 9)
        assert sig.rne(x, frac) == sig.rne(x * Fraction(2) ** frac)
    # -2.5 -2 -1.5 -1 -0.5 0 0.5 1 1.5 2 2.5
    assert [sig.rne(Fraction(k, 2)) for k in range(-5, 6)] == [-2, -2, -2, -1, 0, 0, 0, 1, 2, 2, 2]
    assert sig.rne(0.1, 60) == round(Fraction(0.1) * 2 ** 60)  # a float is taken exactly


def test_lit_refuses_a_value_that_does_not_fit():
    for w in (2, 4, 8, 17):
        lo, hi = -(1 << (w - 1)), (1 << (w - 1)) - 1
        sig.lit(w, lo, signed=True)
        sig.lit(w, hi, signed=True)
        for bad in (lo - 1, hi + 1):
            with pytest.raises(ValueError):
                sig.lit(w, bad, signed=True)
    for w in (1, 4, 8, 17):
        sig.lit(w, 0)
        sig.lit(w, (1 << w) - 1)
        for bad in (-1, 1 << w):
            with pytest.raises(ValueError):
                sig.lit(w, bad)
    for v in (-1, 0):  # no signed 1-bit literal means -1 in an unsigned context too
        with pytest.raises(ValueError):
            sig.lit(1, v, signed=True)


@needs_yosys
def test_lit_means_its_value_in_signed_and_unsigned_contexts(tmp_path):
    rng = random.Random(2)
    CW = 40  # wider than every literal: the extension is what is tested
    items = []
    for w in (2, 3, 8, 13, 32):
        vals = {-(1 << (w - 1)), (1 << (w - 1)) - 1, 0, -1, 1} | {rng.randrange(-(1 << (w - 1)), 1 << (w - 1)) for _ in range(6)}
        items += [(w, v, True) for v in sorted(vals)]
        items += [(w, v, False) for v in sorted({0, 1, (1 << w) - 1, rng.randrange(1 << w)})]
    ports, body, shows = ["input wire [0:0] dummy"], [], []
    for k, (w, v, s) in enumerate(items):
        ports += [f"output wire [{CW - 1}:0] a{k}", f"output wire [{CW - 1}:0] u{k}"]
        body += [f"    assign a{k} = {sig.lit(w, v, signed=s)};",                  # self-determined, extended
                 f"    assign u{k} = {CW}'d0 + {sig.lit(w, v, signed=s)};"]        # an unsigned context
        shows += [f"a{k}", f"u{k}"]
    res = yosys_eval(tmp_path, ports, body, [{"dummy": 0}], shows)[0]
    for k, (w, v, s) in enumerate(items):
        assert res[f"a{k}"] == v % (1 << CW), (w, v, s, sig.lit(w, v, signed=s))
        assert res[f"u{k}"] == v % (1 << CW), (w, v, s, sig.lit(w, v, signed=s))


@needs_yosys
def test_sext_zext_place_extend_as_twos_complement(tmp_path):
    rng = random.Random(3)
    shapes = [(1, 4, 0), (5, 5, 0), (5, 9, 0), (7, 12, 3), (12, 30, 6), (3, 3, 0)]
    ports, body, shows = [], [], []
    for k, (frm, to, sh) in enumerate(shapes):
        ports += [f"input wire [{frm - 1}:0] i{k}", f"output wire [{to - 1}:0] s{k}",
                  f"output wire [{to - 1}:0] z{k}", f"output wire [{to + sh - 1}:0] p{k}"]
        body += [f"    assign s{k} = {sig.sext(f'i{k}', frm, to)};",
                 f"    assign z{k} = {sig.zext(f'i{k}', frm, to)};",
                 f"    assign p{k} = {sig.place(f'i{k}', frm, to + sh, sh)};"]
        shows += [f"s{k}", f"z{k}", f"p{k}"]
    cases = []
    for _ in range(40):
        cases.append({f"i{k}": rng.randrange(1 << frm) for k, (frm, _, _) in enumerate(shapes)})
    cases.append({f"i{k}": (1 << (frm - 1)) for k, (frm, _, _) in enumerate(shapes)})   # most negative
    cases.append({f"i{k}": (1 << frm) - 1 for k, (frm, _, _) in enumerate(shapes)})     # -1
    for case, res in zip(cases, yosys_eval(tmp_path, ports, body, cases, shows)):
        for k, (frm, to, sh) in enumerate(shapes):
            v = case[f"i{k}"]
            assert res[f"s{k}"] == to_signed(v, frm) % (1 << to)
            assert res[f"z{k}"] == v
            assert res[f"p{k}"] == (to_signed(v, frm) << sh) % (1 << (to + sh))


@needs_yosys
def test_sext_of_a_part_select_takes_the_selected_sign_bit(tmp_path):
    """Yosys refuses a bit-select of a part-select (`w[5:0][5]`), which Verilator takes; the
    sign comes from the name itself, at the select's top bit."""
    rng = random.Random(4)
    shapes = [(12, 7, 2, 11), (9, 5, 0, 9), (20, 13, 6, 30)]   # (input width, frm, lo, to)
    ports, body, shows = [], [], []
    for k, (w, frm, lo, to) in enumerate(shapes):
        expr = f"i{k}[{lo + frm - 1}:{lo}]"
        assert sig.sign_bit(expr, frm) == f"i{k}[{lo + frm - 1}]"
        ports += [f"input wire [{w - 1}:0] i{k}", f"output wire [{to - 1}:0] s{k}"]
        body.append(f"    assign s{k} = {sig.sext(expr, frm, to)};")
        shows.append(f"s{k}")
    cases = [{f"i{k}": rng.randrange(1 << w) for k, (w, _, _, _) in enumerate(shapes)} for _ in range(40)]
    for case, res in zip(cases, yosys_eval(tmp_path, ports, body, cases, shows)):
        for k, (w, frm, lo, to) in enumerate(shapes):
            field = (case[f"i{k}"] >> lo) & ((1 << frm) - 1)
            assert res[f"s{k}"] == to_signed(field, frm) % (1 << to)


@needs_yosys
@pytest.mark.parametrize("rounding", ["rne", "trunc"])
def test_round_shift_rounds_as_the_python_model(tmp_path, rounding):
    rng = random.Random(4)
    mw, ow, SW = 14, 10, 4
    shifts = [1, 2, 3, 5]
    ports = [f"input wire signed [{mw - 1}:0] m", f"input wire [{SW - 1}:0] sh"]
    body, shows = [], []
    for s in shifts:
        ports.append(f"output wire [{ow - 1}:0] c{s}")
        L: list[str] = []
        sig.round_shift(L, "m", mw, s, ow, f"c{s}_w", f"k{s}", rounding)
        body += L + [f"    assign c{s} = c{s}_w;"]
        shows.append(f"c{s}")
    ports.append(f"output wire [{ow - 1}:0] v")
    L = []
    sig.round_shift(L, "m", mw, "sh", ow, "v_w", "kv", rounding)
    body += L + ["    assign v = v_w;"]
    shows.append("v")
    ties = [(k << 3) | 4 for k in range(-8, 8)]                    # exact halves at shift 3
    vals = [rng.randrange(-(1 << (mw - 1)), 1 << (mw - 1)) for _ in range(150)] + ties + \
           [-(1 << (mw - 1)), (1 << (mw - 1)) - 1, -1, 0, 1]
    cases = [{"m": v % (1 << mw), "sh": rng.choice(shifts)} for v in vals]
    for case, res in zip(cases, yosys_eval(tmp_path, ports, body, cases, shows)):
        v = to_signed(case["m"], mw)

        def want(s):
            q = sig.rne(Fraction(v, 1 << s)) if rounding == "rne" else v >> s
            return q % (1 << ow)
        for s in shifts:
            assert res[f"c{s}"] == want(s), (v, s, rounding)
        assert res["v"] == want(case["sh"]), (v, case["sh"], rounding)
