// kh_ref_fp.hpp - MPFR set to a kh_fp format (E, M): the reference every floating-point operator
// of kinhls is held to, bit for bit.
//
// MPFR's exponent convention is x = m * 2^e with 1/2 <= |m| < 1. A format with bias
// B = 2^(E-1) - 1 has its largest finite value below 2^(B+1), so emax = B + 1 = 2^(E-1); its
// smallest subnormal is 2^(1 - B - M) = 0.5 * 2^(2 - B - M), so emin = 2 - B - M. Precision
// M + 1; after each correctly rounded operation mpfr_check_range and mpfr_subnormalize give
// IEEE 754's result with gradual underflow (the MPFR manual's recipe for emulating binaryK).
#pragma once

#include <mpfr.h>

#include <cmath>
#include <cstdint>

#include "kh_fp.h"

namespace kh::fpref {

class Mpfr {
public:
    explicit Mpfr(kh_fp_fmt f) : f_(f)
    {
        mpfr_inits2(f.m + 1, x_, y_, r_, (mpfr_ptr)0);
    }
    ~Mpfr() { mpfr_clears(x_, y_, r_, (mpfr_ptr)0); }
    Mpfr(const Mpfr&) = delete;
    Mpfr& operator=(const Mpfr&) = delete;

    enum Op { ADD, SUB, MUL };

    // The format's correctly rounded a op b, as bits (the canonical NaN for any NaN).
    uint64_t op(Op o, uint64_t a, uint64_t b)
    {
        {
            Range g(f_, !f_.ftz);
            set(x_, a);
            set(y_, b);
            int t = 0;
            switch (o) {
            case ADD: t = mpfr_add(r_, x_, y_, MPFR_RNDN); break;
            case SUB: t = mpfr_sub(r_, x_, y_, MPFR_RNDN); break;
            case MUL: t = mpfr_mul(r_, x_, y_, MPFR_RNDN); break;
            }
            underflow(t);
        }
        return encode();
    }

    // A one-operand MPFR function (mpfr_sin, mpfr_cos, mpfr_atan) of a, rounded to the format in
    // direction rnd (MPFR_RNDN, RNDD, RNDU); faithful rounding means RD or RU.
    using Fn = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
    uint64_t fn(Fn g, uint64_t a, mpfr_rnd_t rnd)
    {
        {
            Range r(f_, !f_.ftz);
            set(x_, a);
            const int t = g(r_, x_, rnd);
            underflow(t, rnd);
        }
        return encode();
    }

    // The format's correctly rounded value of a double.
    uint64_t from_double(double d)
    {
        {
            Range g(f_, !f_.ftz);
            underflow(mpfr_set_d(r_, d, MPFR_RNDN));
        }
        return encode();
    }

    // Exact value of a bit pattern, built from its fields alone (not from the code under test).
    double value(uint64_t a) const
    {
        const unsigned m = f_.m, e = f_.e;
        const uint64_t frac = a & ((uint64_t(1) << m) - 1);
        const uint64_t be = (a >> m) & ((uint64_t(1) << e) - 1);
        const bool neg = (a >> (e + m)) & 1;
        const int bias = (1 << (e - 1)) - 1;
        double v;
        if (be == (uint64_t(1) << e) - 1)
            v = frac ? NAN : INFINITY;
        else if (be == 0)
            v = (f_.ftz ? 0.0 : std::ldexp((double)frac, 1 - bias - (int)m));
        else
            v = std::ldexp((double)(frac | (uint64_t(1) << m)), (int)be - bias - (int)m);
        return neg ? -v : v;
    }

private:
    // Sets MPFR's exponent range to the format's for one operation (gradual underflow), or
    // leaves it wide (flush to zero: the result is rounded with an unbounded exponent).
    struct Range {
        mpfr_exp_t emin, emax;
        Range(kh_fp_fmt f, bool narrow) : emin(mpfr_get_emin()), emax(mpfr_get_emax())
        {
            if (!narrow) return;
            const long b = (1L << (f.e - 1)) - 1;
            mpfr_set_emin(2 - b - f.m);
            mpfr_set_emax(b + 1);
        }
        ~Range()
        {
            mpfr_set_emin(emin);
            mpfr_set_emax(emax);
        }
    };

    void set(mpfr_t d, uint64_t a) { mpfr_set_d(d, value(a), MPFR_RNDN); }  // exact

    // Within the format's exponent range: overflow and gradual underflow.
    void underflow(int t, mpfr_rnd_t rnd = MPFR_RNDN)
    {
        if (f_.ftz || mpfr_nan_p(r_)) return;
        t = mpfr_check_range(r_, t, rnd);
        mpfr_subnormalize(r_, t, rnd);
    }

    // r_ as the format's bits (under MPFR's default exponent range: the scalings below leave
    // the format's range).
    uint64_t encode()
    {
        const unsigned m = f_.m, e = f_.e;
        const uint64_t sign = uint64_t(mpfr_signbit(r_) ? 1 : 0) << (e + m);
        const uint64_t inf = ((uint64_t(1) << e) - 1) << m;
        if (mpfr_nan_p(r_)) return inf | (uint64_t(1) << (m - 1));
        if (mpfr_inf_p(r_)) return sign | inf;
        if (mpfr_zero_p(r_)) return sign;
        const long b = (1L << (e - 1)) - 1;
        const mpfr_exp_t ex = mpfr_get_exp(r_);  // |r| in [2^(ex-1), 2^ex)
        if (f_.ftz && ex - 1 < 1 - b) return sign;  // below the smallest normal after rounding
        if (ex - 1 > b) return sign | inf;          // overflow (flush-to-zero path)
        // the significand as an integer of m + 1 bits (or fewer for a subnormal)
        mpfr_t s;
        mpfr_init2(s, m + 1);
        mpfr_abs(s, r_, MPFR_RNDN);
        const long be = ex - 1 + b;  // biased exponent if normal
        uint64_t bits;
        if (be >= 1) {
            mpfr_mul_2si(s, s, (long)m - (ex - 1), MPFR_RNDN);  // exact: now in [2^m, 2^(m+1))
            const uint64_t sig = mpfr_get_uj(s, MPFR_RNDN);
            bits = (uint64_t(be) << m) | (sig & ((uint64_t(1) << m) - 1));
        } else {
            mpfr_mul_2si(s, s, (long)m + b - 1, MPFR_RNDN);  // the subnormal's fraction, exact
            bits = mpfr_get_uj(s, MPFR_RNDN);
        }
        mpfr_clear(s);
        return sign | bits;
    }

    kh_fp_fmt f_;
    mpfr_t x_, y_, r_;
};

}  // namespace kh::fpref
