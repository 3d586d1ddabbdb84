/*
 * kh_fp_trig.c - sin and cos of a kh_fp format: the contract is rtl_gen/fp_trig.py's.
 *
 * The reduced argument r is kept as a 64-bit significand and an exponent, so that sin r = r S(r^2)
 * keeps its relative precision however small r is; S and C run in Q62 fixed point, where
 * their values lie in [0.70, 1]. The result is rounded once, by kh_fp_round_pack.
 */
#include "kh_fp_trig.h"

#include "kh_fp_trig_consts.h"
#include "kh_wide.h"

#define KH_W 4 /* words of the reduction: 192 fraction bits and one word of integer part */

/* (a * b) >> 62 for Q62 operands below 2^63. */
static uint64_t mulq(uint64_t a, uint64_t b)
{
    uint64_t hi, lo;
    kh_mul64(a, b, &hi, &lo);
    return (hi << 2) | (lo >> 62);
}

/* Horner over the first n coefficients: c0 - z (c1 - z (c2 - ...)), Q62. */
static uint64_t series(const uint64_t coef[KH_FP_SERIES_LEN], unsigned n, uint64_t z)
{
    uint64_t acc = 0;
horner:
    for (int i = KH_FP_SERIES_LEN - 1; i >= 0; i--) {
#pragma HLS unroll
        if ((unsigned)i < n) acc = coef[i] - mulq(z, acc);
    }
    return acc;
}

/* |x| - k pi/2 for 2^-1 <= |x| < 2^DOMAIN_LOG2, |x| = sig 2^ex: the quadrant k mod 4, the sign
   of r, and |r| = m64 2^(er - 63) with bit 63 of m64 set. */
static void reduce(uint64_t sig, int32_t ex, unsigned *quad, unsigned *neg, uint64_t *m64, int32_t *er)
{
    uint64_t X[KH_W] = {0, 0, 0, 0}, R[KH_W];
    uint64_t hi, lo, k, carry = 0, borrow = 0;
    /* |x| 2^192 is an integer: its last place, 2^(ex), is at least 2^-53 */
    const unsigned s = (unsigned)(ex + KH_FP_TRIG_FR), wi = s / 64u, bi = s % 64u;
    unsigned top = 0, p, w;
    X[wi] = sig << bi;
    if (bi && wi + 1u < KH_W) X[wi + 1u] = sig >> (64u - bi);
    /* k = round(|x| 2/pi) = round(sig * (2/pi in Q62) / 2^(62 - ex)); a k one off at a
       rounding boundary leaves |r| a little above pi/4, which the series' terms allow for */
    {
        const unsigned t = (unsigned)(62 - ex); /* 57..115 */
        kh_mul64(sig, KH_FP_TWO_OVER_PI, &hi, &lo);
        if (t - 1u < 64u) { /* + 2^(t-1), then >> t */
            const uint64_t l2 = lo + ((uint64_t)1 << (t - 1u));
            hi += l2 < lo;
            lo = l2;
        } else {
            hi += (uint64_t)1 << (t - 65u);
        }
        k = t >= 64u ? hi >> (t - 64u) : (hi << (64u - t)) | (lo >> t);
    }
    *quad = (unsigned)(k & 3u);
    /* R = X - k (pi/2), word by word */
sub_kc:
    for (unsigned i = 0; i < KH_W; i++) {
#pragma HLS unroll
        uint64_t d, b2;
        kh_mul64(k, KH_FP_PIO2[i], &hi, &lo);
        lo += carry;
        carry = hi + (lo < carry);
        d = X[i] - lo;
        b2 = X[i] < lo;
        R[i] = d - borrow;
        borrow = b2 | (d < borrow);
    }
    *neg = (unsigned)(R[KH_W - 1] >> 63);
    if (*neg) { /* two's complement magnitude */
        uint64_t c = 1;
    negate:
        for (unsigned i = 0; i < KH_W; i++) {
#pragma HLS unroll
            R[i] = ~R[i] + c;
            c = c && R[i] == 0;
        }
    }
    /* leading one of |r| < 1 within the three fraction words (r = 0 cannot occur: pi/2 is
       irrational and rtl_gen checked how near a value gets) */
find_top:
    for (unsigned i = 0; i < KH_W - 1; i++) {
#pragma HLS unroll
        if (R[i]) top = i;
    }
    w = top;
    p = kh_msb64(R[w]);
    *m64 = (R[w] << (63u - p)) | (w && p < 63u ? R[w - 1u] >> (p + 1u) : 0);
    *er = (int32_t)(64u * w + p) - KH_FP_TRIG_FR;
}

