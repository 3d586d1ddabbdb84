// test_cordic_accuracy.cpp - C model vs long double over >= 1e6 seeded random inputs plus sweeps
// and corners per configuration, against the written bounds of cordic_bounds.h; prints the max
// and mean error in LSB and in absolute units.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "cordic_bounds.h"
#include "kh_cordic_cr32.h"
#include "kh_cordic_cv16.h"
#include "kh_cordic_cv32.h"
#include "kh_cordic_cv32_binomial.h"
#include "kh_cordic_cv32_mult.h"
#include "kh_cordic_cv32_none.h"
#include "kh_cordic_hv32.h"
#include "kh_cordic_hv8.h"
#include "kh_cordic_cv8.h"

namespace {

using ld = long double;
constexpr uint64_t kRandom = 1000000;

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }
int64_t smax(unsigned w) { return ((int64_t)1 << (w - 1)) - 1; }
int64_t smin(unsigned w) { return -((int64_t)1 << (w - 1)); }

// Half uniform, half with a random number of significant bits (small vectors matter).
int64_t rand_word(std::mt19937_64& g, unsigned w)
{
    if (g() & 1) return sext(g(), w);
    return sext(g(), 1 + (unsigned)(g() % w));
}

// Gain the output still carries (1 when compensated).
ld raw_gain(const kh_cordic_cfg& c)
{
    if (c.gain != KH_GAIN_NONE) return 1;
    ld g = 1;
    for (unsigned j = 0; j < c.iters; j++) {
        ld t = std::ldexp((ld)1, -2 * (int)c.shift[j]);
        g *= std::sqrt(c.mode == KH_CORDIC_HV ? 1 - t : 1 + t);
    }
    return g;
}

struct Stat {
    std::string name, unit;
    double lsb;  // absolute size of one output LSB
    double max = 0, sum = 0, worst_ratio = 0;
    uint64_t n = 0, over = 0;
    std::string worst;
    void add(double err_lsb, double bound_lsb, const std::string& where)
    {
        err_lsb = std::fabs(err_lsb);
        if (err_lsb > max) {
            max = err_lsb;
            worst = where;
        }
        sum += err_lsb;
        n++;
        if (err_lsb > bound_lsb) over++;
        worst_ratio = std::max(worst_ratio, err_lsb / bound_lsb);
    }
    void print() const
    {
        std::printf("[accuracy] %-22s n=%-8llu max %.4f LSB (%.3e %s)  mean %.4f LSB  "
                    "max/bound %.3f\n",
                    name.c_str(), (unsigned long long)n, max, max * lsb, unit.c_str(),
                    n ? sum / n : 0.0, worst_ratio);
    }
};

std::string where2(int64_t a, int64_t b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; }

// ---------------------------------------------------------------------------------------------
// circular vectoring
// ---------------------------------------------------------------------------------------------
struct CvResult {
    Stat mag, ang;
    double ang_max_big = 0;  // max angle error in LSB over inputs with r >= 2^24 LSB
};

void cv_one(const kh_cordic_cfg& c, int64_t x, int64_t y, CvResult& R)
{
    uint64_t m;
    int64_t a;
    ASSERT_EQ(kh_cordic_cv(&c, x, y, &m, &a), 0u) << where2(x, y);
    const ld r = std::hypot((ld)x, (ld)y);
    const ld alsb = std::ldexp((ld)1, -c.angle_frac);
    R.mag.add((double)((ld)m - r * raw_gain(c)), kh::bounds::cv_mag(c, (double)r), where2(x, y));
    if (r >= 1) {
        const ld ref = std::atan2((ld)y, (ld)x);
        const double e = (double)(((ld)a * alsb - ref) / alsb);
        R.ang.add(e, kh::bounds::cv_ang(c, (double)r) / (double)alsb, where2(x, y));
        if (r >= std::ldexp(1.0, 24)) R.ang_max_big = std::max(R.ang_max_big, std::fabs(e));
    } else {
        EXPECT_EQ(a, 0) << "atan2(0, 0) is defined as 0 here";
    }
}

CvResult cv_run(const kh_cordic_cfg& c, const char* name)
{
    CvResult R;
    R.mag = {std::string(name) + " magnitude", "LSB", 1.0};
    R.ang = {std::string(name) + " angle", "rad", std::ldexp(1.0, -c.angle_frac)};
    std::mt19937_64 g(12345);
    for (uint64_t i = 0; i < kRandom; i++) cv_one(c, rand_word(g, c.width), rand_word(g, c.width), R);
    // sweeps: circles of radius 2^k around the origin, 4096 angles each
    for (int k = 0; k < (int)c.width - 1; k += 3)
        for (int t = 0; t < 4096; t++) {
            const ld rad = std::ldexp((ld)1, k) * 0.999L, th = 2 * M_PI * t / 4096.0L - M_PI;
            cv_one(c, (int64_t)std::llround(rad * std::cos(th)), (int64_t)std::llround(rad * std::sin(th)), R);
        }
    // corners: every pair of extreme and tiny values
    const unsigned w = c.width;
    const std::vector<int64_t> v = {0, 1, -1, 2, -2, smax(w), smin(w), smax(w) - 1, smin(w) + 1};
    for (int64_t x : v)
        for (int64_t y : v) cv_one(c, x, y, R);
    return R;
}

