"""A format spec's dh_ii (rtl_gen/kernels/fp/units.py from_file, docs/fp.md): which robots'
floating-point DH chains rtl_gen fpdh builds in that format and at which IIs, and the rejection
of a malformed one. The shipped fp32p spec is read as a user's would be."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from rtl_gen.kernels.fp import units

import genhdr

ROOT = genhdr.ROOT
FP32P = os.path.join(ROOT, "specs", "fp", "fp32p.json")
BASE = {"name": "t", "e": 8, "m": 23}


def _spec(tmp_path, **more) -> str:
    p = tmp_path / "t.json"
    p.write_text(json.dumps({**BASE, **more}))
    return str(p)


@pytest.mark.parametrize("bad", [[], {}, {"puma560": []}, {"puma560": [1]}, {"puma560": [True]},
                                 {"puma560": 6}, {"puma560": [6.0]}, "puma560"])
def test_malformed_dh_ii_is_refused_naming_the_key(tmp_path, bad):
    with pytest.raises(units.SpecError, match="dh_ii"):
        units.from_file(_spec(tmp_path, dh_ii=bad))


def test_a_format_without_dh_ii_has_none():
    assert units.from_file(os.path.join(ROOT, "specs", "fp", "fp32.json")).dh_ii == ()


def _fpdh(out, *robots: str, ii=()) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", "rtl_gen", "fpdh", "--rtl", "--fmt", FP32P, "--robot", *robots,
           *(["--ii", *map(str, ii)] if ii else []), "--out", str(out)]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)


def test_dh_ii_builds_its_robots_only_at_their_iis_beside_the_pipeline(tmp_path):
    dh = json.load(open(FP32P))["dh_ii"]
    r = _fpdh(tmp_path, "puma560", "panda", "sanchez5", "ur5")
    assert r.returncode == 0, r.stderr
    built = json.load(open(tmp_path / "index.json"))
    assert sorted(built) == sorted(f"{rb}_fp32p" for rb in dh)
    for rb, iis in dh.items():
        m = json.load(open(tmp_path / f"{rb}_fp32p" / "manifest.json"))
        assert sorted(m["variants"]) == sorted(["pipe"] + [f"ii{n}" for n in iis])
        for n in iis:
            assert m["variants"][f"ii{n}"]["ii"] == n


def test_command_line_iis_add_to_the_spec_ones(tmp_path):
    r = _fpdh(tmp_path, "puma560", ii=[13])
    assert r.returncode == 0, r.stderr
    m = json.load(open(tmp_path / "puma560_fp32p" / "manifest.json"))
    assert sorted(m["variants"]) == sorted(["pipe", "ii13"] + [f"ii{n}" for n in json.load(open(FP32P))["dh_ii"]["puma560"]])


def test_no_named_robot_among_those_given_is_an_error_not_an_empty_tree(tmp_path):
    r = _fpdh(tmp_path, "sanchez5")
    assert r.returncode != 0
    assert "dh_ii" in r.stderr and "puma560" in r.stderr
    assert not os.path.exists(tmp_path / "index.json") or json.load(open(tmp_path / "index.json")) == {}
