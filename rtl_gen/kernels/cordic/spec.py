"""CORDIC core description: the one iteration schedule and every constant, shared by the C model
(through the generated header) and the generated Verilog.

Arithmetic contract (the C model in hls/primitives/kh_cordic.c and the RTL implement exactly this):

  internal words are signed, IW = W + G + 2 bits, with G guard bits below the input LSB;
  '>>' is an arithmetic shift (floor); all additions are exact in IW bits (the widths are chosen
  so that nothing can overflow, see docs/cordic.md).

  cv (circular vectoring)   in: x, y (W-bit signed)  out: mag (unsigned), ang (Q2.AF radians)
     pre:  x >= 0: (X, Y, Z) = (x, y, 0) << G;  x < 0, y >= 0: (y, -x, +pi/2);  else (-y, x, -pi/2)
     iter s: Y >= 0: X += Y>>s, Y -= X>>s, Z += atan(2^-s);  else the opposite signs
  cr (circular rotation)    in: x, y (W-bit), theta (Q2.AF)  out: x', y'
     pre:  Z = theta << AG; Z > pi/2: Z -= pi, (X, Y) = -(x, y);  Z < -pi/2: Z += pi, negate;
     iter s: Z >= 0: X -= Y>>s, Y += X>>s, Z -= atan(2^-s);  else the opposite signs
  hv (hyperbolic vectoring) in: a, b (W-bit signed)  out: r = sqrt(a^2 - b^2), ok = (a >= |b|)
     range extension: u = a + |b|, v = a - |b|, k = (clz(v) - clz(u)) >> 1, v' = v << 2k,
                      (X, Y) = (u + v', u - v') << G; then sqrt(X^2 - Y^2) = 2^(k+1) sqrt(a^2-b^2) 2^G
     iter s (schedule 1, 2, 3, 4, 4, 5, ..., 13, 13, ..., 40, 40, ...):
            Y >= 0: X -= Y>>s, Y -= X>>s;  else X += Y>>s, Y += X>>s
  binomial gain (seed 000): after each iteration s in BINOM, X -= X >> (2s+1) (circular) or
            X += X >> (2s+1) (hyperbolic), and the same for Y; the remaining gain is corrected by
            one constant (CSD) at the end.
  gain: none | binomial | csd | mult:
     csd: M = sum_j sign_j * (X >> shift_j) over the CSD digits of the gain constant
     mult: M = (X * KMUL) >> KMUL_FRAC, exact product
  output rounding: trunc (floor) or rne (round half to even), from G (+ k + 1 for hv) fraction bits.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from fractions import Fraction

from ... import abi, emit, exact

MODES = ("cv", "cr", "hv")
GAINS = ("none", "binomial", "csd", "mult")
ROUNDINGS = ("trunc", "rne")
MAX_ITERS = abi.limit("KH_CORDIC_MAX_ITERS")  # the C model's constant loop bound
MAX_CSD = abi.limit("KH_CORDIC_MAX_CSD")

_SPEC_KEYS = {
    "name": str, "mode": str, "width": int, "iterations": int, "guard": int,
    "angle_frac": int, "angle_guard": int, "gain": str, "rounding": str,
    "iters_per_stage": int, "ii": list, "doc": str,
}


class SpecError(ValueError):
    pass


def hyperbolic_schedule(n: int) -> list[int]:
    """Shift amounts 1, 2, 3, 4, 4, 5, ... with the indices 4, 13, 40, ... (k -> 3k+1) repeated."""
    out, s, rep = [], 1, 4
    while len(out) < n:
        out.append(s)
        if s == rep and len(out) < n:
            out.append(s)
            rep = 3 * rep + 1
        s += 1
    return out


@dataclass
class Cordic:
    spec: dict
    name: str
    mode: str
    W: int
    N: int
    G: int
    AF: int
    AG: int
    gain: str
    rounding: str
    ips: int
    shifts: list[int] = field(default_factory=list)
    atan: list[int] = field(default_factory=list)   # Z units (AF + AG fraction bits)
    binom: list[int] = field(default_factory=list)  # 1 where the binomial step follows iteration j
    csd: list[tuple[int, int]] = field(default_factory=list)  # (shift, sign), shift >= 0
    kmul: int = 0
    kmul_frac: int = 0
    ii: tuple = ()                                  # also built at these IIs (graph.py; emit.ii_list)

    # ---- derived widths -------------------------------------------------------------------
    @property
    def IW(self) -> int:
        return self.W + self.G + 2

    @property
    def ZF(self) -> int:
        return self.AF + self.AG

    @property
    def ZW(self) -> int:
        return self.ZF + 3  # |Z| < 4 rad everywhere (pre-rotated angles stay within +-2.9)

    @property
    def AW(self) -> int:
        return self.AF + 3  # Q2.AF: [-4, 4)

    @property
    def out_width(self) -> int:
        """cv: magnitude (unsigned); cr: each component (signed); hv: r (unsigned)."""
        grow = 1 if self.gain == "none" else 0  # uncompensated gain 1.647 (circular)
        if self.mode == "cv":
            return self.W + grow          # |(x, y)| <= 2^(W-1/2) < 2^W
        if self.mode == "cr":
            return self.W + 1 + grow      # each component <= 2^(W-1/2)
        # hv: r <= a < 2^(W-1); uncompensated hyperbolic gain 0.83 < 1 needs no growth
        return self.W - 1

    @property
    def pi_half_z(self) -> int:
        return exact.pi(self.ZF - 1)

    @property
    def pi_z(self) -> int:
        return exact.pi(self.ZF)

    def gain_constant(self) -> Fraction:
        """The square of the factor the output needs: K^2 (rational, exact)."""
        k2 = Fraction(1)
        for s in self.shifts:
            if self.mode == "hv":
                k2 /= Fraction((1 << (2 * s)) - 1, 1 << (2 * s))   # gain sqrt(1 - 4^-s)
            else:
                k2 /= Fraction((1 << (2 * s)) + 1, 1 << (2 * s))   # gain sqrt(1 + 4^-s)
        if self.gain == "binomial":
            for s, b in zip(self.shifts, self.binom):
                if b:
                    f = Fraction(1, 1 << (2 * s + 1))
                    f = 1 + f if self.mode == "hv" else 1 - f
                    k2 /= f * f
        return k2


def load_spec(path: str) -> dict:
    with open(path) as f:
        try:
            spec = json.load(f)
        except json.JSONDecodeError as e:
            raise SpecError(f"{path}: not valid JSON: {e}") from None
    return spec


def build(spec: dict) -> Cordic:
    for k, v in spec.items():
        if k not in _SPEC_KEYS:
            raise SpecError(f"unknown key '{k}'")
        if not isinstance(v, _SPEC_KEYS[k]) or isinstance(v, bool):
            raise SpecError(f"key '{k}' must be {_SPEC_KEYS[k].__name__}")
    for k in ("name", "mode", "width", "iterations", "guard"):
        if k not in spec:
            raise SpecError(f"missing key '{k}'")
    mode = spec["mode"]
    if mode not in MODES:
        raise SpecError(f"key 'mode': '{mode}' is not one of {', '.join(MODES)}")
    gain = spec.get("gain", "csd")
    if gain not in GAINS:
        raise SpecError(f"key 'gain': '{gain}' is not one of {', '.join(GAINS)}")
    rounding = spec.get("rounding", "rne")
    if rounding not in ROUNDINGS:
        raise SpecError(f"key 'rounding': '{rounding}' is not one of {', '.join(ROUNDINGS)}")
    c = Cordic(spec=spec, name=spec["name"], mode=mode, W=spec["width"], N=spec["iterations"],
               G=spec["guard"], AF=spec.get("angle_frac", spec["width"] - 3),
               AG=spec.get("angle_guard", 4), gain=gain, rounding=rounding,
               ips=spec.get("iters_per_stage", 1))
    if not c.name.isidentifier():
        raise SpecError("key 'name' must be an identifier")
    if not 4 <= c.W <= 40:
        raise SpecError("key 'width' must be in 4..40")
    if not 1 <= c.N <= MAX_ITERS:
        raise SpecError(f"key 'iterations' must be in 1..{MAX_ITERS}")
    if not 1 <= c.G <= 20 or c.IW > 62:
        raise SpecError("key 'guard' must be in 1..20 with width + guard + 2 <= 62")
    if not 2 <= c.AF <= 40 or not 0 <= c.AG <= 16 or c.ZW > 62:
        raise SpecError("keys 'angle_frac'/'angle_guard' out of range")
    if not 1 <= c.ips <= c.N:
        raise SpecError("key 'iters_per_stage' must be in 1..iterations")
    c.ii = emit.ii_list(spec, SpecError)

    c.shifts = hyperbolic_schedule(c.N) if mode == "hv" else list(range(c.N))
    if mode != "hv":
        c.atan = [exact.atan_pow2(s, c.ZF) for s in c.shifts]
    # binomial steps where the shifted term is not always zero; never at s = 0 (the factor 1/2
    # would only discard a bit; the final constant corrects that iteration's gain instead)
    c.binom = [1 if (gain == "binomial" and s >= 1 and 2 * s + 1 < c.IW - 1) else 0
               for s in c.shifts]
    if gain in ("binomial", "csd"):
        # gain constant to IW fraction bits, then its CSD digits with shift <= IW - 1
        # (a term X >> s with s >= IW is 0 for X >= 0; error of the dropped digits < 1 LSB of X)
        kf = c.IW - 1
        kint = exact.sqrt_fraction(c.gain_constant(), kf)
        c.csd = [(kf - pos, sgn) for pos, sgn in exact.csd(kint)]
        c.csd.sort()
        if any(sh < 0 for sh, _ in c.csd):
            raise SpecError("gain constant >= 2 cannot be written with right shifts")
        if len(c.csd) > MAX_CSD:
            raise SpecError("gain constant needs too many CSD digits")
    if gain == "mult":
        c.kmul_frac = c.W + 2
        c.kmul = exact.sqrt_fraction(c.gain_constant(), c.kmul_frac)
    return c


def from_file(path: str) -> Cordic:
    try:
        return build(load_spec(path))
    except SpecError as e:
        raise SpecError(f"{path}: {e}") from None
