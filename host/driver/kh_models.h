/*
 * kh_models.h - the C models of one item, on the raw fields of a core's ports (kinhls.h kh_core):
 * what the model backend runs, and what the bus backends are checked against. Each takes its
 * configuration (the generated header's) as ctx; inputs are decoded from their field widths
 * (two's complement for signed ports) and results encoded into the output fields in port order.
 */
#ifndef KH_MODELS_H
#define KH_MODELS_H

#include <stdint.h>

#include "kh_biped_ik.h"
#include "kh_cordic.h"
#include "kh_dh_fk.h"
#include "kh_dh_fk_cfr.h"
#include "kh_fp.h"
#include "kh_fp_dh.h"
#include "kh_fp_fk5.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ctx: const kh_cordic_cfg * (its mode: cv x, y -> mag, ang; cr x, y, theta -> x, y; hv a, b -> r, ok) */
void kh_model_cordic(const void *ctx, const uint64_t *in, uint64_t *out);
/* ctx: const kh_biped_cfg *: xr yr zr l1r l2r xl yl zl l1l l2l -> th1..th10, flags_r, flags_l */
void kh_model_biped(const void *ctx, const uint64_t *in, uint64_t *out);
/* ctx: const kh_dh_cfg *: q0.. -> px py pz r0..r8 oor oor_mask */
void kh_model_dh(const void *ctx, const uint64_t *in, uint64_t *out);
typedef struct {
    const kh_dh_cfg *dh;
    const kh_dh_cfr_cfg *cfr;
} kh_model_dh_cfr_ctx;
/* ctx: const kh_model_dh_cfr_ctx *: the CFR-CORDIC core, same ports as kh_model_dh */
void kh_model_dh_cfr(const void *ctx, const uint64_t *in, uint64_t *out);
typedef struct {
    kh_fp_fmt f;
    unsigned op; /* 0 add, 1 sub, 2 mul, 3 sin, 4 cos, 5 atan */
} kh_model_fp_ctx;
/* ctx: const kh_model_fp_ctx *: a (, b) -> y */
void kh_model_fp(const void *ctx, const uint64_t *in, uint64_t *out);
/* ctx: const kh_fp_fk5_cfg *: q0..q4 -> p0 p1 p2 r0..r8 status */
void kh_model_fk5(const void *ctx, const uint64_t *in, uint64_t *out);
/* ctx: const kh_fp_dh_cfg *: q0.. -> p0 p1 p2 r0..r8 status */
void kh_model_fpdh(const void *ctx, const uint64_t *in, uint64_t *out);

#ifdef __cplusplus
}
#endif
#endif /* KH_MODELS_H */
