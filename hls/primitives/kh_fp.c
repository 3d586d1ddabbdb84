/*
 * kh_fp.c - binary floating point of any (E, M): the contract is in kh_fp.h.
 *
 * Every operator reduces to kh_fp_round_pack: an exact or sticky significand with its leading
 * one at bit 62 and a biased exponent, rounded once. Addition keeps 61 - M >= 9 bits below
 * the result's last place, so the one sticky bit (OR of everything shifted out) decides every
 * tie; multiplication forms the full 2(M + 1)-bit product.
 */
#include "kh_fp.h"

#include <string.h>

#include "kh_wide.h"

typedef struct {
    unsigned sign;
    unsigned cls;  /* KH_FP_ZERO, KH_FP_FINITE, KH_FP_INF, KH_FP_NAN */
    int32_t e;     /* biased exponent; 1 for subnormals */
    uint64_t sig;  /* significand with its hidden bit (m + 1 bits), 0 for zero */
} kh_fp_parts;

enum { KH_FP_ZERO = 0, KH_FP_FINITE = 1, KH_FP_INF = 2, KH_FP_NAN = 3 };

static int32_t bias_of(kh_fp_fmt f) { return (int32_t)((1u << (f.e - 1)) - 1u); }

static int32_t exp_all_ones(kh_fp_fmt f) { return (int32_t)((1u << f.e) - 1u); }

unsigned kh_fp_fmt_ok(kh_fp_fmt f)
{
    return f.e >= KH_FP_E_MIN && f.e <= KH_FP_E_MAX && f.m >= KH_FP_M_MIN && f.m <= KH_FP_M_MAX &&
           f.ftz <= 1;
}

uint64_t kh_fp_mask(kh_fp_fmt f) { return kh_low_mask((unsigned)f.e + f.m + 1u); }

uint64_t kh_fp_inf(kh_fp_fmt f) { return (uint64_t)exp_all_ones(f) << f.m; }

uint64_t kh_fp_nan(kh_fp_fmt f) { return kh_fp_inf(f) | ((uint64_t)1 << (f.m - 1)); }

static uint64_t sign_bit(kh_fp_fmt f, unsigned s) { return (uint64_t)(s & 1u) << (f.e + f.m); }

static kh_fp_parts unpack(kh_fp_fmt f, uint64_t a)
{
    kh_fp_parts p;
    const uint64_t frac = a & kh_low_mask(f.m);
    const int32_t be = (int32_t)((a >> f.m) & kh_low_mask(f.e));
    p.sign = (unsigned)(a >> (f.e + f.m)) & 1u;
    p.e = be ? be : 1;
    p.sig = 0;
    if (be == exp_all_ones(f)) {
        p.cls = frac ? KH_FP_NAN : KH_FP_INF;
    } else if (be == 0 && (frac == 0 || f.ftz)) {
        p.cls = KH_FP_ZERO;
    } else {
        p.cls = KH_FP_FINITE;
        p.sig = be ? (frac | ((uint64_t)1 << f.m)) : frac;
    }
    return p;
}

uint64_t kh_fp_round_pack(kh_fp_fmt f, unsigned sign, int32_t e, uint64_t sig)
{
    const unsigned m = f.m;
    const uint64_t s = sign_bit(f, sign);
    if (sig == 0) return s;
    if (e >= 1 || f.ftz) {
        const unsigned sh = 62u - m;
        uint64_t kept = sig >> sh;
        const uint64_t rem = sig & kh_low_mask(sh), half = (uint64_t)1 << (sh - 1u);
        if (rem > half || (rem == half && (kept & 1u))) kept++;
        if (kept >> (m + 1u)) { /* rounded up to 2^(m+1): exact, one binade up */
            kept >>= 1;
            e++;
        }
        if (e < 1) return s; /* ftz: below the smallest normal after rounding */
        if (e >= exp_all_ones(f)) return s | kh_fp_inf(f);
        return s | ((uint64_t)e << m) | (kept & kh_low_mask(m));
    }
    /* subnormal: the last place is that of exponent 1; 62 - m + (1 - e) >= 63 - m bits go */
    {
        const int32_t shi = 62 - (int32_t)m + (1 - e);
        if (shi >= 64) return s; /* below half the smallest subnormal (sig < 2^63) */
        {
            const unsigned sh = (unsigned)shi;
            uint64_t kept = sig >> sh;
            const uint64_t rem = sig & kh_low_mask(sh), half = (uint64_t)1 << (sh - 1u);
            if (rem > half || (rem == half && (kept & 1u))) kept++;
            /* kept <= 2^m; 2^m lands in the exponent field as the smallest normal */
            return s | kept;
        }
    }
}