void kh_fp_sincos(kh_fp_fmt f, uint64_t x, uint64_t *s, uint64_t *c)
{
    const unsigned m = f.m;
    const int32_t bias = (int32_t)((1u << (f.e - 1)) - 1u), emax = (int32_t)((1u << f.e) - 1u);
    const unsigned sx = (unsigned)(x >> (f.e + m)) & 1u;
    const int32_t be = (int32_t)((x >> m) & kh_low_mask(f.e));
    const uint64_t frac = x & kh_low_mask(m);
    const uint64_t one = (uint64_t)bias << m;
    uint64_t sig, m64, zq, S, C, sin_r, cos_r;
    int32_t ex, er;
    unsigned quad = 0, rneg = 0, p;
    if (be == emax) { /* infinity or NaN */
        *s = *c = kh_fp_nan(f);
        return;
    }
    if (be == 0 && (frac == 0 || f.ftz)) {
        *s = (uint64_t)sx << (f.e + m);
        *c = one;
        return;
    }
    sig = be ? frac | ((uint64_t)1 << m) : frac;
    ex = (be ? be : 1) - bias - (int32_t)m; /* |x| = sig 2^ex */
    p = kh_msb64(sig);
    if (ex + (int32_t)p >= KH_FP_TRIG_DOMAIN_LOG2) {
        *s = *c = kh_fp_nan(f);
        return;
    }
    if (ex + (int32_t)p < -1) { /* |x| < 1/2: r = |x| exactly */
        m64 = sig << (63u - p);
        er = ex + (int32_t)p;
    } else {
        reduce(sig, ex, &quad, &rneg, &m64, &er);
    }
    {
        const int32_t sh = 1 - er; /* r 2^62 = m64 >> (1 - er), er <= -1 */
        const uint64_t rq = sh >= 64 ? 0 : m64 >> sh;
        zq = mulq(rq, rq);
    }
    S = series(KH_FP_SIN_COEF, KH_FP_SIN_TERMS[m - KH_FP_TRIG_M_MIN], zq);
    C = series(KH_FP_COS_COEF, KH_FP_COS_TERMS[m - KH_FP_TRIG_M_MIN], zq);
    {
        /* |sin r| = m64 S 2^(er - 125): leading one at bit 124 or 125 of the product */
        uint64_t hi, lo;
        unsigned q;
        kh_mul64(m64, S, &hi, &lo);
        q = 64u + kh_msb64(hi);
        {
            const unsigned r = q - 62u;
            const uint64_t v = (hi << (64u - r)) | (lo >> r) | ((lo & kh_low_mask(r)) != 0);
            sin_r = kh_fp_round_pack(f, 0, (int32_t)q + er - 125 + bias, v);
        }
    }
    p = kh_msb64(C);
    cos_r = kh_fp_round_pack(f, 0, (int32_t)p - 62 + bias, C << (62u - p));
    {
        /* |x| = k pi/2 + r: sin |x| = (sin r, cos r, -sin r, -cos r)[k mod 4],
           cos |x| = (cos r, -sin r, -cos r, sin r)[k mod 4]; sin r has r's sign */
        const uint64_t sb = (uint64_t)1 << (f.e + m);
        const uint64_t sr = sin_r | (rneg ? sb : 0);
        const uint64_t vs = (quad & 1u) ? cos_r : sr, vc = (quad & 1u) ? sr : cos_r;
        const unsigned ns = (quad >> 1) & 1u, nc = ((quad + 1u) >> 1) & 1u;
        *s = (vs ^ (ns ? sb : 0)) ^ (sx ? sb : 0);
        *c = vc ^ (nc ? sb : 0);
    }
}

uint64_t kh_fp_sin(kh_fp_fmt f, uint64_t x)
{
    uint64_t s, c;
    kh_fp_sincos(f, x, &s, &c);
    return s;
}

uint64_t kh_fp_cos(kh_fp_fmt f, uint64_t x)
{
    uint64_t s, c;
    kh_fp_sincos(f, x, &s, &c);
    return c;
}

/* A positive Q62 value, rounded to the format. */
static uint64_t round_q62(kh_fp_fmt f, uint64_t v)
{
    const unsigned p = kh_msb64(v);
    return kh_fp_round_pack(f, 0, (int32_t)p - 62 + (int32_t)((1u << (f.e - 1)) - 1u), v << (62u - p));
}

/* floor(n 2^62 / d) for n < d < 2^62: restoring long division, one quotient bit per step. */
static uint64_t divq(uint64_t n, uint64_t d)
{
    uint64_t q = 0, rem = n;
div_steps:
    for (unsigned i = 0; i < 62; i++) {
#pragma HLS unroll
        rem <<= 1; /* < 2^63 */
        q <<= 1;
        if (rem >= d) {
            rem -= d;
            q |= 1u;
        }
    }
    return q;
}