void cv_expect(const CvResult& R)
{
    R.mag.print();
    R.ang.print();
    EXPECT_EQ(R.mag.over, 0u) << "magnitude bound broken at " << R.mag.worst;
    EXPECT_EQ(R.ang.over, 0u) << "angle bound broken at " << R.ang.worst;
}

TEST(CordicAccuracyCv8, EveryInputWithinWrittenBound)
{
    const kh_cordic_cfg& c = KH_CORDIC_CV8;
    CvResult R;
    R.mag = {"cv8 magnitude (all)", "LSB", 1.0};
    R.ang = {"cv8 angle (all)", "rad", std::ldexp(1.0, -c.angle_frac)};
    for (int64_t x = smin(8); x <= smax(8); x++)
        for (int64_t y = smin(8); y <= smax(8); y++) cv_one(c, x, y, R);
    EXPECT_EQ(R.mag.n, 65536u);
    cv_expect(R);
}

TEST(CordicAccuracyCv16, MagnitudeAndAngleWithinWrittenBound) { cv_expect(cv_run(KH_CORDIC_CV16, "cv16")); }

TEST(CordicAccuracyCv32, AngleWithin4LsbAboveMagnitude2e24AndMagnitudeWithin2Lsb)
{
    CvResult R = cv_run(KH_CORDIC_CV32, "cv32");
    cv_expect(R);
    std::printf("[accuracy] cv32 angle max over r >= 2^24: %.4f LSB of 2^-29 rad\n", R.ang_max_big);
    EXPECT_LE(R.ang_max_big, 4.0);
    EXPECT_LE(R.mag.max, 2.0);
}

TEST(CordicAccuracyCv32Binomial, WithinWrittenBound) { cv_expect(cv_run(KH_CORDIC_CV32_BINOMIAL, "cv32_binomial")); }
TEST(CordicAccuracyCv32Mult, WithinWrittenBound) { cv_expect(cv_run(KH_CORDIC_CV32_MULT, "cv32_mult")); }
TEST(CordicAccuracyCv32None, WithinWrittenBoundOfTheScaledMagnitude) { cv_expect(cv_run(KH_CORDIC_CV32_NONE, "cv32_none")); }

// ---------------------------------------------------------------------------------------------
// circular rotation
// ---------------------------------------------------------------------------------------------
TEST(CordicAccuracyCr32, BothComponentsWithinWrittenBound)
{
    const kh_cordic_cfg& c = KH_CORDIC_CR32;
    Stat S{"cr32 x and y", "LSB", 1.0};
    const unsigned aw = c.angle_frac + 3;
    const ld alsb = std::ldexp((ld)1, -c.angle_frac);
    auto one = [&](int64_t x, int64_t y, int64_t t) {
        int64_t xo, yo;
        ASSERT_EQ(kh_cordic_cr(&c, x, y, t, &xo, &yo), 0u);
        const ld th = t * alsb, cs = std::cos(th), sn = std::sin(th), g = raw_gain(c);
        const ld rx = (x * cs - y * sn) * g, ry = (x * sn + y * cs) * g;
        const double b = kh::bounds::cr_xy(c, (double)std::hypot((ld)x, (ld)y));
        const std::string wh = where2(x, y) + " by " + std::to_string(t);
        S.add((double)(xo - rx), b, wh);
        S.add((double)(yo - ry), b, wh);
    };
    std::mt19937_64 g(777);
    for (uint64_t i = 0; i < kRandom; i++) one(rand_word(g, c.width), rand_word(g, c.width), sext(g(), aw));
    // sweep of the angle over its whole range for one full-scale vector
    for (int64_t t = smin(aw); t < smax(aw); t += (int64_t)1 << (aw - 14)) one(smax(c.width), smin(c.width) / 3, t);
    const std::vector<int64_t> v = {0, 1, -1, smax(c.width), smin(c.width)};
    const std::vector<int64_t> ts = {0, 1, -1, smax(aw), smin(aw), c.pi_half_z >> c.angle_guard,
                                     -(c.pi_half_z >> c.angle_guard), (c.pi_half_z >> c.angle_guard) + 1};
    for (int64_t x : v)
        for (int64_t y : v)
            for (int64_t t : ts) one(x, y, t);
    S.print();
    EXPECT_EQ(S.over, 0u) << "bound broken at " << S.worst;
}

// ---------------------------------------------------------------------------------------------
// hyperbolic vectoring: sqrt(a^2 - b^2) over the whole domain 0 <= |b| <= a
// ---------------------------------------------------------------------------------------------
ld exact_sqrt_diff(int64_t a, int64_t b)
{
    const unsigned __int128 d = (unsigned __int128)((__int128)a * a - (__int128)b * b);
    return std::sqrt((ld)d);
}

