"""The generator's output, made once per pytest run: every family of `make rtl` (the same command
lines as the Makefile's rtl target), plus the specs and robots of tests/gen/ that reach what the
shipped ones do not (the hyperbolic index 40, the hyperbolic binomial and multiplier gains,
constant rotations, a base, offsets). The tests read only what `python3 -m rtl_gen` writes.

KH_GEN_TEST_DIR=<dir>: read a tree generated before into <dir> (generating it there if it is
empty) instead of a fresh temporary one; for looking at the files, or perturbing one by hand to
see a test fail.
"""
from __future__ import annotations

import glob
import os
import subprocess
import sys
from dataclasses import dataclass

import pytest

import genhdr

ROOT = genhdr.ROOT
HERE = os.path.dirname(os.path.abspath(__file__))


def _specs(pattern: str) -> list[str]:
    out = sorted(glob.glob(os.path.join(ROOT, pattern)))
    assert out, f"no files match {pattern}"
    return out


CORDIC_SPECS = _specs("specs/cordic/*.json") + _specs("tests/gen/specs/cordic/*.json")
BIPED_SPECS = _specs("specs/biped/*.json")
DH_SPECS = _specs("specs/dh/*.json")
FP_SPECS = _specs("specs/fp/*.json")
ARM2_SPECS = _specs("specs/arm2/*.json")
ROBOTS = _specs("specs/robots/*.yaml") + _specs("tests/gen/robots/*.yaml")


@dataclass
class Gen:
    root: str

    def path(self, *parts: str) -> str:
        return os.path.join(self.root, *parts)


def _run(args: list[str]) -> None:
    cmd = [sys.executable, "-m", "rtl_gen"] + args
    r = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stdout}{r.stderr}")


def generate(out: str) -> None:
    _run(["cordic", *CORDIC_SPECS, "--out", os.path.join(out, "cordic")])
    _run(["biped", *BIPED_SPECS, "--out", os.path.join(out, "biped")])
    _run(["dh", "--arith", *DH_SPECS, "--robot", *ROBOTS, "--out", os.path.join(out, "dh")])
    _run(["fp", *FP_SPECS, "--out", os.path.join(out, "fp")])
    _run(["fpdh", "--fmt", *FP_SPECS, "--robot", *ROBOTS, "--out", os.path.join(out, "fpdh")])
    _run(["fpdh", "--rtl", "--fmt", os.path.join(ROOT, "specs/fp/fp32.json"), "--robot", ROBOTS[0],
          "--out", os.path.join(out, "fpdh_rtl")])
    _run(["arm2", *ARM2_SPECS, "--out", os.path.join(out, "arm2")])


@pytest.fixture(scope="session")
def gen(tmp_path_factory) -> Gen:
    genhdr.set_precision()
    keep = os.environ.get("KH_GEN_TEST_DIR")
    if keep:
        os.makedirs(keep, exist_ok=True)
        if not os.listdir(keep):
            generate(keep)
        return Gen(keep)
    out = str(tmp_path_factory.mktemp("gen"))
    generate(out)
    return Gen(out)


@pytest.fixture(autouse=True)
def _precision():
    # every test computes at genhdr.PREC bits, whatever another module did to mp.prec
    genhdr.set_precision()
    yield
