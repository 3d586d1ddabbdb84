"""The item layouts, defined once: for each kind of core, the fields of one input item and of one
result, in port order. The same definition gives the Verilog data ports (s_<field>, m_<field>),
the manifests' ports, and the C that hls/top (the HLS tops' and the model backend's items) and
host/driver (the driver's layouts) read: `python3 -m rtl_gen all` writes kh_layouts.h with, per
layout, the field counts, an index macro per field (KH_<LAYOUT>_IN_<FIELD>, a macro of j for a run
of fields) and kh_<layout>_layout(cfg, in_bits, out_bits), the widths from a configuration.

A field's width is a sum of configuration parameters plus a constant, so that the generator (the
parameters of a spec) and C (the fields of the kh_*_cfg the C model runs on) compute it alike.
A run of fields (count: a number or a parameter) is named <name>0, <name>1, ..., and only the
last entry of a list may have a count that is a parameter, so that every index is a constant."""
from __future__ import annotations

from dataclasses import dataclass, field

from .hdl.c_abi import banner_comment


@dataclass(frozen=True)
class Field:
    name: str
    width: tuple[str, ...] = ()  # configuration parameters summed ...
    plus: int = 0                # ... plus this constant
    signed: bool = True          # two's complement (else unsigned: lengths, flags, bit patterns)
    count: int | str = 0         # 0: one field; else a run of fields <name>0 .. (a number or parameter)
    doc: str = ""

    def bits(self, p: dict) -> int:
        return sum(p[x] for x in self.width) + self.plus

    def names(self, p: dict) -> list[str]:
        if not self.count:
            return [self.name]
        n = p[self.count] if isinstance(self.count, str) else self.count
        return [f"{self.name}{j}" for j in range(n)]


def F(name: str, *width: str, plus: int = 0, signed: bool = True, count: int | str = 0, doc: str = "") -> Field:
    return Field(name, tuple(width), plus, signed, count, doc)


@dataclass(frozen=True)
class Layout:
    name: str                    # KH_<NAME>_..., kh_<name>_layout
    cfg: str                     # the C configuration the widths come from
    inputs: list[Field]
    outputs: list[Field]
    c_param: dict = field(default_factory=dict)   # parameter -> C expression over c (default c->name)
    doc: str = ""

    def __post_init__(self):
        for fields in (self.inputs, self.outputs):
            assert all(not isinstance(f.count, str) for f in fields[:-1]), self.name

    def ports(self, p: dict) -> tuple[list[tuple[str, int]], list[tuple[str, int]]]:
        """(name, width) of the data ports of a core with parameters p."""
        return ([(f"s_{n}", f.bits(p)) for f in self.inputs for n in f.names(p)],
                [(f"m_{n}", f.bits(p)) for f in self.outputs for n in f.names(p)])

    def signed(self, p: dict) -> dict[str, bool]:
        """Port name -> whether it holds a two's complement value."""
        return {f"{d}_{n}": f.signed for d, fs in (("s", self.inputs), ("m", self.outputs))
                for f in fs for n in f.names(p)}

    def _c_width(self, f: Field) -> str:
        terms = [self.c_param.get(x, f"c->{x}") for x in f.width] + ([f"{f.plus}u"] if f.plus or not f.width else [])
        return " + ".join(terms)

    def _c_count(self, f: Field) -> str:
        return self.c_param.get(f.count, f"c->{f.count}") if isinstance(f.count, str) else f"{f.count}u"

    def c_text(self) -> list[str]:
        P = f"KH_{self.name.upper()}"
        L = [f"/* {self.name}: {self.doc} */"]
        body = []
        for d, fields in (("IN", self.inputs), ("OUT", self.outputs)):
            at, total = 0, None
            arr = "in_bits" if d == "IN" else "out_bits"
            for f in fields:
                what = ("signed" if f.signed else "unsigned") + (f"; {f.doc}" if f.doc else "")
                if f.count:
                    L.append(f"#define {P}_{d}_{f.name.upper()}(j) ({at}u + (j)) /* {what} */")
                    body.append(f"    for (i = 0; i < {self._c_count(f)}; i++) {arr}[{at}u + i] = (uint8_t)({self._c_width(f)});")
                    if isinstance(f.count, str):   # the last field
                        total = f"{at}u + {self._c_count(f)}"
                    else:
                        at += f.count
                else:
                    L.append(f"#define {P}_{d}_{f.name.upper()} {at}u /* {what} */")
                    body.append(f"    {arr}[{at}u] = (uint8_t)({self._c_width(f)});")
                    at += 1
            if total is None:
                total = f"{at}u"
                L.append(f"#define {P}_N_{d} {total}")
            body.append(f"    *n_{d.lower()} = (uint8_t)({total});")
        head = f"static inline void kh_{self.name}_layout("
        L += [f"{head}const {self.cfg} *c, uint8_t *in_bits, uint8_t *out_bits,",
              f"{' ' * len(head)}uint8_t *n_in, uint8_t *n_out)", "{"]
        if any(f.count for f in self.inputs + self.outputs):
            L.append("    unsigned i;")
        L += body + ["}"]
        return L


