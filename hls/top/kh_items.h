/*
 * kh_items.h - one item of each kind of core, on the fields of its generated RTL's ports (C99 HLS
 * subset): the inputs decoded from their widths (two's complement for the signed ports), the C
 * model run, the results encoded into the output fields in port order. The HLS tops
 * (kh_top_body.h) and the driver's model backend (host/driver/kh_models.c) both run these, so
 * the two cannot disagree about what a port holds. The fields and their order are the generated
 * kh_layouts.h's (rtl_gen/layout.py, from which the ports are made too), for example
 *
 *   cordic  cv: x, y -> mag, ang;  cr: x, y, theta -> x, y;  hv: a, b -> r, ok
 *   biped   xr yr zr l1r l2r xl yl zl l1l l2l -> th1 .. th10, flags_r, flags_l
 *   dh      q0 .. -> px py pz r0 .. r8 oor oor_mask (dh_cfr: the CFR-CORDIC core, same ports)
 *   fp      a (, b) -> y;  fk5: q0 .. q4 -> p0 p1 p2 r0 .. r8 status;  fpdh: q0 .. -> the same
 */
#ifndef KH_ITEMS_H
#define KH_ITEMS_H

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

/* v in bits-bit two's complement (its low bits); and a field's value as a signed number */
static inline uint64_t kh_item_field(int64_t v, unsigned bits)
{
    return bits >= 64 ? (uint64_t)v : (uint64_t)v & (((uint64_t)1 << bits) - 1u);
}
static inline int64_t kh_item_signed(uint64_t f, unsigned bits)
{
    const uint64_t m = bits >= 64 ? ~(uint64_t)0 : ((uint64_t)1 << bits) - 1u;
    const uint64_t v = f & m;
    /* a negative value as -(its complement) - 1: no shift of a negative number, and no overflow
       at 64 bits (the complement is below 2^63) */
    return (v >> (bits - 1u)) & 1u ? -(int64_t)(~v & m) - 1 : (int64_t)v;
}

/* an item's words (the layout of the bus wrapper, rtl_gen/wrap/axi.py: each field in
   ceil(bits / 32) words, least significant first) to its n fields of the given widths, and back */
void kh_item_from_words(const uint8_t *bits, unsigned n, const uint32_t *w, uint64_t *f);
void kh_item_to_words(const uint8_t *bits, unsigned n, const uint64_t *f, uint32_t *w);

void kh_item_cordic(const kh_cordic_cfg *c, const uint64_t *in, uint64_t *out);
void kh_item_biped(const kh_biped_cfg *c, const uint64_t *in, uint64_t *out);
void kh_item_dh(const kh_dh_cfg *c, const uint64_t *in, uint64_t *out);
void kh_item_dh_cfr(const kh_dh_cfg *c, const kh_dh_cfr_cfg *x, const uint64_t *in, uint64_t *out);
/* op: 0 add, 1 sub, 2 mul, 3 sin, 4 cos, 5 atan */
void kh_item_fp(kh_fp_fmt f, unsigned op, const uint64_t *in, uint64_t *out);
void kh_item_fk5(const kh_fp_fk5_cfg *c, const uint64_t *in, uint64_t *out);
void kh_item_fpdh(const kh_fp_dh_cfg *c, const uint64_t *in, uint64_t *out);

#ifdef __cplusplus
}
#endif
#endif /* KH_ITEMS_H */
