/*
 * kh_cordic.c - bit-accurate CORDIC model (C99, HLS subset: no allocation, no recursion,
 * constant loop bounds, labelled loops with pragmas).
 *
 * Every operation below is the one the generated RTL performs, in the same order where the
 * order matters (it matters only for shifts: additions of integers are exact).
 */
#include "kh_cordic.h"

/* Record a datapath value that would not fit its RTL word. Only a proof failure can set it. */
#define KH_CHECK(st, v, w)                                                                        \
    do {                                                                                          \
        if (!kh_fits_signed((v), (w)))                                                            \
            (st) |= KH_CORDIC_EINTERNAL;                                                          \
    } while (0)

/* The seed-000 binomial gain step after iteration j (where the schedule has one): multiply by
   1 - 2^-(2s+1) (circular) or 1 + 2^-(2s+1) (hyperbolic); then the word-width checks of X, Y. */
static void kh_binomial(const kh_cordic_cfg *c, unsigned j, int hyperbolic, int64_t *X, int64_t *Y,
                        unsigned *st)
{
    const unsigned b = 2u * c->shift[j] + 1u;
    if (c->binom[j]) {
        *X += hyperbolic ? kh_asr(*X, b) : -kh_asr(*X, b);
        *Y += hyperbolic ? kh_asr(*Y, b) : -kh_asr(*Y, b);
    }
    KH_CHECK(*st, *X, c->iw);
    KH_CHECK(*st, *Y, c->iw);
}

/* Gain compensation of one component (X already carries G guard bits). */
static int64_t kh_gain(const kh_cordic_cfg *c, int64_t X, unsigned *st)
{
    int64_t acc = 0;
    unsigned j;
    if (c->gain == KH_GAIN_MULT)
        return kh_mul_shr(X, c->kmul, c->kmul_frac);
    if (c->gain == KH_GAIN_NONE)
        return X;
gain_csd:
    for (j = 0; j < KH_CORDIC_MAX_CSD; j++) {
#pragma HLS UNROLL
        if (j < c->n_csd) {
            int64_t t = kh_asr(X, c->csd_shift[j]);
            acc += c->csd_sign[j] > 0 ? t : -t;
        }
    }
    KH_CHECK(*st, acc, c->iw + 2u);
    return acc;
}

unsigned kh_cordic_cv(const kh_cordic_cfg *c, int64_t x, int64_t y, uint64_t *mag, int64_t *ang)
{
    unsigned st = KH_CORDIC_OK, j;
    const unsigned G = c->guard;
    int64_t X, Y, Z, M, A, R;

    *mag = 0;
    *ang = 0;
    if (!kh_fits_signed(x, c->width) || !kh_fits_signed(y, c->width))
        return KH_CORDIC_ERANGE;
    X = kh_shl(x, G);
    Y = kh_shl(y, G);
    Z = 0;
    if (X < 0) { /* quadrant pre-rotation by -+pi/2 into the right half-plane */
        int64_t t = X;
        if (Y >= 0) {
            X = Y;
            Y = -t;
            Z = c->pi_half_z;
        } else {
            X = -Y;
            Y = t;
            Z = -c->pi_half_z;
        }
    }
cv_iter:
    for (j = 0; j < KH_CORDIC_MAX_ITERS; j++) {
#pragma HLS UNROLL
        if (j < c->iters) {
            unsigned s = c->shift[j];
            int64_t xs = kh_asr(X, s), ys = kh_asr(Y, s);
            if (Y >= 0) {
                X += ys;
                Y -= xs;
                Z += c->atan[j];
            } else {
                X -= ys;
                Y += xs;
                Z -= c->atan[j];
            }
            kh_binomial(c, j, 0, &X, &Y, &st);
            KH_CHECK(st, Z, c->zw);
        }
    }
    M = kh_gain(c, X, &st);
    R = kh_round_shr(M, G, c->rounding);
    A = c->angle_guard ? kh_round_shr(Z, c->angle_guard, c->rounding) : Z;
    if (x == 0 && y == 0)
        A = 0; /* atan2(0, 0) := 0; the iterations alone would sum the whole atan table */
    if (!kh_fits_unsigned(R, c->out_width) || !kh_fits_signed(A, c->angle_frac + 3u))
        st |= KH_CORDIC_EINTERNAL;
    *mag = (uint64_t)R;
    *ang = A;
    return st;
}

