/*
 * kh_models_fp.c - the floating-point cores' items (kh_models.h): the soft floating point's
 * operators, seed 002's kernel and the floating-point DH chain. Apart from kh_models.c so that a
 * fixed-point build (the bare-metal archive) leaves them out.
 */
#include "kh_fp_trig.h"
#include "kh_models.h"

void kh_model_fp(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_model_fp_ctx *x = (const kh_model_fp_ctx *)ctx;
    switch (x->op) {
    case 0: out[0] = kh_fp_add(x->f, in[0], in[1]); break;
    case 1: out[0] = kh_fp_sub(x->f, in[0], in[1]); break;
    case 2: out[0] = kh_fp_mul(x->f, in[0], in[1]); break;
    case 3: out[0] = kh_fp_sin(x->f, in[0]); break;
    case 4: out[0] = kh_fp_cos(x->f, in[0]); break;
    default: out[0] = kh_fp_atan(x->f, in[0]); break;
    }
}

void kh_model_fk5(const void *ctx, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    unsigned i;
    out[12] = kh_fp_fk5((const kh_fp_fk5_cfg *)ctx, in, p, r);
    for (i = 0; i < 3; i++) out[i] = p[i];
    for (i = 0; i < 9; i++) out[3 + i] = r[i];
}

void kh_model_fpdh(const void *ctx, const uint64_t *in, uint64_t *out)
{
    uint64_t p[3], r[9];
    unsigned i;
    out[12] = kh_fp_dh((const kh_fp_dh_cfg *)ctx, in, p, r) == KH_FP_DH_OK ? 0u : 1u;
    for (i = 0; i < 3; i++) out[i] = p[i];
    for (i = 0; i < 9; i++) out[3 + i] = r[i];
}