TEST(CordicAccuracyHv32, SqrtOfDifferenceWithin2LsbOverTheWholeDomain)
{
    const kh_cordic_cfg& c = KH_CORDIC_HV32;
    Stat S{"hv32 sqrt(a^2-b^2)", "LSB", 1.0};
    auto one = [&](int64_t a, int64_t b) {
        uint64_t r;
        ASSERT_EQ(kh_cordic_hv(&c, a, b, &r), 0u) << where2(a, b);
        S.add((double)((ld)r - exact_sqrt_diff(a, b) * raw_gain(c)), kh::bounds::hv_r(c, (double)a), where2(a, b));
    };
    std::mt19937_64 g(4242);
    const int64_t amax = smax(c.width);
    for (uint64_t i = 0; i < kRandom; i++) {
        int64_t a = std::llabs(rand_word(g, c.width));
        if (a > amax) a = amax;
        int64_t b;
        switch (g() % 4) {
        case 0: b = a == 0 ? 0 : (int64_t)(g() % (uint64_t)(a + 1)); break;            // uniform
        case 1: b = a - (int64_t)(g() % std::min<uint64_t>(1024, (uint64_t)a + 1)); break;  // |b| ~ a
        case 2: b = (int64_t)((ld)a * (0.8L + 0.2L * (ld)(g() >> 11) / (ld)(1ull << 53))); break;
        default: b = a == 0 ? 0 : (int64_t)(g() % ((uint64_t)a / 1024 + 1)); break;   // |b| << a
        }
        if (b > a) b = a;
        one(a, (g() & 1) ? -b : b);
    }
    // sweep of the ratio |b|/a from 0 to 1 for several a, and every b near a
    for (int k = 1; k < (int)c.width - 1; k += 2) {
        const int64_t a = smax(k + 1);
        for (int t = 0; t <= 1000; t++) one(a, (int64_t)((ld)a * t / 1000));
        for (int64_t d = 0; d < std::min<int64_t>(a, 64); d++) one(a, a - d);
    }
    for (int64_t a : {(int64_t)0, (int64_t)1, (int64_t)2, amax, amax - 1})
        for (int64_t b : {(int64_t)0, (int64_t)1, a, -a, a > 0 ? a - 1 : 0})
            if (std::llabs(b) <= a) one(a, b);
    S.print();
    EXPECT_EQ(S.over, 0u) << "bound broken at " << S.worst;
    EXPECT_LE(S.max, 2.0);
}

TEST(CordicAccuracyHv8, EveryInputWithinWrittenBoundAndEdomainOutside)
{
    const kh_cordic_cfg& c = KH_CORDIC_HV8;
    Stat S{"hv8 sqrt(a^2-b^2) (all)", "LSB", 1.0};
    for (int64_t a = smin(8); a <= smax(8); a++)
        for (int64_t b = smin(8); b <= smax(8); b++) {
            uint64_t r;
            const unsigned st = kh_cordic_hv(&c, a, b, &r);
            if (a < std::llabs(b)) {
                ASSERT_EQ(st, KH_CORDIC_EDOMAIN);
                ASSERT_EQ(r, 0u);
                continue;
            }
            ASSERT_EQ(st, 0u);
            S.add((double)((ld)r - exact_sqrt_diff(a, b)), kh::bounds::hv_r(c, (double)a), where2(a, b));
        }
    S.print();
    EXPECT_EQ(S.over, 0u) << "bound broken at " << S.worst;
}

TEST(CordicHv32, OutsideTheDomainGivesEdomainAndZero)
{
    uint64_t r = 123;
    EXPECT_EQ(kh_cordic_hv(&KH_CORDIC_HV32, 5, 6, &r), KH_CORDIC_EDOMAIN);
    EXPECT_EQ(r, 0u);
    EXPECT_EQ(kh_cordic_hv(&KH_CORDIC_HV32, -1, 0, &r), KH_CORDIC_EDOMAIN);
}

TEST(CordicInputs, OutsideTheWordGiveErangeNeverAWrappedResult)
{
    uint64_t m;
    int64_t a, xo, yo;
    const int64_t big = (int64_t)1 << 31;  // one past the 32-bit range
    EXPECT_EQ(kh_cordic_cv(&KH_CORDIC_CV32, big, 0, &m, &a), KH_CORDIC_ERANGE);
    EXPECT_EQ(kh_cordic_cv(&KH_CORDIC_CV32, 0, -big - 1, &m, &a), KH_CORDIC_ERANGE);
    EXPECT_EQ(kh_cordic_cr(&KH_CORDIC_CR32, 1, 1, big, &xo, &yo), KH_CORDIC_ERANGE);
    EXPECT_EQ(kh_cordic_hv(&KH_CORDIC_HV32, big, 0, &m), KH_CORDIC_ERANGE);
    EXPECT_EQ(kh_cordic_cv(&KH_CORDIC_CV16, 1 << 15, 0, &m, &a), KH_CORDIC_ERANGE);
}

}  // namespace