/* floor(2^126 / m) for 2^63 <= m < 2^64: the first quotient bit of 2^64 / m is 1 (2 only for
   m = 2^63, answered directly), then 62 steps; the remainder's bit 64 rides in `top`. */
static uint64_t recip(uint64_t m)
{
    uint64_t q = 1, rem = ((uint64_t)1 << 63) - (m - ((uint64_t)1 << 63)); /* 2^64 - m < m */
    if (m == (uint64_t)1 << 63) return (uint64_t)1 << 63;
recip_steps:
    for (unsigned i = 0; i < 62; i++) {
#pragma HLS unroll
        const uint64_t top = rem >> 63;
        rem <<= 1;
        q <<= 1;
        if (top || rem >= m) {
            rem -= m;
            q |= 1u;
        }
    }
    return q;
}

uint64_t kh_fp_atan(kh_fp_fmt f, uint64_t x)
{
    const unsigned m = f.m;
    const int32_t bias = (int32_t)((1u << (f.e - 1)) - 1u), emax = (int32_t)((1u << f.e) - 1u);
    const uint64_t sb = (uint64_t)((x >> (f.e + m)) & 1u) << (f.e + m);
    const int32_t be = (int32_t)((x >> m) & kh_low_mask(f.e));
    const uint64_t frac = x & kh_low_mask(m);
    const unsigned nt = KH_FP_ATAN_TERMS[m - KH_FP_TRIG_M_MIN];
    uint64_t sig, m64, res;
    int32_t ex, et;
    unsigned p;
    if (be == emax && frac) return kh_fp_nan(f);
    if (be == emax) return sb | round_q62(f, KH_FP_PIO2_Q); /* +-inf: +-pi/2 */
    if (be == 0 && (frac == 0 || f.ftz)) return sb;
    sig = be ? frac | ((uint64_t)1 << m) : frac;
    ex = (be ? be : 1) - bias - (int32_t)m;
    p = kh_msb64(sig);
    m64 = sig << (63u - p);
    et = ex + (int32_t)p; /* t = |x| = m64 2^(et - 63), in [2^et, 2^(et+1)) */
    {
        /* t in Q60 when 2^-2 <= t < 4 (exact: its last place is at least 2^-54) */
        const uint64_t t60 = (et >= -2 && et <= 1) ? m64 >> (3 - et) : 0;
        if (et < -2 || (et <= 1 && t60 < KH_FP_TAN_PI8)) {
            /* atan t = t A(t^2), relative precision: as sin r = r S(r^2) */
            const int32_t sh = 1 - et;
            const uint64_t tq = sh >= 64 ? 0 : m64 >> sh;
            const uint64_t A = series(KH_FP_ATAN_COEF, nt, mulq(tq, tq));
            uint64_t hi, lo;
            unsigned q, r;
            kh_mul64(m64, A, &hi, &lo);
            q = 64u + kh_msb64(hi); /* A > 0.94: bit 124 or 125 */
            r = q - 62u;
            return sb | kh_fp_round_pack(f, 0, (int32_t)q + et - 125 + bias,
                                         (hi << (64u - r)) | (lo >> r) | ((lo & kh_low_mask(r)) != 0));
        }
        if (et <= 1 && t60 <= KH_FP_TAN_3PI8) {
            /* atan t = pi/4 + atan u, u = (t - 1)/(t + 1), |u| <= tan(pi/8) */
            const unsigned below = t60 < ((uint64_t)1 << 60);
            const uint64_t num = below ? ((uint64_t)1 << 60) - t60 : t60 - ((uint64_t)1 << 60);
            const uint64_t uq = divq(num, t60 + ((uint64_t)1 << 60)); /* |u| in Q62 */
            const uint64_t uA = mulq(uq, series(KH_FP_ATAN_COEF, nt, mulq(uq, uq)));
            res = below ? KH_FP_PIO4_Q - uA : KH_FP_PIO4_Q + uA;
        } else {
            /* atan t = pi/2 - atan v, v = 1/t = q 2^(-63 - et) with q = floor(2^126 / m64) */
            const uint64_t q = recip(m64); /* (2^62, 2^63] */
            const unsigned pq = kh_msb64(q);
            const uint64_t vm = q << (63u - pq); /* v = vm 2^(ev - 63) */
            const int32_t ev = (int32_t)pq - 126 + 63 - et;
            const int32_t sh = 1 - ev;
            const uint64_t vq = sh >= 64 ? 0 : vm >> sh; /* v in Q62 */
            const uint64_t A = series(KH_FP_ATAN_COEF, nt, mulq(vq, vq));
            res = KH_FP_PIO2_Q - mulq(vq, A);
        }
    }
    return sb | round_q62(f, res);
}
