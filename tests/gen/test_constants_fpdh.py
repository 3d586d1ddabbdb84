"""The floating-point DH chains' constants (kh_fpdh_<robot>_<fmt>.h) against the robot files,
read here independently: every constant is the robot loader's double (float(text), degrees
times the double pi/180: docs/robot_files.md) rounded to nearest even in the format, a
constant rotation's cosine and sine are those of that double correctly rounded (rtl_gen/kernels/fpdh/program.py's
contract), and the program follows its per-link order:
    standard  T Rz(theta) Tz(d) Tx(a) Rx(alpha)      modified  T Rx(alpha) Tx(a) Rz(theta) Tz(d)
with quarter turns for angles within 1e-12 of a multiple of pi/2 and no operation for a zero
translation or a whole turn."""
from __future__ import annotations

import json
import math
import os

import mpmath
import pytest
import yaml
from mpmath import mpf

import genhdr as g
from conftest import FP_SPECS, ROBOTS

MAX_OPS = g.hls_define("KH_FP_DH_MAX_OPS")
SNAP = 1e-12  # rtl_gen/kernels/fpdh/program.py and docs/dh_fk.md: this close to a multiple of pi/2 is one
X, Z = 0, 2


def _names(paths, key):
    out = {}
    for p in paths:
        with open(p) as f:
            out[key(f)] = p
    return out


ROBOT_FILES = _names(ROBOTS, lambda f: yaml.load(f, Loader=yaml.BaseLoader)["name"])
FMT_FILES = _names(FP_SPECS, lambda f: json.load(f)["name"])
def _built(robot: str, fmt: str) -> bool:
    """Whether rtl_gen fpdh builds this robot's chain in this format: a format spec with dh_ii
    (docs/fp.md) is built for the robots it names only."""
    with open(FMT_FILES[fmt]) as f:
        dh = json.load(f).get("dh_ii")
    return dh is None or robot in dh


CHAINS = [(r, f) for r in sorted(ROBOT_FILES) for f in sorted(FMT_FILES) if _built(r, f)]
chains = pytest.mark.parametrize("robot,fmt", CHAINS, ids=[f"{r}_{f}" for r, f in CHAINS])


def fmt_spec(fmt: str) -> dict:
    with open(FMT_FILES[fmt]) as f:
        return json.load(f)


def chain(gen, robot: str, fmt: str) -> list:
    tag = f"{robot.replace('-', '_')}_{fmt}"
    text = g.read(gen.path("fpdh", tag, f"kh_fpdh_{tag}.h"))
    return g.macro_init(text, f"KH_FPDH_{tag.upper()}").as_list()


def expected(r: g.RobotText, e: int, m: int) -> dict:
    enc = lambda x: g.fp_encode(mpf(x), e, m, exact=True)   # a double: exact at PREC bits

    def trig(x: float):
        # cos and sin of the double x, correctly rounded (never a tie: transcendental values)
        return g.fp_encode(mpmath.cos(mpf(x)), e, m), g.fp_encode(mpmath.sin(mpf(x)), e, m)

    def rotation(axis: int, ang: float) -> list:
        k = round(ang / (math.pi / 2))
        if abs(ang - k * math.pi / 2) < SNAP:
            return [("KH_FP_DH_ROT_QUARTER", axis, 0, k % 4, 0, 0)] if k % 4 else []
        return [("KH_FP_DH_ROT_CONST", axis, 0, 0, *trig(ang))]

    ops = []
    for j in range(len(r.links)):
        l = r.link(j)
        off = r.angle_double(l["offset"]) if not l["prismatic"] else r.length_double(l["offset"])
        k = int(off != 0)
        rot_x = rotation(X, r.angle_double(l["alpha"]))
        a = r.length_double(l["a"])
        add_x = [("KH_FP_DH_ADD_CONST", X, 0, 0, enc(a), 0)] if a != 0 else []
        if l["prismatic"]:
            add_z = [("KH_FP_DH_ADD_JOINT", Z, j, k, enc(off), 0)]
            rot_z = rotation(Z, r.angle_double(l["theta"]))
        else:
            dd = r.length_double(l["d"])
            add_z = [("KH_FP_DH_ADD_CONST", Z, 0, 0, enc(dd), 0)] if dd != 0 else []
            rot_z = [("KH_FP_DH_ROT_JOINT", Z, j, k, enc(off), 0)]
        ops += (rot_x + add_x + rot_z + add_z) if r.modified else (rot_z + add_z + add_x + rot_x)

    def mat(which):  # R row-major, then p
        mm = r.matrix_double(which)
        return [enc(mm[i][j]) for i in range(3) for j in range(3)] + [enc(mm[i][3]) for i in range(3)]

    ident = [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]
    return {"ops": ops, "base": mat("base"), "tool": mat("tool"),
            "has_tool": int(r.matrix_double("tool") != ident)}


@chains
def test_parser_finds_every_entry(gen, robot, fmt):
    c = chain(gen, robot, fmt)
    r = g.RobotText(ROBOT_FILES[robot])
    s = fmt_spec(fmt)
    assert len(c) == 7
    fmt_t, n_joints, n_ops, has_tool, ops, base, tool = c
    assert fmt_t == [s["e"], s["m"], int(s.get("ftz", False))]
    assert n_joints == len(r.links)
    assert len(ops) == n_ops == len(expected(r, s["e"], s["m"])["ops"]) <= MAX_OPS
    assert all(len(o) == 6 for o in ops)
    assert len(base) == 12 and len(tool) == 12


@chains
def test_program_and_constants(gen, robot, fmt):
    _, _, _, has_tool, ops, base, tool = chain(gen, robot, fmt)
    s = fmt_spec(fmt)
    exp = expected(g.RobotText(ROBOT_FILES[robot]), s["e"], s["m"])
    assert [tuple(o) for o in ops] == exp["ops"]
    assert base == exp["base"]
    assert tool == exp["tool"]
    assert has_tool == exp["has_tool"]


def test_constant_rotations_are_covered(gen):
    # tests/gen/robots give the chain constant rotations (the shipped robots have none)
    n = 0
    for robot in ("genbot", "genbot_mod"):
        n += sum(1 for o in chain(gen, robot, "fp32")[4] if o[0] == "KH_FP_DH_ROT_CONST")
    assert n >= 5
