"""Biped leg inverse kinematics (seed 000, SPEC 1.1): kernel parameters and constants.

Arithmetic (hls/kernels/kh_biped_ik.c implements it; docs/biped.md derives it):
  per leg, from integers x, y, z (signed, in_width bits) and l1, l2 (unsigned, len_width bits):
    q = x^2 + z^2, c5 = q + l1^2 - l2^2, c6 = q - l1^2 - l2^2, A6 = 2 l1 l2        (exact)
    reachable  <=>  q > 0 and |c6| <= A6;  then D = (A6 - c6)(A6 + c6) >= 0         (exact)
    D is 16 * area^2 of the triangle (l1, l2, lR), so A5^2 - c5^2 = A6^2 - c6^2 = D:
    one radicand serves theta5 and theta6.
  Every CORDIC input vector is normalised by a power of two to a magnitude in
  [2^(norm_bits-1), 2^norm_bits) (angles do not change under scaling), so the angle error does not
  grow for short vectors: (s, c5) and (c6, s) with s = round(sqrt(D 4^e)) for each vector's own e.
    theta1 = angle(|y|, -z sgn y), theta2 = pi - theta1
    theta5 = angle(s5, c5) - angle(-z, x), theta6 = angle(c6, s6), theta7 = pi - theta5 - theta6
  angles are Q3.angle_frac radians (theta5 and theta7 can leave [-4, 4)).
"""
from __future__ import annotations

import json

from ..cordic import spec as cordic
from ... import emit, exact

_KEYS = {"name": str, "in_width": int, "len_width": int, "in_frac": int, "norm_bits": int,
         "angle_frac": int, "iterations": int, "guard": int, "angle_guard": int, "rounding": str,
         "ii": list, "doc": str}


class Biped:
    def __init__(self, spec: dict):
        for k, v in spec.items():
            if k not in _KEYS:
                raise cordic.SpecError(f"unknown key '{k}'")
            if not isinstance(v, _KEYS[k]) or isinstance(v, bool):
                raise cordic.SpecError(f"key '{k}' must be {_KEYS[k].__name__}")
        for k in ("name", "in_width", "len_width", "norm_bits", "angle_frac", "iterations", "guard"):
            if k not in spec:
                raise cordic.SpecError(f"missing key '{k}'")
        self.spec = spec
        self.name = spec["name"]
        self.WI, self.WL = spec["in_width"], spec["len_width"]
        self.in_frac = spec.get("in_frac", 0)
        self.Wn = spec["norm_bits"]
        self.AF = spec["angle_frac"]
        if not 2 <= self.WI <= 16 or not 1 <= self.WL <= 16:
            raise cordic.SpecError("in_width must be 2..16 and len_width 1..16 (exact products fit 70 bits)")
        if not 8 <= self.Wn <= 31:
            raise cordic.SpecError("norm_bits must be 8..31 (the normalised radicand fits 62 bits)")
        self.cv = cordic.build({
            # width norm_bits + 2: a normalised input (< 2^norm_bits, and a square root rounded
            # up to 2^norm_bits) always fits
            "name": f"{self.name}_cv", "mode": "cv", "width": self.Wn + 2,
            "iterations": spec["iterations"], "guard": spec["guard"], "angle_frac": self.AF,
            "angle_guard": spec.get("angle_guard", 4), "gain": "csd",
            "rounding": spec.get("rounding", "rne")})
        # the graph's vectorings (graph.py): the kernel reads their angles only, and the gain
        # scales the magnitude alone (the directions come from the signs of y), so they are
        # built without the gain's adders; the angles equal those of cv, bit for bit
        self.cv_angle = cordic.build({**self.cv.spec, "name": f"{self.name}_cva", "gain": "none"})
        self.pi_q = exact.pi(self.AF)          # pi in Q3.AF
        self.aw = self.AF + 4                  # Q3.AF output words
        self.seed_unit = 10 ** 7               # the seed's output unit: 1e-7 rad
        self.ii = emit.ii_list(spec, cordic.SpecError)   # also built at these IIs (graph.py)

    def header(self, banner: str, pipe_latency: int, fold_cycles: int) -> str:
        from ...hdl.c_abi import banner_comment
        from ..cordic.c_header import cfg_struct
        N = self.name.upper()
        L = banner_comment(banner)
        L += [f"#ifndef KH_BIPED_{N}_H", f"#define KH_BIPED_{N}_H", '#include "kh_biped_ik.h"', ""]
        L += cfg_struct(self.cv, f"KH_BIPED_{N}_CV")
        L += ["", f"static const kh_biped_cfg KH_BIPED_{N} = {{",
              f"    /* in_width */ {self.WI}, /* len_width */ {self.WL}, /* in_frac */ {self.in_frac},",
              f"    /* norm_bits */ {self.Wn}, /* angle_frac */ {self.AF},",
              f"    /* pi_q */ INT64_C({self.pi_q}), /* seed_unit */ INT64_C({self.seed_unit}),",
              f"    /* cv */ &KH_BIPED_{N}_CV", "};", "",
              "/* Measured in cosimulation against these numbers (tests/cosim). */",
              f"#define KH_BIPED_{N}_PIPE_LATENCY {pipe_latency}",
              f"#define KH_BIPED_{N}_FOLD_CYCLES {fold_cycles}", "", f"#endif /* KH_BIPED_{N}_H */"]
        return "\n".join(L) + "\n"


def from_file(path: str) -> Biped:
    try:
        with open(path) as f:
            return Biped(json.load(f))
    except (cordic.SpecError, json.JSONDecodeError) as e:
        raise cordic.SpecError(f"{path}: {e}") from None
