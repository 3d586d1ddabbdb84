/*
 * kh_items_fp.c - the floating-point cores' items (kh_items.h): the operators, seed 002's kernel
 * and the DH chain. Apart from kh_items.c so that a fixed-point build leaves them out.
 */
#include "kh_fp_trig.h"
#include "kh_items.h"
#include "kh_layouts.h"

void kh_item_fp(kh_fp_fmt f, unsigned op, const uint64_t *in, uint64_t *out)
{
    const uint64_t a = in[KH_FP2_IN_A], b = in[KH_FP2_IN_B]; /* b: two operands only */
    uint64_t y;
    switch (op) {
    case 0: y = kh_fp_add(f, a, b); break;
    case 1: y = kh_fp_sub(f, a, b); break;
    case 2: y = kh_fp_mul(f, a, b); break;
    case 3: y = kh_fp_sin(f, in[KH_FP1_IN_A]); break;
    case 4: y = kh_fp_cos(f, in[KH_FP1_IN_A]); break;
    default: y = kh_fp_atan(f, in[KH_FP1_IN_A]); break;
    }
    out[KH_FP2_OUT_Y] = y;
}

/* fk5's and fpdh's results are one layout (rtl_gen/layout.py) */
typedef char kh_fpdh_pose_is_fk5s[KH_FPDH_OUT_P(0) == KH_FK5_OUT_P(0) && KH_FPDH_OUT_R(0) == KH_FK5_OUT_R(0) &&
                                  KH_FPDH_OUT_STATUS == KH_FK5_OUT_STATUS ? 1 : -1];

static void pose_out(const uint64_t p[3], const uint64_t r[9], uint64_t *out)
{
    unsigned i;
position:
    for (i = 0; i < 3; i++) {
#pragma HLS UNROLL
        out[KH_FK5_OUT_P(i)] = p[i];
    }
rotation:
    for (i = 0; i < 9; i++) {
#pragma HLS UNROLL
        out[KH_FK5_OUT_R(i)] = r[i];
    }
}

void kh_item_fk5(const kh_fp_fk5_cfg *c, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    out[KH_FK5_OUT_STATUS] = kh_fp_fk5(c, in + KH_FK5_IN_Q(0), p, r);
    pose_out(p, r, out);
}

void kh_item_fpdh(const kh_fp_dh_cfg *c, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    out[KH_FPDH_OUT_STATUS] = kh_fp_dh(c, in + KH_FPDH_IN_Q(0), p, r) == KH_FP_DH_OK ? 0u : 1u;
    pose_out(p, r, out);
}
