// test_fp_cosim.cpp - a generated floating-point operator (add, sub, mul, sin or cos of one
// format) == the C model (hls/primitives/kh_fp.h, kh_fp_trig.h), bit for bit. Built once per
// format spec and operator with KH_VTOP / KH_VTOP_H, KH_FMT_H (the generated kh_fp_<name>.h),
// KH_FMT (its _FMT initializer), KH_OP (0 add, 1 sub, 2 mul, 3 sin, 4 cos, 5 atan), KH_CYCLES (the
// top's latency) and KH_TEST_NAME.
//
// The model's operators are checked against the CPU's float and double and against MPFR in
// tests/fp/test_fp_ops.cpp and test_fp_trig.cpp; here the RTL only has to agree with the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include KH_FMT_H
#include KH_VTOP_H
#include "cosim_main.h"
#include "kh_fp.h"
#include "kh_fp_trig.h"

#define KH_UNARY (KH_OP >= 3)

namespace {

const kh_fp_fmt F = KH_FMT;
const unsigned N = 1u + F.e + F.m;
const uint64_t MASK = N == 64 ? ~0ull : (1ull << N) - 1;
const uint64_t EMAX = (1ull << F.e) - 1;

uint64_t pack(unsigned s, uint64_t e, uint64_t frac) { return ((uint64_t)s << (F.e + F.m)) | (e << F.m) | frac; }

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        uint64_t a = 0, b = 0;
    };
    struct Out {
        uint64_t y = 0;
        bool operator==(const Out& o) const { return y == o.y; }
    };
    static void drive(Top& t, const In& in)
    {
        t.s_a = (decltype(t.s_a))in.a;
#if !KH_UNARY
        t.s_b = (decltype(t.s_b))in.b;
#endif
    }
    static Out read(const Top& t) { return Out{(uint64_t)t.m_y & MASK}; }
    static Out model(const In& in)
    {
#if KH_OP == 0
        return Out{kh_fp_add(F, in.a, in.b)};
#elif KH_OP == 1
        return Out{kh_fp_sub(F, in.a, in.b)};
#elif KH_OP == 2
        return Out{kh_fp_mul(F, in.a, in.b)};
#elif KH_OP == 3
        return Out{kh_fp_sin(F, in.a)};
#elif KH_OP == 4
        return Out{kh_fp_cos(F, in.a)};
#else
        return Out{kh_fp_atan(F, in.a)};
#endif
    }
    static std::string show(const In& in)
    {
        std::ostringstream s;
        s << std::hex << "a 0x" << in.a << " b 0x" << in.b;
        return s.str();
    }
    static std::string show(const Out& o)
    {
        std::ostringstream s;
        s << std::hex << "0x" << o.y;
        return s.str();
    }
};

using H = kh::cosim::Harness<Adapter>;

