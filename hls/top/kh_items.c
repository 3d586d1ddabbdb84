/*
 * kh_items.c - the fixed-point cores' items (kh_items.h); kh_items_fp.c has the floating-point ones.
 */
#include "kh_items.h"

void kh_item_cordic(const kh_cordic_cfg *c, const uint64_t *in, uint64_t *out)
{
    const unsigned aw = c->angle_frac + 3u; /* Q3.angle_frac angles */
    const int64_t x = kh_item_signed(in[0], c->width), y = kh_item_signed(in[1], c->width);
    if (c->mode == KH_CORDIC_CV) {
        uint64_t mag = 0;
        int64_t ang = 0;
        (void)kh_cordic_cv(c, x, y, &mag, &ang);
        out[0] = mag;
        out[1] = kh_item_field(ang, aw);
    } else if (c->mode == KH_CORDIC_CR) {
        int64_t xo = 0, yo = 0;
        (void)kh_cordic_cr(c, x, y, kh_item_signed(in[2], aw), &xo, &yo);
        out[0] = kh_item_field(xo, c->out_width);
        out[1] = kh_item_field(yo, c->out_width);
    } else {
        uint64_t r = 0;
        const unsigned st = kh_cordic_hv(c, x, y, &r);
        out[0] = r;
        out[1] = (st & KH_CORDIC_EDOMAIN) ? 0u : 1u;
    }
}

void kh_item_biped(const kh_biped_cfg *c, const uint64_t *in, uint64_t *out)
{
    const unsigned ao = c->angle_frac + 4u; /* the RTL's angle ports */
    kh_ik_leg_in leg[2];
    kh_ik_leg_out r[2];
    unsigned k;
legs_in:
    for (k = 0; k < 2; k++) {
#pragma HLS UNROLL
        leg[k].x = (int32_t)kh_item_signed(in[5u * k], c->in_width);
        leg[k].y = (int32_t)kh_item_signed(in[5u * k + 1u], c->in_width);
        leg[k].z = (int32_t)kh_item_signed(in[5u * k + 2u], c->in_width);
        leg[k].l1 = (int32_t)in[5u * k + 3u]; /* lengths are unsigned */
        leg[k].l2 = (int32_t)in[5u * k + 4u];
    }
    kh_biped_ik(c, leg, r);
    out[0] = kh_item_field(r[0].front[0], ao);
    out[1] = kh_item_field(r[0].front[1], ao);
    out[2] = kh_item_field(r[1].front[0], ao);
    out[3] = kh_item_field(r[1].front[1], ao);
sides_out:
    for (k = 0; k < 3; k++) {
#pragma HLS UNROLL
        out[4 + k] = kh_item_field(r[0].side[k], ao);
        out[7 + k] = kh_item_field(r[1].side[k], ao);
    }
    out[10] = r[0].flags & 0xfu;
    out[11] = r[1].flags & 0xfu;
}

static void dh_in(const kh_dh_cfg *c, const uint64_t *in, int64_t q[KH_DH_MAX_JOINTS])
{
    unsigned j;
joints_in:
    for (j = 0; j < KH_DH_MAX_JOINTS; j++) {
#pragma HLS UNROLL
        q[j] = j < c->n_joints ? kh_item_signed(in[j], c->in_width) : 0;
    }
}

static void dh_out(const kh_dh_cfg *c, unsigned st, const int64_t p[3], const int64_t r[9], uint32_t oor,
                   uint64_t *out)
{
    unsigned i;
pose_out:
    for (i = 0; i < 12; i++) {
#pragma HLS UNROLL
        out[i] = kh_item_field(i < 3 ? p[i] : r[i - 3], c->out_width);
    }
    out[12] = (st & KH_DH_OUT_OF_RANGE) ? 1u : 0u;
    out[13] = oor;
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
