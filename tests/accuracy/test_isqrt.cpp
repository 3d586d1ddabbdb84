// test_isqrt.cpp - the integer square root is correctly rounded, and sqrt(a^2 - b^2) through it
// is within 1/2 LSB; measured next to the hyperbolic CORDIC on the same inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "kh_cordic_hv32.h"
#include "kh_isqrt.h"

namespace {

// (2r - 1)^2 <= 4n < (2r + 1)^2 <=> r = round(sqrt(n)) (no ties for integers)
bool rounded(uint64_t n, uint64_t r)
{
    const unsigned __int128 n4 = (unsigned __int128)n * 4, lo = (unsigned __int128)(2 * r - 1),
                            hi = (unsigned __int128)(2 * r + 1);
    return (r == 0 ? n4 < 1 : lo * lo <= n4) && n4 < hi * hi;
}

TEST(Isqrt, CorrectlyRoundedForEveryNBelow2To24)
{
    for (uint64_t n = 0; n < (1u << 24); n++) ASSERT_TRUE(rounded(n, kh_isqrt_u64_rn(n))) << n;
}

TEST(Isqrt, CorrectlyRoundedOnRandomAndEdge64BitValues)
{
    std::mt19937_64 g(3);
    for (int i = 0; i < 1000000; i++) {
        const uint64_t n = g() >> (g() % 64);
        ASSERT_TRUE(rounded(n, kh_isqrt_u64_rn(n))) << n;
    }
    for (uint64_t s : {1ull, 2ull, 3ull, 65535ull, 65536ull, 4294967295ull})
        for (uint64_t n : {s * s - 1, s * s, s * s + s, s * s + s + 1})
            ASSERT_TRUE(rounded(n, kh_isqrt_u64_rn(n))) << n;
    EXPECT_EQ(kh_isqrt_u64_rn(~0ull), 1ull << 32);
}

TEST(IsqrtDiffSq, HalfLsbWhereTheHyperbolicCordicGivesItsBound)
{
    std::mt19937_64 g(4242);
    double emax_i = 0, emax_c = 0;
    const int64_t amax = (1ll << 31) - 1;
    for (int i = 0; i < 1000000; i++) {
        const int64_t a = (int64_t)(g() % (uint64_t)amax) >> (g() % 31);
        const int64_t b = a == 0 ? 0 : (int64_t)(g() % (uint64_t)(a + 1));
        uint64_t ri, rc;
        ASSERT_EQ(kh_isqrt_diff_sq(a, -b, 32, &ri), 0u);
        ASSERT_EQ(kh_cordic_hv(&KH_CORDIC_HV32, a, -b, &rc), 0u);
        const long double ex = std::sqrt((long double)((unsigned __int128)((__int128)a * a - (__int128)b * b)));
        emax_i = std::max(emax_i, (double)std::fabs((long double)ri - ex));
        emax_c = std::max(emax_c, (double)std::fabs((long double)rc - ex));
    }
    std::printf("[accuracy] sqrt(a^2-b^2) 32-bit: integer sqrt max %.4f LSB, hyperbolic CORDIC max %.4f LSB\n",
                emax_i, emax_c);
    EXPECT_LE(emax_i, 0.5);
    uint64_t r;
    EXPECT_EQ(kh_isqrt_diff_sq(3, 4, 32, &r), KH_CORDIC_EDOMAIN);
    EXPECT_EQ(kh_isqrt_diff_sq(1ll << 31, 0, 32, &r), KH_CORDIC_ERANGE);
}

}  // namespace
