"""The manifests the generator writes: read back they are what was written (JSON and CMake), each
variant's ports are the ones its top module declares, and they are the item layout's
(rtl_gen/layout.py) under the core's own parameters, so that a family that passes the layout a
wrong width or names a parameter differently fails here."""
from __future__ import annotations

import glob
import json
import os
import re

import pytest

from rtl_gen import layout, manifest

_PORT = re.compile(r"^\s*(input|output)\s+wire\s+(?:signed\s+)?(?:\[(\d+):0\]\s+)?([sm]_\w+)\s*,?\s*$")
_HANDSHAKE = {"s_valid", "s_ready", "m_valid", "m_ready"}


def _manifests(gen) -> list[str]:
    out = sorted(glob.glob(gen.path("**", manifest.FILE), recursive=True))
    assert len(out) > 20, out
    return out


def _module_ports(path: str, module: str) -> list[tuple[str, str, int]]:
    """(direction, name, width) of the data ports in module's ANSI header, in order."""
    text = open(path).read()
    head = text[text.index(f"module {module} ("):]
    head = head[:head.index(");")]
    out = []
    for line in head.splitlines()[1:]:
        m = _PORT.match(line)
        if m and m.group(3) not in _HANDSHAKE:
            out.append(("in" if m.group(1) == "input" else "out", m.group(3), int(m.group(2) or 0) + 1))
    return out


def test_every_manifest_reads_back_as_written(gen):
    for mp in _manifests(gen):
        d = manifest.CoreDesc.read(mp)
        assert json.loads(d.to_json()) == json.load(open(mp)), mp
        with open(os.path.join(os.path.dirname(mp), manifest.CMAKE_FILE)) as f:
            assert d.to_cmake(os.path.dirname(mp)) == f.read(), mp


def test_every_variants_ports_are_its_top_modules(gen):
    n = 0
    for mp in _manifests(gen):
        d = manifest.CoreDesc.read(mp)
        for v, var in d.variants.items():
            src = os.path.join(os.path.dirname(mp), f"{var.module}.v")
            assert var.module + ".v" in var.sources, (mp, v)
            got = _module_ports(src, var.module)
            assert got == [(p.dir, p.name, p.width) for p in var.ports], (mp, v)
            n += 1
    assert n > 50, n


# the parameters of each layout, by the name the manifests' params give them
_PARAMS = {"cordic": lambda p: {"width": p["width"], "out_width": p["out_width"], "angle_frac": p["angle_frac"]},
           "biped": lambda p: p, "arm2": lambda p: p, "fp": lambda p: p,
           "dh": lambda p: p, "fpdh": lambda p: p}


def test_every_variants_ports_are_its_layouts_under_the_cores_parameters(gen):
    seen = set()
    for mp in _manifests(gen):
        d = manifest.CoreDesc.read(mp)
        for v, var in d.variants.items():
            assert var.layout in layout.BY_NAME, (mp, v, var.layout)
            lay = layout.layout(var.layout)
            p = _PARAMS[d.kind](d.params)
            ins, outs = lay.ports(p)
            assert [(x.name, x.width) for x in var.inputs()] == ins, (mp, v)
            assert [(x.name, x.width) for x in var.outputs()] == outs, (mp, v)
            assert {x.name: x.signed for x in var.ports} == lay.signed(p), (mp, v)
            seen.add(var.layout)
    assert seen == set(layout.BY_NAME), seen


@pytest.mark.parametrize("name", sorted(layout.BY_NAME))
def test_layout_c_indexes_follow_the_port_order(name):
    """The index macros of kh_layouts.h number the fields as the ports are ordered."""
    lay = layout.layout(name)
    text = "\n".join(lay.c_text())
    P = f"KH_{name.upper()}"
    p = {"width": 16, "out_width": 17, "angle_frac": 13, "in_width": 18, "len_width": 12, "n_joints": 6,
         "e": 8, "m": 23}
    for d, fields, ports in (("IN", lay.inputs, lay.ports(p)[0]), ("OUT", lay.outputs, lay.ports(p)[1])):
        names = [n[2:] for n, _ in ports]
        for f in fields:
            if f.count:
                m = re.search(rf"#define {P}_{d}_{f.name.upper()}\(j\) \((\d+)u \+ \(j\)\)", text)
                assert m and names[int(m.group(1))] == f"{f.name}0", (name, f.name)
            else:
                m = re.search(rf"#define {P}_{d}_{f.name.upper()} (\d+)u", text)
                assert m and names[int(m.group(1))] == f.name, (name, f.name)
