/*
 * kh_items_fp.c - the floating-point cores' items (kh_items.h): the operators, seed 002's kernel
 * and the DH chain. Apart from kh_items.c so that a fixed-point build leaves them out.
 */
#include "kh_fp_trig.h"
#include "kh_items.h"

void kh_item_fp(kh_fp_fmt f, unsigned op, const uint64_t *in, uint64_t *out)
{
    switch (op) {
    case 0: out[0] = kh_fp_add(f, in[0], in[1]); break;
    case 1: out[0] = kh_fp_sub(f, in[0], in[1]); break;
    case 2: out[0] = kh_fp_mul(f, in[0], in[1]); break;
    case 3: out[0] = kh_fp_sin(f, in[0]); break;
    case 4: out[0] = kh_fp_cos(f, in[0]); break;
    default: out[0] = kh_fp_atan(f, in[0]); break;
    }
}

static void pose_out(const uint64_t p[3], const uint64_t r[9], uint64_t *out)
{
    unsigned i;
pose:
    for (i = 0; i < 12; i++) {
#pragma HLS UNROLL
        out[i] = i < 3 ? p[i] : r[i - 3];
    }
}

void kh_item_fk5(const kh_fp_fk5_cfg *c, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    out[12] = kh_fp_fk5(c, in, p, r);
    pose_out(p, r, out);
}

void kh_item_fpdh(const kh_fp_dh_cfg *c, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    out[12] = kh_fp_dh(c, in, p, r) == KH_FP_DH_OK ? 0u : 1u;
    pose_out(p, r, out);
}
