/*
 * kh_biped_ik.c - biped leg IK kernel: exact integer geometry, one radicand shared by theta5 and
 * theta6, power-of-two normalisation before every CORDIC vectoring (C99, HLS subset).
 */
#include "kh_biped_ik.h"

#include "kh_isqrt.h"

/* x * 2^e for e >= 0, floor(x / 2^-e) for e < 0 */
static int64_t kh_scale2(int64_t x, int e)
{
    return e >= 0 ? kh_shl(x, (unsigned)e) : kh_asr(x, (unsigned)-e);
}

/* Angle of an integer vector (a, b) (not both 0), normalised so that max(|a|, |b|) lies in
   [2^(n-1), 2^n): the CORDIC then works at full precision whatever the vector's length. */
static unsigned kh_angle_int(const kh_biped_cfg *c, int64_t a, int64_t b, int64_t *ang)
{
    uint64_t m = (uint64_t)(a < 0 ? -a : a), mb = (uint64_t)(b < 0 ? -b : b), mag;
    int e;
    if (mb > m)
        m = mb;
    e = (int)c->norm_bits - (int)kh_bitlen_u64(m);
    return kh_cordic_cv(c->cv, kh_scale2(a, e), kh_scale2(b, e), &mag, ang);
}

/* Angle of (s, cc) or (cc, s) where s = sqrt(D) and the vector's length is below 2^mbits: both
   are scaled by 2^e, e = norm_bits - mbits, and s is the correctly rounded sqrt(D 4^e). */
static unsigned kh_angle_sqrt(const kh_biped_cfg *c, uint64_t dhi, uint64_t dlo, int64_t cc,
                              int mbits, int s_first, int64_t *ang)
{
    int e = (int)c->norm_bits - mbits;
    uint64_t rad, mag;
    int64_t s, cs;
    /* D <= mag2, so for e >= 0 D 4^e < 2^(2 norm_bits) <= 2^62 and D fits one word */
    rad = e >= 0 ? dlo << (2 * e) : kh_shr128(dhi, dlo, (unsigned)(-2 * e));
    s = (int64_t)kh_isqrt_u64_rn(rad);
    cs = kh_scale2(cc, e);
    return s_first ? kh_cordic_cv(c->cv, s, cs, &mag, ang) : kh_cordic_cv(c->cv, cs, s, &mag, ang);
}

unsigned kh_biped_leg(const kh_biped_cfg *c, const kh_ik_leg_in *in, kh_ik_leg_out *out)
{
    const int64_t x = in->x, y = in->y, z = in->z, l1 = in->l1, l2 = in->l2;
    int64_t q, L1, L2, c5, c6, A6, a1, a5, a6, ax;
    uint64_t dhi, dlo, mhi, mlo;
    unsigned st = 0, f = KH_IK_OK;
    int i;

ik_clear:
    for (i = 0; i < 3; i++) {
#pragma HLS UNROLL
        out->side[i] = 0;
        if (i < 2)
            out->front[i] = 0;
    }
    if (!kh_fits_signed(x, c->in_width) || !kh_fits_signed(y, c->in_width) ||
        !kh_fits_signed(z, c->in_width) || !kh_fits_unsigned(l1, c->len_width) ||
        !kh_fits_unsigned(l2, c->len_width)) {
        out->flags = KH_IK_OUT_OF_RANGE;
        return out->flags;
    }

    /* front view: theta1 = atan(-z / y) in [-pi/2, pi/2] = angle of (|y|, -z sgn y) */
    if (y == 0 && z == 0) {
        f |= KH_IK_FRONT_SINGULAR;
    } else {
        st |= kh_angle_int(c, y < 0 ? -y : y, y < 0 ? z : -z, &a1);
        out->front[0] = a1;
        out->front[1] = c->pi_q - a1;
    }

    /* side view, exact: reachable <=> q > 0 and |c6| <= A6 */
    q = x * x + z * z;
    L1 = l1 * l1;
    L2 = l2 * l2;
    c5 = q + L1 - L2;
    c6 = q - L1 - L2;
    A6 = 2 * l1 * l2;
    if (q == 0 || c6 > A6 || -c6 > A6) {
        f |= KH_IK_UNREACHABLE;
    } else if (l1 == 0 || l2 == 0) {
        f |= KH_IK_DEGENERATE;
    } else {
        /* D = (A6 - c6)(A6 + c6) = A6^2 - c6^2 = A5^2 - c5^2 (16 area^2 of the leg triangle) */
        kh_mul_u64((uint64_t)(A6 - c6), (uint64_t)(A6 + c6), &dhi, &dlo);
        /* theta6 = atan2(sqrt D, c6): the vector (c6, s) has length A6, and
           ceil(bitlen(A6^2) / 2) = bitlen(A6) */
        st |= kh_angle_sqrt(c, dhi, dlo, c6, (int)kh_bitlen_u64((uint64_t)A6), 0, &a6);
        /* theta5 = atan2(c5, sqrt D) - atan2(x, -z): (s, c5) has length^2 4 l1^2 q */
        kh_mul_u64((uint64_t)(4 * L1), (uint64_t)q, &mhi, &mlo);
        st |= kh_angle_sqrt(c, dhi, dlo, c5, (int)((kh_bitlen_u128(mhi, mlo) + 1) / 2), 1, &a5);
        st |= kh_angle_int(c, -z, x, &ax);
        out->side[0] = a5 - ax;
        out->side[1] = a6;
        out->side[2] = c->pi_q - out->side[0] - a6;
    }
    if (st != KH_CORDIC_OK)
        f |= KH_IK_EINTERNAL;
    out->flags = f;
    return f;
}

void kh_biped_ik(const kh_biped_cfg *c, const kh_ik_leg_in in[2], kh_ik_leg_out out[2])
{
    int leg;
ik_legs:
    for (leg = 0; leg < 2; leg++) {
#pragma HLS UNROLL
        kh_biped_leg(c, &in[leg], &out[leg]);
    }
}

int64_t kh_biped_seed_unit(const kh_biped_cfg *c, int64_t theta_q)
{
    /* |theta| < 8 rad: theta_q * 1e7 < 2^(angle_frac + 3) * 2^23.3 fits for angle_frac <= 36 */
    return kh_round_shr(theta_q * c->seed_unit, c->angle_frac, KH_ROUND_RNE);
}
