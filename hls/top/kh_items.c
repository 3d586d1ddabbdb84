/*
 * kh_items.c - the fixed-point cores' items (kh_items.h); kh_items_fp.c has the floating-point ones.
 */
#include "kh_items.h"

#include "kh_layouts.h"

void kh_item_cordic(const kh_cordic_cfg *c, const uint64_t *in, uint64_t *out)
{
    const unsigned aw = c->angle_frac + 3u; /* Q3.angle_frac angles */
    /* x, y and a, b are the first two fields of every mode */
    const int64_t x = kh_item_signed(in[KH_CORDIC_CV_IN_X], c->width), y = kh_item_signed(in[KH_CORDIC_CV_IN_Y], c->width);
    if (c->mode == KH_CORDIC_CV) {
        uint64_t mag = 0;
        int64_t ang = 0;
        (void)kh_cordic_cv(c, x, y, &mag, &ang);
        out[KH_CORDIC_CV_OUT_MAG] = mag;
        out[KH_CORDIC_CV_OUT_ANG] = kh_item_field(ang, aw);
    } else if (c->mode == KH_CORDIC_CR) {
        int64_t xo = 0, yo = 0;
        (void)kh_cordic_cr(c, x, y, kh_item_signed(in[KH_CORDIC_CR_IN_THETA], aw), &xo, &yo);
        out[KH_CORDIC_CR_OUT_X] = kh_item_field(xo, c->out_width);
        out[KH_CORDIC_CR_OUT_Y] = kh_item_field(yo, c->out_width);
    } else {
        uint64_t r = 0;
        const unsigned st = kh_cordic_hv(c, x, y, &r);
        out[KH_CORDIC_HV_OUT_R] = r;
        out[KH_CORDIC_HV_OUT_OK] = (st & KH_CORDIC_EDOMAIN) ? 0u : 1u;
    }
}

void kh_item_biped(const kh_biped_cfg *c, const uint64_t *in, uint64_t *out)
{
    const unsigned ao = c->angle_frac + 4u; /* the RTL's angle ports */
    /* leg k's fields: the right leg's, k legs on (the layout lists the legs alike) */
    const unsigned leg_in = KH_BIPED_IN_XL - KH_BIPED_IN_XR;
    kh_ik_leg_in leg[2];
    kh_ik_leg_out r[2];
    unsigned k;
legs_in:
    for (k = 0; k < 2; k++) {
#pragma HLS UNROLL
        leg[k].x = (int32_t)kh_item_signed(in[KH_BIPED_IN_XR + leg_in * k], c->in_width);
        leg[k].y = (int32_t)kh_item_signed(in[KH_BIPED_IN_YR + leg_in * k], c->in_width);
        leg[k].z = (int32_t)kh_item_signed(in[KH_BIPED_IN_ZR + leg_in * k], c->in_width);
        leg[k].l1 = (int32_t)in[KH_BIPED_IN_L1R + leg_in * k]; /* lengths are unsigned */
        leg[k].l2 = (int32_t)in[KH_BIPED_IN_L2R + leg_in * k];
    }
    kh_biped_ik(c, leg, r);
    out[KH_BIPED_OUT_TH1] = kh_item_field(r[0].front[0], ao);
    out[KH_BIPED_OUT_TH2] = kh_item_field(r[0].front[1], ao);
    out[KH_BIPED_OUT_TH3] = kh_item_field(r[1].front[0], ao);
    out[KH_BIPED_OUT_TH4] = kh_item_field(r[1].front[1], ao);
sides_out:
    for (k = 0; k < 3; k++) {
#pragma HLS UNROLL
        out[KH_BIPED_OUT_TH5 + k] = kh_item_field(r[0].side[k], ao);
        out[KH_BIPED_OUT_TH8 + k] = kh_item_field(r[1].side[k], ao);
    }
    out[KH_BIPED_OUT_FLAGS_R] = r[0].flags & 0xfu;
    out[KH_BIPED_OUT_FLAGS_L] = r[1].flags & 0xfu;
}

static void dh_in(const kh_dh_cfg *c, const uint64_t *in, int64_t q[KH_DH_MAX_JOINTS])
{
    unsigned j;
joints_in:
    for (j = 0; j < KH_DH_MAX_JOINTS; j++) {
#pragma HLS UNROLL
        q[j] = j < c->n_joints ? kh_item_signed(in[KH_DH_IN_Q(j)], c->in_width) : 0;
    }
}

static void dh_out(const kh_dh_cfg *c, unsigned st, const int64_t p[3], const int64_t r[9], uint32_t oor,
                   uint64_t *out)
{
    unsigned i;
    out[KH_DH_OUT_PX] = kh_item_field(p[0], c->out_width);
    out[KH_DH_OUT_PY] = kh_item_field(p[1], c->out_width);
    out[KH_DH_OUT_PZ] = kh_item_field(p[2], c->out_width);
rotation_out:
    for (i = 0; i < 9; i++) {
#pragma HLS UNROLL
        out[KH_DH_OUT_R(i)] = kh_item_field(r[i], c->out_width);
    }
    out[KH_DH_OUT_OOR] = (st & KH_DH_OUT_OF_RANGE) ? 1u : 0u;
    out[KH_DH_OUT_OOR_MASK] = oor;
}

void kh_item_dh(const kh_dh_cfg *c, const uint64_t *in, uint64_t *out)
{
    int64_t q[KH_DH_MAX_JOINTS], p[3], r[9];
    uint32_t oor = 0;
    unsigned st;
    dh_in(c, in, q);
    st = kh_dh_fk(c, q, p, r, &oor); /* before dh_out reads oor */
    dh_out(c, st, p, r, oor, out);
}

void kh_item_dh_cfr(const kh_dh_cfg *c, const kh_dh_cfr_cfg *x, const uint64_t *in, uint64_t *out)
{
    int64_t q[KH_DH_MAX_JOINTS], p[3], r[9];
    uint32_t oor = 0;
    unsigned st;
    dh_in(c, in, q);
    st = kh_dh_fk_cfr(c, x, q, p, r, &oor);
    dh_out(c, st, p, r, oor, out);
}

void kh_item_from_words(const uint8_t *bits, unsigned n, const uint32_t *w, uint64_t *f)
{
    unsigned k, wi = 0;
fields_in:
    for (k = 0; k < KH_ITEM_MAX_FIELDS; k++) {
#pragma HLS UNROLL
        if (k < n) {
            f[k] = bits[k] > 32u ? (uint64_t)w[wi] | (uint64_t)w[wi + 1u] << 32 : (uint64_t)w[wi];
            /* the ports take a field's low bits: the high bits of its last word are dropped */
            f[k] = kh_item_field((int64_t)f[k], bits[k]);
            wi += bits[k] > 32u ? 2u : 1u;
        }
    }
}

void kh_item_to_words(const uint8_t *bits, unsigned n, const uint64_t *f, uint32_t *w)
{
    unsigned k, wi = 0;
fields_out:
    for (k = 0; k < KH_ITEM_MAX_FIELDS; k++) {
#pragma HLS UNROLL
        if (k < n) {
            w[wi] = (uint32_t)f[k];
            if (bits[k] > 32u) w[wi + 1u] = (uint32_t)(f[k] >> 32);
            wi += bits[k] > 32u ? 2u : 1u;
        }
    }
}
