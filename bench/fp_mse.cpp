// fp_mse.cpp - the mean square error of the floating-point operators (the C model, which the
// RTL equals bit for bit) in seed 002's four formats, as its Tables 2 and 3 report them:
// add/sub and mul on operands uniform in [-1, 1], sin and cos on [-pi/2, pi/2], atan on
// [-100, 100]. The error of each result is its exact value minus the exact result of the
// exact operands (MPFR at 256 bits), squared; the operands are the format's values nearest
// to the uniform doubles. Prints one markdown table row per operator (make run reads it).
//
//   build/bin/fp_mse [--samples N]   (default 100000 per operator and format)
#include <mpfr.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>

#include "kh_fp.h"
#include "kh_fp_trig.h"
#include "kh_fp_trig_consts.h"

namespace {

struct Fmt {
    const char* name;
    kh_fp_fmt f;
};

const Fmt kFormats[] = {{"24(6,17)", {6, 17, 0}}, {"32(8,23)", {8, 23, 0}}, {"43(11,31)", {11, 31, 0}},
                        {"64(11,52)", {11, 52, 0}}};

// The exact value of a bit pattern into an MPFR number (every format value fits 256 bits).
void set_exact(mpfr_t r, kh_fp_fmt f, uint64_t a)
{
    const uint64_t frac = a & ((uint64_t(1) << f.m) - 1);
    const uint64_t be = (a >> f.m) & ((uint64_t(1) << f.e) - 1);
    const bool neg = (a >> (f.e + f.m)) & 1;
    const long bias = (1L << (f.e - 1)) - 1;
    const uint64_t sig = be ? frac | (uint64_t(1) << f.m) : frac;
    const long ex = (be ? (long)be : 1L) - bias - (long)f.m;
    mpfr_set_d(r, (double)sig, MPFR_RNDN);  // sig < 2^53: exact
    mpfr_mul_2si(r, r, ex, MPFR_RNDN);
    if (neg) mpfr_neg(r, r, MPFR_RNDN);
}

enum Op { ADD, SUB, MUL, SIN, COS, ATAN, NOPS };
const char* const kNames[NOPS] = {"Add/sub (add)", "Add/sub (sub)", "Multiplier", "Taylor sin", "Taylor cos",
                                  "Taylor atan"};

double mse(const kh_fp_fmt f, Op op, unsigned long n, unsigned seed)
{
    std::mt19937_64 g(seed);
    // 64 random bits in long double, so that the doubles (and binary64 operands) have random
    // last bits at every magnitude, not the fixed grid of 53-bit fractions
    auto uni = [&](double lo, double hi) {
        return (double)((long double)lo + (long double)(hi - lo) * (long double)g() * 0x1p-64L);
    };
    mpfr_t x, y, exact, got;
    mpfr_inits2(256, x, y, exact, got, (mpfr_ptr)0);
    double sum = 0;
    for (unsigned long i = 0; i < n; i++) {
        const double lo = op == SIN || op == COS ? -1.5707963267948966 : op == ATAN ? -100.0 : -1.0;
        const uint64_t a = kh_fp_from_double(f, uni(lo, -lo)), b = kh_fp_from_double(f, uni(-1, 1));
        set_exact(x, f, a);
        set_exact(y, f, b);
        uint64_t r = 0;
        switch (op) {
        case ADD: r = kh_fp_add(f, a, b); mpfr_add(exact, x, y, MPFR_RNDN); break;
        case SUB: r = kh_fp_sub(f, a, b); mpfr_sub(exact, x, y, MPFR_RNDN); break;
        case MUL: r = kh_fp_mul(f, a, b); mpfr_mul(exact, x, y, MPFR_RNDN); break;
        case SIN: r = kh_fp_sin(f, a); mpfr_sin(exact, x, MPFR_RNDN); break;
        case COS: r = kh_fp_cos(f, a); mpfr_cos(exact, x, MPFR_RNDN); break;
        case ATAN: r = kh_fp_atan(f, a); mpfr_atan(exact, x, MPFR_RNDN); break;
        default: break;
        }
        set_exact(got, f, r);
        mpfr_sub(got, got, exact, MPFR_RNDN);
        const double e = mpfr_get_d(got, MPFR_RNDN);
        sum += e * e;
    }
    mpfr_clears(x, y, exact, got, (mpfr_ptr)0);
    return sum / (double)n;
}

}  // namespace

int main(int argc, char** argv)
{
    unsigned long n = 100000;
    for (int i = 1; i < argc; i++) {
        if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
            n = std::strtoul(argv[++i], nullptr, 10);
        } else {
            std::fprintf(stderr, "usage: %s [--samples N]\n", argv[0]);
            return 2;
        }
    }
    std::printf("| operator |");
    for (const Fmt& F : kFormats) std::printf(" %s |", F.name);
    std::printf("\n|---|---|---|---|---|\n");
    for (int op = 0; op < NOPS; op++) {
        std::printf("| %s |", kNames[op]);
        for (const Fmt& F : kFormats) std::printf(" %.3g |", mse(F.f, (Op)op, n, 1u + (unsigned)op));
        std::printf("\n");
    }
    std::printf("| terms of the series: sin, cos, atan |");
    for (const Fmt& F : kFormats) {
        const unsigned k = F.f.m - KH_FP_TRIG_M_MIN;
        std::printf(" %u, %u, %u |", KH_FP_SIN_TERMS[k], KH_FP_COS_TERMS[k], KH_FP_ATAN_TERMS[k]);
    }
    std::printf("\n");
    return 0;
}
