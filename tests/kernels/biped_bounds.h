// biped_bounds.h - the written error bound of the biped IK kernel per angle (docs/biped.md).
//
// Every CORDIC vectoring sees a vector normalised to a magnitude r >= 2^(norm_bits - 1), so its
// angle error is at most e_cv = cv_ang(r = 2^(norm_bits-1)) of cordic_bounds.h. The normalised
// inputs carry at most one LSB of error in a component (a rounded square root, or a truncation
// when the exponent is negative), which turns the vector by less than e_in = 2^-(norm_bits-2).
// theta2 = pi - theta1 and theta7 = pi - theta5 - theta6 add the rounding of pi, 2^-(AF+1);
// theta5 is a difference of two vectoring angles. The long-double reference adds e_ref = 1e-9:
// at the edge of the reach it takes the square root of a radicand that is rounding noise
// (|A^2 - c^2| <~ 2^-63 A^2, so sqrt <~ 3e-10 A, an angle of 3e-10 after dividing by A).
#pragma once

#include <cmath>

#include "../accuracy/cordic_bounds.h"
#include "kh_biped_ik.h"

namespace kh::bounds {

// index: 0 theta1, 1 theta2, 2 theta5, 3 theta6, 4 theta7
inline double biped(const kh_biped_cfg& c, int index)
{
    const double e_cv = cv_ang(*c.cv, std::ldexp(1.0, c.norm_bits - 1));
    const double e_in = std::ldexp(1.0, -(c.norm_bits - 2));
    const double e_pi = std::ldexp(1.0, -(c.angle_frac + 1));
    const double e_ref = 1e-9;
    switch (index) {
    case 0: return e_cv + e_ref;
    case 1: return e_cv + e_pi + e_ref;
    case 2: return 2 * e_cv + e_in + e_ref;
    case 3: return e_cv + e_in + e_ref;
    default: return 3 * e_cv + 2 * e_in + e_pi + e_ref;
    }
}

}  // namespace kh::bounds
