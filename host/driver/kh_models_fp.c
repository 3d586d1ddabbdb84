/*
 * kh_models_fp.c - the model backend's items for the floating-point cores (kh_models.h); apart
 * from kh_models.c so that a fixed-point build (the bare-metal archive) leaves them out.
 */
#include "kh_items.h"
#include "kh_models.h"

void kh_model_fp(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_model_fp_ctx *x = (const kh_model_fp_ctx *)ctx;
    kh_item_fp(x->f, x->op, in, out);
}

void kh_model_fk5(const void *ctx, const uint64_t *in, uint64_t *out)
{
    kh_item_fk5((const kh_fp_fk5_cfg *)ctx, in, out);
}

void kh_model_fpdh(const void *ctx, const uint64_t *in, uint64_t *out)
{
    kh_item_fpdh((const kh_fp_dh_cfg *)ctx, in, out);
}