#if !KH_UNARY
// Operand pairs from five generators, a fifth each: any bit pattern (every class); exponents
// within P + 4 of each other (alignment, sticky bits, cancellation, the carry of a rounding);
// products near the subnormal range and near overflow (mul) or both operands small (add);
// operands at the edges of the binades (fractions of all ones and all zeros).
std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    const int64_t P = F.m + 1, bias = (int64_t)EMAX / 2;
    auto frac = [&] { return g() & ((1ull << F.m) - 1); };
    auto sgn = [&] { return (unsigned)(g() & 1); };
    auto clampe = [&](int64_t e) { return (uint64_t)(e < 0 ? 0 : e > (int64_t)EMAX - 1 ? EMAX - 1 : e); };
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        switch (g() % 5) {
        case 0:
            in.a = g() & MASK, in.b = g() & MASK;
            break;
        case 1: {
            const int64_t ea = 1 + (int64_t)(g() % (EMAX - 1));
            const int64_t eb = ea + (int64_t)(g() % (2 * P + 9)) - (P + 4);
            in.a = pack(sgn(), clampe(ea), frac()), in.b = pack(sgn(), clampe(eb), frac());
            break;
        }
        case 2: {
#if KH_OP == 2
            // ea + eb - bias near the subnormal range: from -P - 4 to 4
            const int64_t ea = (int64_t)(g() % (EMAX - 1));
            const int64_t eb = bias - ea + (int64_t)(g() % (P + 9)) - (P + 4);
#else
            const int64_t ea = (int64_t)(g() % 4), eb = (int64_t)(g() % 4);
#endif
            in.a = pack(sgn(), clampe(ea), frac()), in.b = pack(sgn(), clampe(eb), frac());
            break;
        }
        case 3: {
#if KH_OP == 2
            const int64_t ea = 1 + (int64_t)(g() % (EMAX - 1));
            const int64_t eb = (int64_t)EMAX - 1 + bias - ea - (int64_t)(g() % 4);
#else
            const int64_t ea = (int64_t)EMAX - 1 - (int64_t)(g() % 3), eb = (int64_t)EMAX - 1 - (int64_t)(g() % 3);
#endif
            in.a = pack(sgn(), clampe(ea), frac()), in.b = pack(sgn(), clampe(eb), frac());
            break;
        }
        default: {
            const uint64_t ones = (1ull << F.m) - 1;
            const uint64_t fa = (g() & 1) ? ones - (g() % 4) : (g() % 4), fb = (g() & 1) ? ones - (g() % 4) : frac();
            const int64_t ea = 1 + (int64_t)(g() % (EMAX - 1));
            const int64_t eb = ea - (int64_t)(g() % (P + 3));
            in.a = pack(sgn(), clampe(ea), fa), in.b = pack(sgn(), clampe(eb), fb);
        }
        }
    }
    return v;
}

#endif

#if KH_OP == 3 || KH_OP == 4
// sin/cos arguments from four generators, a quarter each: any bit pattern (NaN, infinities,
// |x| beyond the domain); |x| below 2^10 with a random exponent of the whole format; the values
// next to multiples of pi/2 (where the reduction cancels most); |x| in [2^-8, 2^10).
std::vector<Adapter::In> unary_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    const int64_t bias = (int64_t)EMAX / 2, top = std::min<int64_t>(bias + 9, (int64_t)EMAX - 1);
    auto frac = [&] { return g() & ((1ull << F.m) - 1); };
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        const unsigned s = (unsigned)(g() & 1);
        switch (g() % 4) {
        case 0:
            in.a = g() & MASK;
            break;
        case 1:
            in.a = pack(s, g() % (uint64_t)(top + 1), frac());
            break;
        case 2: {
            const double k = (double)(1 + g() % 650);
            const uint64_t x = kh_fp_from_double(F, k * 1.5707963267948966);
            const uint64_t d = g() % 9;
            const uint64_t y = (x & (MASK >> 1)) + d >= 4 ? (x & (MASK >> 1)) + d - 4 : 0;
            in.a = std::min<uint64_t>(y, pack(0, (uint64_t)top, (1ull << F.m) - 1)) | ((uint64_t)s << (F.e + F.m));
            break;
        }
        default: {
            const int64_t lo = std::max<int64_t>(1, bias - 8);
            in.a = pack(s, (uint64_t)(lo + (int64_t)(g() % (uint64_t)(top - lo + 1))), frac());
        }
        }
    }
    return v;
}
#endif

// One value of every class, both signs: zero, the smallest and largest subnormals, the smallest
// normal, one, the largest normal, infinity, the canonical and other NaNs.
std::vector<uint64_t> specials()
{
    const uint64_t ones = (1ull << F.m) - 1;
    std::vector<uint64_t> v;
    for (unsigned s : {0u, 1u}) {
        for (uint64_t x : {pack(s, 0, 0), pack(s, 0, 1), pack(s, 0, ones), pack(s, 1, 0), pack(s, 1, ones),
                           pack(s, EMAX / 2, 0), pack(s, EMAX / 2, 1), pack(s, EMAX - 1, ones), pack(s, EMAX, 0),
                           pack(s, EMAX, 1ull << (F.m - 1)), pack(s, EMAX, 1), pack(s, EMAX, ones)})
            v.push_back(x);
    }
    return v;
}

