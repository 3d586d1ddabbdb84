// cordic_bounds.h - the written error bounds of the CORDIC modes (docs/cordic.md derives them).
//
// Notation: N iterations, G guard bits, AF angle fraction bits, ZF = AF + AG angle-path fraction
// bits, n_csd digits of the gain constant, r = |input vector| in input LSB. Output rounding error
// is 1/2 LSB for round-half-even and 1 LSB for truncation.
//
// Datapath rounding: every iteration floors X >> s and Y >> s, an error vector of length
// <= sqrt(2) internal LSB (2^-G input LSB). Later iterations magnify it by at most their gain
// (circular: prod sqrt(1 + 4^-s) < 1.65; hyperbolic: the matrix norm prod (1 + 2^-s) < 2.6),
// and the gain constant then scales it by K (circular 0.61, hyperbolic 1.21). Per iteration:
//   circular: sqrt(2) * 1.65 * 0.61 < 1.5 LSB * 2^-G on the magnitude, and the same over
//             |v_N| = 1.65 r 2^G on the angle: 1.5 * 2^-G / r radians;
//   binomial gain adds one more floored shift per component and iteration: 3 instead of 1.5;
//   hyperbolic: sqrt(2) * 2.6 * 1.21 < 4.5, halved at least once by the range extension.
// The gain constant: each CSD term floors once (1 internal LSB), the constant itself is rounded
// to IW - 1 fraction bits (1/2 internal LSB of |X| < 2^(IW-1)); with a multiplier, K is rounded
// to kmul_frac bits: 0.5 * 2^-kmul_frac * |X| = 0.83 r 2^-kmul_frac output LSB.
// Convergence: vectoring leaves an angle of at most atan(2^-(N-1)) (hyperbolic: 2^-s_last), which
// costs r (1 - cos) <= r 2^-(2N-1) on a circular magnitude, r 4^-s_last on the hyperbolic one, and
// atan(2^-(N-1)) on the angle; every table entry and pi constant is rounded by 2^-(ZF+1).
#pragma once

#include <cmath>

#include "kh_cordic.h"

namespace kh::bounds {

inline double rnd(const kh_cordic_cfg& c) { return c.rounding == KH_ROUND_RNE ? 0.5 : 1.0; }
inline double per_iter(const kh_cordic_cfg& c)
{
    if (c.mode == KH_CORDIC_HV) return 4.5;
    return c.gain == KH_GAIN_BINOMIAL ? 3.0 : 1.5;
}
inline double gain_err(const kh_cordic_cfg& c, double r)
{
    switch (c.gain) {
    case KH_GAIN_CSD:
    case KH_GAIN_BINOMIAL: return (c.n_csd + 0.5) * std::ldexp(1.0, -c.guard);
    case KH_GAIN_MULT: return std::ldexp(1.0, -c.guard) + 0.83 * r * std::ldexp(1.0, -c.kmul_frac);
    default: return 0.0;
    }
}

// cv: magnitude error bound in output LSB
inline double cv_mag(const kh_cordic_cfg& c, double r)
{
    const double g = c.gain == KH_GAIN_NONE ? 1.65 : 1.0;  // uncompensated output keeps the gain
    return rnd(c) + g * per_iter(c) * c.iters * std::ldexp(1.0, -c.guard) + gain_err(c, r) +
           g * r * std::ldexp(1.0, -(2 * c.iters - 1));
}

// cv: angle error bound in radians for an input of magnitude r >= 1
inline double cv_ang(const kh_cordic_cfg& c, double r)
{
    const double zulp = std::ldexp(1.0, -(c.angle_frac + c.angle_guard + 1));
    return rnd(c) * std::ldexp(1.0, -c.angle_frac) + (c.iters + 1) * zulp +
           std::atan(std::ldexp(1.0, -(c.iters - 1))) +
           per_iter(c) * c.iters * std::ldexp(1.0, -c.guard) / r;
}

// cr: error bound per output component in output LSB
inline double cr_xy(const kh_cordic_cfg& c, double r)
{
    const double zulp = std::ldexp(1.0, -(c.angle_frac + c.angle_guard + 1));
    const double g = c.gain == KH_GAIN_NONE ? 1.65 : 1.0;
    return rnd(c) + g * per_iter(c) * c.iters * std::ldexp(1.0, -c.guard) + gain_err(c, r) +
           g * r * (std::atan(std::ldexp(1.0, -(c.iters - 1))) + (c.iters + 1) * zulp);
}

// hv: error bound of sqrt(a^2 - b^2) in output LSB, r = a
inline double hv_r(const kh_cordic_cfg& c, double r)
{
    const unsigned s_last = c.shift[c.iters - 1];
    return rnd(c) + (per_iter(c) * c.iters + c.n_csd + 0.5) * std::ldexp(1.0, -(c.guard + 1)) +
           r * std::ldexp(1.0, -2 * (int)s_last);
}

}  // namespace kh::bounds
