/*
 * kh_models.c - the model backend's items for the fixed-point cores (kh_models.h): the HLS items
 * (hls/top/kh_items.h) behind the driver's context pointer.
 */
#include "kh_models.h"

#include "kh_items.h"

void kh_model_cordic(const void *ctx, const uint64_t *in, uint64_t *out)
{
    kh_item_cordic((const kh_cordic_cfg *)ctx, in, out);
}

void kh_model_biped(const void *ctx, const uint64_t *in, uint64_t *out)
{
    kh_item_biped((const kh_biped_cfg *)ctx, in, out);
}

void kh_model_dh(const void *ctx, const uint64_t *in, uint64_t *out) { kh_item_dh((const kh_dh_cfg *)ctx, in, out); }

void kh_model_dh_cfr(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_model_dh_cfr_ctx *x = (const kh_model_dh_cfr_ctx *)ctx;
    kh_item_dh_cfr(x->dh, x->cfr, in, out);
}