#if KH_OP == 5
// atan arguments, a third each: any bit pattern; |x| in [2^-10, 2^11) (all three forms); the
// neighbours of the forms' boundaries tan(pi/8), 1 and tan(3 pi/8)
std::vector<Adapter::In> atan_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    const int64_t bias = (int64_t)EMAX / 2;
    const int64_t lo = std::max<int64_t>(1, bias - 10), hi = std::min<int64_t>((int64_t)EMAX - 1, bias + 10);
    const double edges[] = {0.41421356237309503, 1.0, 2.414213562373095};
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        const unsigned s = (unsigned)(g() & 1);
        switch (g() % 3) {
        case 0:
            in.a = g() & MASK;
            break;
        case 1:
            in.a = pack(s, (uint64_t)(lo + (int64_t)(g() % (uint64_t)(hi - lo + 1))), g() & ((1ull << F.m) - 1));
            break;
        default: {
            const uint64_t x = kh_fp_from_double(F, edges[g() % 3]);
            const uint64_t d = g() % 65;
            in.a = (x + d >= 32 ? x + d - 32 : 0) | ((uint64_t)s << (F.e + F.m));
        }
        }
    }
    return v;
}
#endif

std::vector<Adapter::In> inputs(uint64_t n, uint64_t seed)
{
#if KH_OP == 5
    return atan_inputs(n, seed);
#elif KH_UNARY
    return unary_inputs(n, seed);
#else
    return random_inputs(n, seed);
#endif
}

TEST(KH_TEST_NAME, BitExactOnRandomOperandsWithRandomGapsAndStalls)
{
    kh::cosim::Options o;
    o.seed = kh::cosim::seed_option();
    o.gap_prob = 0.3;
    o.stall_prob = 0.3;
    kh::cosim::expect_bit_exact<Adapter>(inputs(kh::cosim::vectors_option(), o.seed), o,
                                         "random operands, 30% gaps, 30% stalls");
}

TEST(KH_TEST_NAME, BitExactOnEveryPairOfSpecialClassesWithAndWithoutStalls)
{
    const auto sp = specials();
    std::vector<Adapter::In> ins;
    for (uint64_t a : sp)
        for (uint64_t b : sp) ins.push_back({a, b});  // unary operators: each value 24 times
    for (double p : {0.0, 0.5}) {
        kh::cosim::Options o;
        o.seed = 11;
        o.gap_prob = p;
        o.stall_prob = p;
        kh::cosim::expect_bit_exact<Adapter>(ins, o);
    }
}

TEST(KH_TEST_NAME, HoldsEveryResultThroughStallsLongerThanItsBuffer)
{
    // the sink stalls 4 * KH_CYCLES + 16 cycles at a time, longer than the output FIFO (fewer
    // than 2 * (latency + 1) entries): the core must hold the source off and lose nothing
    kh::cosim::expect_bit_exact_through_long_stalls<Adapter>(inputs(4000, 21), 4 * (uint64_t)KH_CYCLES + 16,
                                                             "random operands, sink stalls longer than the output buffer");
}

TEST(KH_TEST_NAME, LatencyAndThroughputMatchTheGenerator)
{
    H h;
    h.reset();
    kh::cosim::Options o;
    const uint64_t n = 2000;
    auto r = h.run(inputs(n, 5), o);
    ASSERT_EQ(r.mismatches, 0u) << r.first_mismatch;
    EXPECT_EQ(r.first_latency, (uint64_t)KH_CYCLES);
    EXPECT_EQ(r.cycles, n + KH_CYCLES) << "II = 1: n results in n + latency cycles";
    std::printf("[cosim] measured latency %llu cycles, %llu results in %llu cycles (II = 1)\n",
                (unsigned long long)r.first_latency, (unsigned long long)n, (unsigned long long)r.cycles);
}

TEST(KH_TEST_NAME, EveryResultOnceAndInOrderThroughResetsAndSeeds)
{
    // quiet: longer than the pipeline and its output FIFO, so a stale result would show
    kh::cosim::expect_every_result_once_in_order_through_resets<Adapter>(inputs(2000, 31), 4 * (uint64_t)KH_CYCLES + 16);
}

}  // namespace
