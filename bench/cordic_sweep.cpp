// The accuracy half of scripts/sweep_cordic.py's design-space sweep: every circular vectoring
// configuration rtl_gen wrote for the sweep (sweep_cfgs.h, generated beside the headers) against
// long double, one JSON line per configuration.
//   magnitude: largest |mag - |(x, y)|| in output LSB over uniform random inputs;
//   angle: largest |ang - atan2(y, x)| in radians over random inputs with |(x, y)| >= 2^(W - 2),
//   where the input's own rounding no longer limits the angle.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "kh_cordic.h"
#include "sweep_cfgs.h"

namespace {

using ld = long double;

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }

}  // namespace

int main(int argc, char** argv)
{
    const long n = argc > 1 ? std::atol(argv[1]) : 100000;
    for (const auto& p : kSweep) {
        const kh_cordic_cfg& c = *p.cfg;
        std::mt19937_64 g(2026);
        double mag = 0, ang = 0;
        long bad = 0, big = 0;
        const ld alsb = std::ldexp((ld)1, -c.angle_frac);
        const ld rmin = std::ldexp((ld)1, c.width - 2);
        for (long i = 0; i < n; i++) {
            const int64_t x = sext(g(), c.width), y = sext(g(), c.width);
            uint64_t m;
            int64_t a;
            if (kh_cordic_cv(&c, x, y, &m, &a) != 0) {
                bad++;
                continue;
            }
            const ld r = std::hypot((ld)x, (ld)y);
            mag = std::fmax(mag, (double)std::fabs((ld)m - r));
            if (r >= rmin) {
                big++;
                ang = std::fmax(ang, (double)std::fabs((ld)a * alsb - std::atan2((ld)y, (ld)x)));
            }
        }
        std::printf("{\"name\": \"%s\", \"width\": %u, \"iterations\": %u, \"inputs\": %ld, "
                    "\"angle_inputs\": %ld, \"status_errors\": %ld, \"max_mag_lsb\": %.6g, "
                    "\"max_angle_rad\": %.6g, \"angle_lsb_rad\": %.6g}\n",
                    p.name, c.width, c.iters, n, big, bad, mag, ang, (double)alsb);
    }
    return 0;
}
