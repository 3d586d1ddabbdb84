// kh_fp sin, cos and atan against MPFR set to the format: every result must be faithful, i.e.
// the exact value rounded down or rounded up to the format (within one unit in the last
// place); the share that is also the correctly rounded value is printed.
// sin/cos inputs: 1e6 random values over |x| < 2^10 (random exponent, random bits), a sweep of
// 2^16 evenly spaced values, the values nearest to every multiple of pi/2 below 2^10 with
// eight neighbours each (where the reduction cancels most), tiny and subnormal values, and the
// special classes. atan inputs: 1e6 random bit patterns, half over the whole format, half
// with |x| in [2^-10, 2^11), and 2^12
// neighbours of each boundary of its reductions (tan(pi/8), 1, tan(3 pi/8)).
// Under the sanitizers the random counts are 1e5 (KH_TEST_SCALE); the sweeps and the values
// next to the reductions' boundaries stay whole.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "kh_fp.h"
#include "kh_fp_trig.h"
#include "kh_ref_fp.hpp"

#ifndef KH_TEST_SCALE
#define KH_TEST_SCALE 1  // the sanitizer build divides the random counts (CMakeLists.txt)
#endif

namespace {

using kh::fpref::Mpfr;

kh_fp_fmt fmt(unsigned e, unsigned m, unsigned ftz = 0) { return kh_fp_fmt{(uint8_t)e, (uint8_t)m, (uint8_t)ftz}; }

std::string hex(uint64_t v)
{
    char b[24];
    std::snprintf(b, sizeof b, "0x%llx", (unsigned long long)v);
    return b;
}

std::vector<uint64_t> trig_inputs(kh_fp_fmt f, size_t n, uint64_t seed)
{
    const int bias = (1 << (f.e - 1)) - 1;
    const uint64_t sb = uint64_t(1) << (f.e + f.m), fm = (uint64_t(1) << f.m) - 1;
    const int top = std::min(bias + 9, (1 << f.e) - 2);  // biased exponent of the top binade below 2^10
    std::vector<uint64_t> v;
    std::mt19937_64 rng(seed);
    for (size_t i = 0; i < n; i++) {
        // exponents from the whole format below 2^10, weighted towards [2^-8, 2^10)
        const int lo = (rng() % 4 == 0) ? 0 : std::max(0, bias - 8);
        const uint64_t be = lo + rng() % (top - lo + 1);
        v.push_back((rng() & 1 ? sb : 0) | (be << f.m) | (rng() & fm));
    }
    Mpfr ref(f);
    for (int i = -(1 << 15); i < (1 << 15); i++) v.push_back(kh_fp_from_double(f, std::ldexp(i, -5)));
    for (int k = 1; k * M_PI / 2 < 1024.0; k++) {
        // the format values next to k pi/2: from double k pi/2 (within 2^-43 of it), then +-4
        const uint64_t c = kh_fp_from_double(f, k * M_PI / 2);
        for (int d = -4; d <= 4; d++) v.push_back(c + d), v.push_back((c + d) | sb);
    }
    for (uint64_t a : {uint64_t(0), uint64_t(1), uint64_t(2), fm, uint64_t(1) << f.m, (uint64_t)bias << f.m,
                       ((uint64_t)top << f.m) | fm, (uint64_t)(top + 1) << f.m,
                       ((uint64_t(1) << f.e) - 1) << f.m, (((uint64_t(1) << f.e) - 1) << f.m) | 1})
        v.push_back(a), v.push_back(a | sb);
    return v;
}

void check_faithful(kh_fp_fmt f, size_t n, uint64_t seed)
{
    Mpfr ref(f);
    const auto v = trig_inputs(f, n, seed);
    const uint64_t nan = kh_fp_nan(f);
    for (int which = 0; which < 2; which++) {
        const Mpfr::Fn g = which ? mpfr_cos : mpfr_sin;
        uint64_t bad = 0, exact = 0, total = 0;
        std::string first;
        for (uint64_t a : v) {
            const double xv = ref.value(a);
            const uint64_t got = which ? kh_fp_cos(f, a) : kh_fp_sin(f, a);
            if (std::isnan(xv) || std::isinf(xv) || std::fabs(xv) >= 1024.0) {
                if (got != nan && bad++ == 0) first = hex(a) + ": want NaN outside the domain, got " + hex(got);
                continue;
            }
            total++;
            const uint64_t rd = ref.fn(g, a, MPFR_RNDD), ru = ref.fn(g, a, MPFR_RNDU), rn = ref.fn(g, a, MPFR_RNDN);
            if (got == rn) exact++;
            if (got != rd && got != ru && bad++ == 0)
                first = hex(a) + ": got " + hex(got) + ", RD " + hex(rd) + ", RU " + hex(ru);
        }
        std::printf("[fp] (%u,%u) %s: %llu inputs, %.4f%% correctly rounded, %llu not faithful\n", f.e, f.m,
                    which ? "cos" : "sin", (unsigned long long)total, 100.0 * exact / total,
                    (unsigned long long)bad);
        EXPECT_EQ(bad, 0u) << "(" << int(f.e) << "," << int(f.m) << ") " << (which ? "cos" : "sin") << ": " << first;
    }
}

std::vector<uint64_t> atan_inputs(kh_fp_fmt f, size_t n, uint64_t seed)
{
    const uint64_t mk = (uint64_t(2) << (f.e + f.m)) - 1, sb = uint64_t(1) << (f.e + f.m);
    std::vector<uint64_t> v;
    std::mt19937_64 rng(seed);
    const int bias = (1 << (f.e - 1)) - 1, emax = (1 << f.e) - 1;
    for (size_t i = 0; i < n; i++) {
        uint64_t a = rng() & mk;
        if (i % 2) {  // half of them with |x| in [2^-10, 2^11), where all three forms are used
            const int lo = std::max(0, bias - 10), hi = std::min(emax - 1, bias + 10);
            const uint64_t be = lo + rng() % (hi - lo + 1);
            a = (a & ~(uint64_t(emax) << f.m)) | (be << f.m);
        }
        v.push_back(a);
    }
    for (double b : {std::sqrt(2.0) - 1, 1.0, std::sqrt(2.0) + 1}) {
        const uint64_t c = kh_fp_from_double(f, b);
        for (int d = -2048; d < 2048; d++)
            if ((int64_t)c + d >= 0) v.push_back((c + d) & mk), v.push_back(((c + d) & mk) ^ sb);
    }
    return v;
}

void check_atan_faithful(kh_fp_fmt f, size_t n, uint64_t seed)
{
    Mpfr ref(f);
    uint64_t bad = 0, exact = 0;
    std::string first;
    const auto v = atan_inputs(f, n, seed);
    for (uint64_t a : v) {
        const uint64_t got = kh_fp_atan(f, a);
        const uint64_t rd = ref.fn(mpfr_atan, a, MPFR_RNDD), ru = ref.fn(mpfr_atan, a, MPFR_RNDU),
                       rn = ref.fn(mpfr_atan, a, MPFR_RNDN);
        if (got == rn) exact++;
        if (got != rd && got != ru && bad++ == 0)
            first = hex(a) + ": got " + hex(got) + ", RD " + hex(rd) + ", RU " + hex(ru);
    }
    std::printf("[fp] (%u,%u) atan: %zu inputs, %.4f%% correctly rounded, %llu not faithful\n", f.e, f.m,
                v.size(), 100.0 * exact / v.size(), (unsigned long long)bad);
    EXPECT_EQ(bad, 0u) << "(" << int(f.e) << "," << int(f.m) << ") atan: " << first;
}

TEST(FpTrig, AtanFaithfulOverTheWholeRangeOfTheFourSeedFormats)
{
    check_atan_faithful(fmt(8, 23), 1000000 / KH_TEST_SCALE, 5);
    check_atan_faithful(fmt(11, 52), 1000000 / KH_TEST_SCALE, 6);
    check_atan_faithful(fmt(6, 17), 1000000 / KH_TEST_SCALE, 7);
    check_atan_faithful(fmt(11, 31), 1000000 / KH_TEST_SCALE, 8);
}

TEST(FpTrig, AtanFaithfulForCornerFormats)
{
    for (auto [e, m] : {std::pair{2u, 4u}, {3u, 10u}, {5u, 10u}, {4u, 52u}, {11u, 4u}})
        check_atan_faithful(fmt(e, m), 50000, 10 * e + m + 1);
}

TEST(FpTrig, AtanOfZerosInfinitiesAndNaN)
{
    const kh_fp_fmt f = fmt(8, 23);
    EXPECT_EQ(kh_fp_atan(f, 0x80000000u), 0x80000000u);
    EXPECT_EQ(kh_fp_atan(f, 0x7f800000u), 0x3fc90fdbu) << "pi/2 rounded to binary32";
    EXPECT_EQ(kh_fp_atan(f, 0xff800000u), 0xbfc90fdbu);
    EXPECT_EQ(kh_fp_atan(f, 0x7f800001u), kh_fp_nan(f));
    EXPECT_EQ(kh_fp_atan(f, 0x3f800000u), 0x3f490fdbu) << "atan 1 = pi/4";
}

TEST(FpTrig, SinCosFaithfulForBinary32)
{
    check_faithful(fmt(8, 23), 1000000 / KH_TEST_SCALE, 1);
}

TEST(FpTrig, SinCosFaithfulForBinary64)
{
    check_faithful(fmt(11, 52), 1000000 / KH_TEST_SCALE, 2);
}

TEST(FpTrig, SinCosFaithfulForTheSeedFormats6x17And11x31)
{
    check_faithful(fmt(6, 17), 1000000 / KH_TEST_SCALE, 3);
    check_faithful(fmt(11, 31), 1000000 / KH_TEST_SCALE, 4);
}

TEST(FpTrig, SinCosFaithfulForCornerFormats)
{
    for (auto [e, m] : {std::pair{2u, 4u}, {3u, 10u}, {5u, 10u}, {4u, 52u}, {11u, 4u}})
        check_faithful(fmt(e, m), 50000, 10 * e + m);
}

TEST(FpTrig, SinCosOfZerosAndSpecials)
{
    const kh_fp_fmt f = fmt(8, 23);
    EXPECT_EQ(kh_fp_sin(f, 0x00000000u), 0x00000000u);
    EXPECT_EQ(kh_fp_sin(f, 0x80000000u), 0x80000000u);
    EXPECT_EQ(kh_fp_cos(f, 0x80000000u), 0x3f800000u);
    EXPECT_EQ(kh_fp_sin(f, 0x7f800000u), kh_fp_nan(f));
    EXPECT_EQ(kh_fp_cos(f, 0xff800000u), kh_fp_nan(f));
    EXPECT_EQ(kh_fp_sin(f, 0x44800000u), kh_fp_nan(f)) << "1024 is outside the domain";
    EXPECT_EQ(kh_fp_sin(f, 0x00000001u), 0x00000001u) << "sin of the smallest subnormal";
    const kh_fp_fmt z = fmt(8, 23, 1);
    EXPECT_EQ(kh_fp_sin(z, 0x80000001u), 0x80000000u) << "flush-to-zero: a subnormal is a zero";
    EXPECT_EQ(kh_fp_cos(z, 0x00000001u), 0x3f800000u);
}

}  // namespace
