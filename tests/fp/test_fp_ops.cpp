// kh_fp add/sub/mul and conversions, bit for bit: against the CPU's IEEE binary32 and binary64
// (SSE, round to nearest even, no flush-to-zero) and against MPFR set to the format for every
// other (E, M), with and without flush-to-zero. NaN results are compared as a class: kh_fp
// always gives the canonical NaN (kh_fp.h), the CPU propagates payloads.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "kh_fp.h"
#include "kh_ref_fp.hpp"

namespace {

using kh::fpref::Mpfr;

kh_fp_fmt fmt(unsigned e, unsigned m, unsigned ftz = 0) { return kh_fp_fmt{(uint8_t)e, (uint8_t)m, (uint8_t)ftz}; }

uint64_t mask(kh_fp_fmt f) { return (uint64_t(2) << (f.e + f.m)) - 1; }  // (the test's own)

bool is_nan(kh_fp_fmt f, uint64_t a)
{
    const uint64_t em = (uint64_t(1) << f.e) - 1;
    return ((a >> f.m) & em) == em && (a & ((uint64_t(1) << f.m) - 1));
}

std::string hex(uint64_t v)
{
    char b[24];
    std::snprintf(b, sizeof b, "0x%llx", (unsigned long long)v);
    return b;
}

// Every special class and boundary of a format, both signs.
std::vector<uint64_t> specials(kh_fp_fmt f)
{
    const uint64_t one_frac = (uint64_t(1) << f.m) - 1, emax = (uint64_t(1) << f.e) - 1;
    const uint64_t bias = (uint64_t(1) << (f.e - 1)) - 1;
    std::vector<uint64_t> mags = {
        0, 1, 2, 3, one_frac, one_frac - 1, uint64_t(1) << (f.m - 1),  // zero, subnormals
        uint64_t(1) << f.m, (uint64_t(1) << f.m) + 1,                   // smallest normals
        bias << f.m, (bias << f.m) + 1, ((bias + 1) << f.m), ((bias - 1) << f.m) | one_frac,  // 1, 2, below 1
        ((emax - 1) << f.m) | one_frac, ((emax - 1) << f.m) | (one_frac - 1), (emax - 1) << f.m,  // largest
        emax << f.m, (emax << f.m) | 1, (emax << f.m) | (uint64_t(1) << (f.m - 1)), (emax << f.m) | one_frac};
    std::vector<uint64_t> v;
    const uint64_t s = uint64_t(1) << (f.e + f.m);
    for (uint64_t a : mags) v.push_back(a), v.push_back(a | s);
    return v;
}

// Random operands: uniform bit patterns, and pairs with nearby exponents (cancellation, ties).
struct Gen {
    explicit Gen(kh_fp_fmt f, uint64_t seed) : f(f), rng(seed) {}
    kh_fp_fmt f;
    std::mt19937_64 rng;
    uint64_t any() { return rng() & mask(f); }
    std::pair<uint64_t, uint64_t> pair()
    {
        const unsigned kind = rng() % 4;
        uint64_t a = any(), b = any();
        if (kind == 1) {  // same exponent, random sign: massive cancellation
            const uint64_t em = ((uint64_t(1) << f.e) - 1) << f.m;
            b = (b & ~em) | (a & em);
        } else if (kind == 2) {  // b's exponent within a few binades of a's
            const uint64_t em = (uint64_t(1) << f.e) - 1;
            const int64_t ea = (int64_t)((a >> f.m) & em);
            int64_t eb = ea + (int64_t)(rng() % (f.m + 6)) - (int64_t)(f.m + 6) / 2;
            if (eb < 0) eb = 0;
            if (eb > (int64_t)em) eb = (int64_t)em;
            b = (b & ~(em << f.m)) | ((uint64_t)eb << f.m);
        } else if (kind == 3) {  // short significands: exact sums and products, ties
            const unsigned keep = rng() % 4;
            const uint64_t lo = (uint64_t(1) << (f.m - keep)) - 1;
            a &= ~lo;
            b &= ~lo;
        }
        return {a, b};
    }
};

// The bits of a value as another type of the same size (std::bit_cast is C++20).
template <class To, class From>
To bits(From v)
{
    static_assert(sizeof(To) == sizeof(From), "same size");
    To t;
    std::memcpy(&t, &v, sizeof t);
    return t;
}
float f32(uint32_t u) { return bits<float>(u); }
uint32_t u32(float x) { return bits<uint32_t>(x); }
double f64(uint64_t u) { return bits<double>(u); }
uint64_t u64(double x) { return bits<uint64_t>(x); }

// One operator against a reference on a list of operand pairs; counts and reports mismatches.
template <class Ref>
void check_pairs(const char* what, kh_fp_fmt f, const std::vector<std::pair<uint64_t, uint64_t>>& v,
                 uint64_t (*ours)(kh_fp_fmt, uint64_t, uint64_t), Ref ref)
{
    uint64_t bad = 0;
    std::string first;
    for (auto [a, b] : v) {
        const uint64_t want = ref(a, b), got = ours(f, a, b);
        const bool ok = is_nan(f, want) ? (got == kh_fp_nan(f)) : (got == want);
        if (!ok && bad++ == 0)
            first = hex(a) + " " + what + " " + hex(b) + ": got " + hex(got) + ", want " + hex(want);
    }
    EXPECT_EQ(bad, 0u) << "(" << int(f.e) << "," << int(f.m) << (f.ftz ? ",ftz" : "") << ") " << what
                       << " over " << v.size() << " pairs; first: " << first;
}

std::vector<std::pair<uint64_t, uint64_t>> operand_pairs(kh_fp_fmt f, size_t n, uint64_t seed)
{
    std::vector<std::pair<uint64_t, uint64_t>> v;
    const auto sp = specials(f);
    for (uint64_t a : sp)
        for (uint64_t b : sp) v.emplace_back(a, b);
    Gen g(f, seed);
    for (size_t i = 0; i < n; i++) v.push_back(g.pair());
    return v;
}

TEST(FpOps, Binary32AddSubMulEqualTheCpuBitForBit)
{
    const kh_fp_fmt f = fmt(8, 23);
    const auto v = operand_pairs(f, 1000000, 1);
    check_pairs("+", f, v, kh_fp_add, [](uint64_t a, uint64_t b) { return (uint64_t)u32(f32(a) + f32(b)); });
    check_pairs("-", f, v, kh_fp_sub, [](uint64_t a, uint64_t b) { return (uint64_t)u32(f32(a) - f32(b)); });
    check_pairs("*", f, v, kh_fp_mul, [](uint64_t a, uint64_t b) { return (uint64_t)u32(f32(a) * f32(b)); });
}

TEST(FpOps, Binary64AddSubMulEqualTheCpuBitForBit)
{
    const kh_fp_fmt f = fmt(11, 52);
    const auto v = operand_pairs(f, 1000000, 2);
    check_pairs("+", f, v, kh_fp_add, [](uint64_t a, uint64_t b) { return u64(f64(a) + f64(b)); });
    check_pairs("-", f, v, kh_fp_sub, [](uint64_t a, uint64_t b) { return u64(f64(a) - f64(b)); });
    check_pairs("*", f, v, kh_fp_mul, [](uint64_t a, uint64_t b) { return u64(f64(a) * f64(b)); });
}

void check_against_mpfr(kh_fp_fmt f, size_t n, uint64_t seed)
{
    Mpfr ref(f);
    const auto v = operand_pairs(f, n, seed);
    check_pairs("+", f, v, kh_fp_add, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::ADD, a, b); });
    check_pairs("-", f, v, kh_fp_sub, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::SUB, a, b); });
    check_pairs("*", f, v, kh_fp_mul, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::MUL, a, b); });
}