ANGLE = "the angle in Q3.angle_frac (rad)"
LAYOUTS = [
    Layout("cordic_cv", "kh_cordic_cfg",
           [F("x", "width"), F("y", "width")],
           [F("mag", "out_width", signed=False, doc="|(x, y)| times the gain the spec leaves in"),
            F("ang", "angle_frac", plus=3, doc="atan2(y, x) in Q3.angle_frac (rad)")],
           doc="CORDIC circular vectoring"),
    Layout("cordic_cr", "kh_cordic_cfg",
           [F("x", "width"), F("y", "width"), F("theta", "angle_frac", plus=3, doc=ANGLE)],
           [F("x", "out_width"), F("y", "out_width")], doc="CORDIC circular rotation"),
    Layout("cordic_hv", "kh_cordic_cfg",
           [F("a", "width"), F("b", "width")],
           [F("r", "out_width", signed=False, doc="sqrt(a^2 - b^2)"), F("ok", plus=1, signed=False, doc="a > |b|")],
           doc="CORDIC hyperbolic vectoring"),
    Layout("biped", "kh_biped_cfg",
           [F(f"{n}{leg}", w, signed=n in "xyz", doc=d) for leg in "rl"
            for n, w, d in (("x", "in_width", "foot x"), ("y", "in_width", "foot y"), ("z", "in_width", "foot z"),
                            ("l1", "len_width", "thigh length"), ("l2", "len_width", "calf length"))],
           [F(f"th{i}", "angle_frac", plus=4, doc=f"theta{i}, Q4.angle_frac (rad)") for i in range(1, 11)] +
           [F(f"flags_{leg}", plus=4, signed=False, doc="the leg's KH_IK_* flags but EINTERNAL (never expected)") for leg in "rl"],
           doc="both legs' ten angles; the right leg first"),
    Layout("dh", "kh_dh_cfg",
           [F("q", "in_width", count="n_joints", doc="joint j (angle_frac or len_frac fraction bits)")],
           [F("px", "out_width"), F("py", "out_width"), F("pz", "out_width"),
            F("r", "out_width", count=9, doc="R row-major"),
            F("oor", plus=1, signed=False, doc="a joint outside its limits (the pose is 0)"),
            F("oor_mask", "n_joints", signed=False, doc="bit j: joint j outside its limits")],
           doc="DH forward kinematics on CORDIC (every variant)"),
    Layout("arm2", "kh_arm2_cfg",
           [F("q1", "angle_frac", plus=3, doc=ANGLE), F("q2", "angle_frac", plus=3, doc=ANGLE)],
           [F("x", "out_width"), F("y", "out_width")], doc="a planar two-link arm's tool point"),
    Layout("fp2", "kh_fp_fmt", [F("a", "e", "m", plus=1, signed=False), F("b", "e", "m", plus=1, signed=False)],
           [F("y", "e", "m", plus=1, signed=False)], c_param={"e": "c->e", "m": "c->m"},
           doc="a floating-point operator of two operands (add, sub, mul); bit patterns"),
    Layout("fp1", "kh_fp_fmt", [F("a", "e", "m", plus=1, signed=False)],
           [F("y", "e", "m", plus=1, signed=False)], c_param={"e": "c->e", "m": "c->m"},
           doc="a floating-point operator of one operand (sin, cos, atan); bit patterns"),
]
_POSE = [F("p", "e", "m", plus=1, signed=False, count=3, doc="position"),
         F("r", "e", "m", plus=1, signed=False, count=9, doc="R row-major"),
         F("status", plus=1, signed=False, doc="an angle outside the sin/cos domain (the pose is NaN)")]
LAYOUTS += [
    Layout("fk5", "kh_fp_fk5_cfg", [F("q", "e", "m", plus=1, signed=False, count=5, doc="joint j")], _POSE,
           c_param={"e": "c->f.e", "m": "c->f.m"}, doc="seed 002's 5-DOF kernel; bit patterns"),
    Layout("fpdh", "kh_fp_dh_cfg", [F("q", "e", "m", plus=1, signed=False, count="n_joints", doc="joint j")], _POSE,
           c_param={"e": "c->f.e", "m": "c->f.m"}, doc="the floating-point DH chain; bit patterns"),
]
BY_NAME = {x.name: x for x in LAYOUTS}


def layout(name: str) -> Layout:
    return BY_NAME[name]


def header(banner: str) -> str:
    """kh_layouts.h: every layout's field indexes and widths for C."""
    L = banner_comment(banner)
    L += ["#ifndef KH_LAYOUTS_H", "#define KH_LAYOUTS_H", "",
          "/* Item layouts: the fields of one input item and one result in port order (s_<field>,",
          " * m_<field>); the widths from the C model's configuration. */", "",
          "#include <stdint.h>", "",
          '#include "kh_arm2.h"', '#include "kh_biped_ik.h"', '#include "kh_cordic.h"', '#include "kh_dh_fk.h"',
          '#include "kh_fp.h"', '#include "kh_fp_dh.h"', '#include "kh_fp_fk5.h"', ""]
    for x in LAYOUTS:
        L += x.c_text() + [""]
    L += ["#endif /* KH_LAYOUTS_H */", ""]
    return "\n".join(L)
