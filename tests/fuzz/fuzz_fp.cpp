// libFuzzer target: the floating-point C model (hls/primitives/kh_fp.h, kh_fp_trig.h) for any
// format and any operands. Every result is a code of its format's width. In binary32 and
// binary64, add, sub and mul equal the CPU's float and double (round to nearest even; any NaN is
// the model's one quiet NaN), and in binary32 sin, cos and atan are faithful (within one unit in
// the last place of the long-double value, the bound tests/fp checks against MPFR); sin and cos
// of |x| >= 2^10, outside their domain, are NaN.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "kh_fp.h"
#include "kh_fp_trig.h"

namespace {

uint64_t take(const uint8_t*& p, size_t& n, unsigned bytes)
{
    uint64_t v = 0;
    for (unsigned i = 0; i < bytes && n; i++, n--) v |= (uint64_t)*p++ << (8 * i);
    return v;
}

void fits(kh_fp_fmt f, uint64_t y)
{
    if (y & ~kh_fp_mask(f)) std::abort();
}

// the bits of a float or double as a code, and back
template <class F, class U>
F as_float(uint64_t a)
{
    F x;
    const U u = (U)a;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

template <class U, class F>
uint64_t as_bits(F x)
{
    U u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}

float f32(uint64_t a) { return as_float<float, uint32_t>(a); }
double f64(uint64_t a) { return as_float<double, uint64_t>(a); }
uint64_t bits32(float x) { return as_bits<uint32_t>(x); }
uint64_t bits64(double x) { return as_bits<uint64_t>(x); }

void same(kh_fp_fmt f, uint64_t model, uint64_t cpu, bool cpu_nan)
{
    if (cpu_nan ? model != kh_fp_nan(f) : model != cpu) std::abort();
}

// |y - ref| < one unit in the last place of binary32 at ref (faithful rounding)
void faithful32(uint64_t y, long double ref)
{
    const float v = f32(y);
    if (std::isnan(v)) std::abort();
    int e;
    std::frexp((double)ref, &e);
    const long double ulp = std::ldexp(1.0L, std::max(e - 24, -149));
    if (std::fabs((long double)v - ref) >= ulp) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 3) return 0;
    const uint8_t* p = data;
    size_t n = size;
    const unsigned sel = (unsigned)take(p, n, 1), fe = (unsigned)take(p, n, 1), fm = (unsigned)take(p, n, 1);
    kh_fp_fmt f;
    switch (sel % 3) {
    case 0: f = {8, 23, 0}; break;
    case 1: f = {11, 52, 0}; break;
    default: f = {(uint8_t)(KH_FP_E_MIN + fe % (KH_FP_E_MAX - KH_FP_E_MIN + 1)), (uint8_t)(4 + fm % 49),
                  (uint8_t)((sel >> 2) & 1)};
    }
    if (!kh_fp_fmt_ok(f)) std::abort();
    const unsigned w = 1 + f.e + f.m, bytes = (w + 7) / 8;
    const uint64_t a = take(p, n, bytes) & kh_fp_mask(f), b = take(p, n, bytes) & kh_fp_mask(f);
    const uint64_t add = kh_fp_add(f, a, b), sub = kh_fp_sub(f, a, b), mul = kh_fp_mul(f, a, b);
    uint64_t s, c;
    kh_fp_sincos(f, a, &s, &c);
    const uint64_t at = kh_fp_atan(f, a);
    for (uint64_t y : {add, sub, mul, s, c, at}) fits(f, y);
    if (kh_fp_sin(f, a) != s || kh_fp_cos(f, a) != c) std::abort();
    if (sel % 3 == 0) {
        const float x = f32(a), y = f32(b);
        same(f, add, bits32(x + y), std::isnan(x + y));
        same(f, sub, bits32(x - y), std::isnan(x - y));
        same(f, mul, bits32(x * y), std::isnan(x * y));
        if (std::isnan(x)) {
            if (s != kh_fp_nan(f) || c != kh_fp_nan(f) || at != kh_fp_nan(f)) std::abort();
        } else if (std::fabs(x) >= 1024.0f) {
            if (s != kh_fp_nan(f) || c != kh_fp_nan(f)) std::abort();
        } else {
            faithful32(s, std::sin((long double)x));
            faithful32(c, std::cos((long double)x));
        }
        if (!std::isnan(x)) faithful32(at, std::atan((long double)x));
    } else if (sel % 3 == 1) {
        const double x = f64(a), y = f64(b);
        same(f, add, bits64(x + y), std::isnan(x + y));
        same(f, sub, bits64(x - y), std::isnan(x - y));
        same(f, mul, bits64(x * y), std::isnan(x * y));
    }
    // the conversions: to double is exact, so back again gives the same code (NaN: the one NaN)
    const double d = kh_fp_to_double(f, a);
    const uint64_t back = kh_fp_from_double(f, d);
    const bool subnormal = ((a >> f.m) & ((1ull << f.e) - 1)) == 0 && (a & ((1ull << f.m) - 1)) != 0;
    if (!(f.ftz && subnormal) && (std::isnan(d) ? back != kh_fp_nan(f) : back != a)) std::abort();
    return 0;
}