// The seed's 24- and 43-bit formats, 1e6 pairs each.
TEST(FpOps, SeedFormats6x17And11x31EqualMpfrBitForBit)
{
    check_against_mpfr(fmt(6, 17), 1000000, 3);
    check_against_mpfr(fmt(11, 31), 1000000, 4);
}

// The corners of the supported range and formats between, 1e5 pairs each.
TEST(FpOps, EveryCornerFormatEqualsMpfrBitForBit)
{
    for (unsigned e : {2u, 3u, 5u, 8u, 11u})
        for (unsigned m : {4u, 5u, 10u, 23u, 40u, 52u}) check_against_mpfr(fmt(e, m), 100000, 10 * e + m);
}

// Formats of at most 11 bits: every operand pair.
TEST(FpOps, SmallFormatsEqualMpfrOnEveryOperandPair)
{
    for (auto [e, m] : {std::pair{2u, 4u}, {3u, 4u}, {4u, 5u}, {5u, 5u}, {6u, 4u}}) {
        const kh_fp_fmt f = fmt(e, m);
        Mpfr ref(f);
        std::vector<std::pair<uint64_t, uint64_t>> v;
        for (uint64_t a = 0; a <= mask(f); a++)
            for (uint64_t b = 0; b <= mask(f); b++) v.emplace_back(a, b);
        check_pairs("+", f, v, kh_fp_add, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::ADD, a, b); });
        check_pairs("*", f, v, kh_fp_mul, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::MUL, a, b); });
    }
}