uint64_t kh_fp_add(kh_fp_fmt f, uint64_t a, uint64_t b)
{
    kh_fp_parts x = unpack(f, a), y = unpack(f, b);
    if (x.cls == KH_FP_NAN || y.cls == KH_FP_NAN) return kh_fp_nan(f);
    if (x.cls == KH_FP_INF || y.cls == KH_FP_INF) {
        if (x.cls == KH_FP_INF && y.cls == KH_FP_INF && x.sign != y.sign) return kh_fp_nan(f);
        return sign_bit(f, x.cls == KH_FP_INF ? x.sign : y.sign) | kh_fp_inf(f);
    }
    if (x.cls == KH_FP_ZERO && y.cls == KH_FP_ZERO) return sign_bit(f, x.sign & y.sign);
    if (x.cls == KH_FP_ZERO) return b & kh_fp_mask(f);
    if (y.cls == KH_FP_ZERO) return a & kh_fp_mask(f);
    {
        const unsigned up = 61u - f.m; /* A, B: leading one at bit 61 when normal */
        uint64_t A = x.sig << up, B = y.sig << up;
        int32_t ea = x.e, eb = y.e;
        unsigned sa = x.sign, sb = y.sign;
        if (ea < eb || (ea == eb && A < B)) { /* |x| >= |y| from here on */
            const uint64_t t = A;
            const int32_t te = ea;
            const unsigned ts = sa;
            A = B;
            B = t;
            ea = eb;
            eb = te;
            sa = sb;
            sb = ts;
        }
        {
            const uint32_t d = (uint32_t)(ea - eb);
            const uint64_t Bt = d >= 64u ? 0 : (B >> d);
            const uint64_t st = d >= 64u ? 1u : ((B & kh_low_mask(d)) != 0);
            uint64_t S = (sa == sb) ? A + Bt : A - Bt - st;
            unsigned p;
            if (S == 0) return 0; /* exact cancellation: +0 when rounding to nearest */
            S |= st;              /* the exact value lies strictly above S when st */
            p = kh_msb64(S);
            return kh_fp_round_pack(f, sa, ea + (int32_t)p - 61, S << (62u - p));
        }
    }
}

uint64_t kh_fp_sub(kh_fp_fmt f, uint64_t a, uint64_t b) { return kh_fp_add(f, a, b ^ sign_bit(f, 1)); }

uint64_t kh_fp_mul(kh_fp_fmt f, uint64_t a, uint64_t b)
{
    kh_fp_parts x = unpack(f, a), y = unpack(f, b);
    const unsigned s = x.sign ^ y.sign;
    if (x.cls == KH_FP_NAN || y.cls == KH_FP_NAN) return kh_fp_nan(f);
    if (x.cls == KH_FP_INF || y.cls == KH_FP_INF) {
        if (x.cls == KH_FP_ZERO || y.cls == KH_FP_ZERO) return kh_fp_nan(f);
        return sign_bit(f, s) | kh_fp_inf(f);
    }
    if (x.cls == KH_FP_ZERO || y.cls == KH_FP_ZERO) return sign_bit(f, s);
    {
        uint64_t hi, lo, sig;
        unsigned p;
        kh_mul64(x.sig, y.sig, &hi, &lo); /* < 2^106 */
        p = hi ? 64u + kh_msb64(hi) : kh_msb64(lo);
        if (p > 62u) {
            const unsigned r = p - 62u; /* 1..43 */
            sig = (hi << (64u - r)) | (lo >> r);
            sig |= (lo & kh_low_mask(r)) != 0;
        } else {
            sig = lo << (62u - p);
        }
        return kh_fp_round_pack(f, s, (int32_t)p + x.e + y.e - bias_of(f) - 2 * (int32_t)f.m, sig);
    }
}

uint64_t kh_fp_convert(kh_fp_fmt from, kh_fp_fmt to, uint64_t a)
{
    const kh_fp_parts x = unpack(from, a);
    unsigned p;
    if (x.cls == KH_FP_NAN) return kh_fp_nan(to);
    if (x.cls == KH_FP_INF) return sign_bit(to, x.sign) | kh_fp_inf(to);
    if (x.cls == KH_FP_ZERO) return sign_bit(to, x.sign);
    /* x = sig 2^(e - bias - m) = (sig << (62 - p)) 2^(p + e - bias - m - 62) */
    p = kh_msb64(x.sig);
    return kh_fp_round_pack(to, x.sign, (int32_t)p + x.e - bias_of(from) - (int32_t)from.m + bias_of(to),
                            x.sig << (62u - p));
}

static uint64_t bits_of(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static double double_of(uint64_t u)
{
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

uint64_t kh_fp_from_double(kh_fp_fmt f, double x)
{
    const uint64_t u = bits_of(x);
    const unsigned s = (unsigned)(u >> 63);
    const int32_t be = (int32_t)((u >> 52) & 0x7ffu);
    const uint64_t frac = u & kh_low_mask(52);
    if (be == 0x7ff) return frac ? kh_fp_nan(f) : (sign_bit(f, s) | kh_fp_inf(f));
    if (be == 0 && frac == 0) return sign_bit(f, s);
    if (be == 0) { /* a double subnormal: frac * 2^-1074 */
        const unsigned p = kh_msb64(frac);
        return kh_fp_round_pack(f, s, (int32_t)p - 1074 + bias_of(f), frac << (62u - p));
    }
    return kh_fp_round_pack(f, s, be - 1023 + bias_of(f), (frac | ((uint64_t)1 << 52)) << 10);
}

double kh_fp_to_double(kh_fp_fmt f, uint64_t a)
{
    const kh_fp_parts x = unpack(f, a);
    const uint64_t s = (uint64_t)x.sign << 63;
    if (x.cls == KH_FP_NAN) return double_of(0x7ff8000000000000u);
    if (x.cls == KH_FP_INF) return double_of(s | 0x7ff0000000000000u);
    if (x.cls == KH_FP_ZERO) return double_of(s);
    {
        /* x = sig * 2^(e - bias - m); its leading one at p gives the double exponent */
        const unsigned p = kh_msb64(x.sig);
        const int32_t ue = x.e - bias_of(f) - (int32_t)f.m + (int32_t)p;
        if (ue >= -1022)
            return double_of(s | ((uint64_t)(ue + 1023) << 52) | ((x.sig << (52u - p)) & kh_low_mask(52)));
        /* a double subnormal: sig * 2^(e - bias - m) = frac * 2^-1074, shift >= 0 here */
        return double_of(s | (x.sig << (uint32_t)(x.e - bias_of(f) - (int32_t)f.m + 1074)));
    }
}