unsigned kh_cordic_cr(const kh_cordic_cfg *c, int64_t x, int64_t y, int64_t theta,
                      int64_t *xo, int64_t *yo)
{
    unsigned st = KH_CORDIC_OK, j;
    const unsigned G = c->guard;
    int64_t X, Y, Z, RX, RY;

    *xo = 0;
    *yo = 0;
    if (!kh_fits_signed(x, c->width) || !kh_fits_signed(y, c->width) ||
        !kh_fits_signed(theta, c->angle_frac + 3u))
        return KH_CORDIC_ERANGE;
    X = kh_shl(x, G);
    Y = kh_shl(y, G);
    Z = kh_shl(theta, c->angle_guard);
    if (Z > c->pi_half_z) { /* pre-rotation by pi: the iterations then cover the rest */
        Z -= c->pi_z;
        X = -X;
        Y = -Y;
    } else if (Z < -c->pi_half_z) {
        Z += c->pi_z;
        X = -X;
        Y = -Y;
    }
cr_iter:
    for (j = 0; j < KH_CORDIC_MAX_ITERS; j++) {
#pragma HLS UNROLL
        if (j < c->iters) {
            unsigned s = c->shift[j];
            int64_t xs = kh_asr(X, s), ys = kh_asr(Y, s);
            if (Z >= 0) {
                X -= ys;
                Y += xs;
                Z -= c->atan[j];
            } else {
                X += ys;
                Y -= xs;
                Z += c->atan[j];
            }
            kh_binomial(c, j, 0, &X, &Y, &st);
            KH_CHECK(st, Z, c->zw);
        }
    }
    RX = kh_round_shr(kh_gain(c, X, &st), G, c->rounding);
    RY = kh_round_shr(kh_gain(c, Y, &st), G, c->rounding);
    if (!kh_fits_signed(RX, c->out_width) || !kh_fits_signed(RY, c->out_width))
        st |= KH_CORDIC_EINTERNAL;
    *xo = RX;
    *yo = RY;
    return st;
}

unsigned kh_cordic_hv(const kh_cordic_cfg *c, int64_t a, int64_t b, uint64_t *r)
{
    unsigned st = KH_CORDIC_OK, j, k;
    const unsigned G = c->guard, W = c->width;
    int64_t babs, u, v, vs, X, Y, R;

    *r = 0;
    if (!kh_fits_signed(a, W) || !kh_fits_signed(b, W))
        return KH_CORDIC_ERANGE;
    babs = b < 0 ? -b : b;
    if (a < babs)
        return KH_CORDIC_EDOMAIN;
    u = a + babs;
    v = a - babs;
    if (v == 0)
        return st; /* |b| = a: exactly 0 */
    /* range extension: scale v by 4^k so that v' / u lies in (1/4, 2); then
       (u + v')^2 - (u - v')^2 = 4 u v' = 4^(k+1) (a^2 - b^2) and |Y/X| < 3/5 < tanh(1.118) */
    k = (kh_bitlen_u64((uint64_t)u) - kh_bitlen_u64((uint64_t)v)) >> 1; /* (clz v - clz u) / 2 */
    vs = kh_shl(v, 2 * k);
    X = kh_shl(u + vs, G);
    Y = kh_shl(u - vs, G);
hv_iter:
    for (j = 0; j < KH_CORDIC_MAX_ITERS; j++) {
#pragma HLS UNROLL
        if (j < c->iters) {
            unsigned s = c->shift[j];
            int64_t xs = kh_asr(X, s), ys = kh_asr(Y, s);
            if (Y >= 0) {
                X -= ys;
                Y -= xs;
            } else {
                X += ys;
                Y += xs;
            }
            kh_binomial(c, j, 1, &X, &Y, &st);
        }
    }
    R = kh_round_shr(kh_gain(c, X, &st), G + 1 + k, c->rounding);
    if (!kh_fits_unsigned(R, c->out_width))
        st |= KH_CORDIC_EINTERNAL;
    *r = (uint64_t)R;
    return st;
}