TEST(FpOps, FlushToZeroEqualsMpfrWithFlushedOperandsAndResults)
{
    for (auto [e, m] : {std::pair{8u, 23u}, {6u, 17u}, {11u, 52u}, {2u, 4u}, {5u, 10u}})
        check_against_mpfr(fmt(e, m, 1), 200000, 100 + e + m);
    const kh_fp_fmt f = fmt(4, 5, 1);
    Mpfr ref(f);
    std::vector<std::pair<uint64_t, uint64_t>> v;
    for (uint64_t a = 0; a <= mask(f); a++)
        for (uint64_t b = 0; b <= mask(f); b++) v.emplace_back(a, b);
    check_pairs("+", f, v, kh_fp_add, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::ADD, a, b); });
    check_pairs("*", f, v, kh_fp_mul, [&](uint64_t a, uint64_t b) { return ref.op(Mpfr::MUL, a, b); });
}

TEST(FpOps, FlushToZeroNeverReturnsASubnormal)
{
    const kh_fp_fmt f = fmt(8, 23, 1);
    const auto v = operand_pairs(f, 200000, 7);
    uint64_t sub = 0;
    for (auto [a, b] : v)
        for (uint64_t r : {kh_fp_add(f, a, b), kh_fp_mul(f, a, b)})
            if (((r >> 23) & 0xff) == 0 && (r & 0x7fffff)) sub++;
    EXPECT_EQ(sub, 0u);
}

// Conversions: double -> binary32 against the CPU's cvtsd2ss; binary32 -> double against the
// CPU's cvtss2sd; other formats against MPFR and against the value computed from the fields.
TEST(FpOps, ConversionsFromAndToDoubleAreCorrectlyRoundedAndExact)
{
    const kh_fp_fmt f = fmt(8, 23);
    std::mt19937_64 rng(9);
    uint64_t bad_from = 0, bad_to = 0;
    for (int i = 0; i < 1000000; i++) {
        // doubles around binary32's range: random exponent in [-160, 140], random bits
        const double d = std::ldexp((double)(rng() >> 11) / 9007199254740992.0 + (rng() & 1 ? 0.5 : 1.0),
                                    (int)(rng() % 301) - 160) * (rng() & 1 ? -1 : 1);
        if (kh_fp_from_double(f, d) != u32((float)d)) bad_from++;
        const uint32_t u = (uint32_t)rng();
        const double want = (double)f32(u), got = kh_fp_to_double(f, u);
        if (!(std::isnan(want) ? std::isnan(got) : u64(want) == u64(got))) bad_to++;
    }
    for (uint64_t s : specials(f)) {
        const double want = (double)f32((uint32_t)s), got = kh_fp_to_double(f, s);
        if (!(std::isnan(want) ? std::isnan(got) : u64(want) == u64(got))) bad_to++;
    }
    EXPECT_EQ(bad_from, 0u);
    EXPECT_EQ(bad_to, 0u);
    for (auto [e, m] : {std::pair{6u, 17u}, {11u, 31u}, {2u, 4u}, {11u, 52u}, {5u, 10u}}) {
        const kh_fp_fmt g = fmt(e, m);
        Mpfr ref(g);
        uint64_t bad = 0;
        for (int i = 0; i < 100000; i++) {
            const int span = (1 << (e - 1)) + (int)m + 4;
            const double d = std::ldexp((double)(rng() >> 11) / 9007199254740992.0 + 0.5,
                                        (int)(rng() % (2 * span)) - span) * (rng() & 1 ? -1 : 1);
            if (kh_fp_from_double(g, d) != ref.from_double(d)) bad++;
            const uint64_t a = rng() & mask(g);
            const double want = ref.value(a), got = kh_fp_to_double(g, a);
            if (!(std::isnan(want) ? std::isnan(got) : u64(want) == u64(got))) bad++;
        }
        EXPECT_EQ(bad, 0u) << "(" << e << "," << m << ")";
    }
}

// Format to format: the exact value (from the fields) rounded by MPFR set to the target.
TEST(FpOps, ConversionBetweenFormatsIsCorrectlyRounded)
{
    std::mt19937_64 rng(12);
    const std::pair<unsigned, unsigned> fmts[] = {{8, 23}, {11, 52}, {6, 17}, {11, 31}, {5, 10}, {2, 4}, {8, 30}};
    for (auto [e1, m1] : fmts)
        for (auto [e2, m2] : fmts) {
            const kh_fp_fmt a = fmt(e1, m1), b = fmt(e2, m2);
            Mpfr from(a), to(b);
            uint64_t bad = 0;
            std::vector<uint64_t> v = specials(a);
            for (int i = 0; i < 20000; i++) v.push_back(rng() & mask(a));
            for (uint64_t x : v) {
                const uint64_t want = to.from_double(from.value(x)), got = kh_fp_convert(a, b, x);
                if (!(is_nan(b, want) ? got == kh_fp_nan(b) : got == want)) bad++;
            }
            EXPECT_EQ(bad, 0u) << "(" << e1 << "," << m1 << ") -> (" << e2 << "," << m2 << ")";
        }
}

}  // namespace
