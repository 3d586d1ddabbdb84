/*
 * kh_models.c - one item of each fixed-point core through its C model (kh_models.h), fields in
 * and out as the generated RTL's ports carry them; the floating-point cores are kh_models_fp.c's.
 */
#include "kh_models.h"

#include "kinhls.h"

static uint64_t enc(int64_t v, unsigned bits) { return kh_field_of(v, bits, 0); }
static int64_t dec(uint64_t f, unsigned bits) { return kh_signed_of(f, bits); }

void kh_model_cordic(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_cordic_cfg *c = (const kh_cordic_cfg *)ctx;
    const unsigned aw = c->angle_frac + 3u; /* Q3.angle_frac angles */
    const int64_t x = dec(in[0], c->width), y = dec(in[1], c->width);
    if (c->mode == KH_CORDIC_CV) {
        uint64_t mag = 0;
        int64_t ang = 0;
        (void)kh_cordic_cv(c, x, y, &mag, &ang);
        out[0] = mag;
        out[1] = enc(ang, aw);
    } else if (c->mode == KH_CORDIC_CR) {
        int64_t xo = 0, yo = 0;
        (void)kh_cordic_cr(c, x, y, dec(in[2], aw), &xo, &yo);
        out[0] = enc(xo, c->out_width);
        out[1] = enc(yo, c->out_width);
    } else {
        uint64_t r = 0;
        const unsigned st = kh_cordic_hv(c, x, y, &r);
        out[0] = r;
        out[1] = (st & KH_CORDIC_EDOMAIN) ? 0u : 1u;
    }
}

void kh_model_biped(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_biped_cfg *c = (const kh_biped_cfg *)ctx;
    const unsigned ao = c->angle_frac + 4u; /* the RTL's angle ports */
    kh_ik_leg_in leg[2];
    kh_ik_leg_out r[2];
    unsigned k;
    for (k = 0; k < 2; k++) {
        const uint64_t *f = in + 5u * k;
        leg[k].x = (int32_t)dec(f[0], c->in_width);
        leg[k].y = (int32_t)dec(f[1], c->in_width);
        leg[k].z = (int32_t)dec(f[2], c->in_width);
        leg[k].l1 = (int32_t)f[3]; /* lengths are unsigned */
        leg[k].l2 = (int32_t)f[4];
    }
    kh_biped_ik(c, leg, r);
    out[0] = enc(r[0].front[0], ao), out[1] = enc(r[0].front[1], ao);
    out[2] = enc(r[1].front[0], ao), out[3] = enc(r[1].front[1], ao);
    for (k = 0; k < 3; k++) {
        out[4 + k] = enc(r[0].side[k], ao);
        out[7 + k] = enc(r[1].side[k], ao);
    }
    out[10] = r[0].flags & 0xfu;
    out[11] = r[1].flags & 0xfu;
}

static void dh_out(const kh_dh_cfg *c, unsigned st, const int64_t p[3], const int64_t r[9], uint32_t oor,
                   uint64_t *out)
{
    unsigned i;
    for (i = 0; i < 3; i++) out[i] = enc(p[i], c->out_width);
    for (i = 0; i < 9; i++) out[3 + i] = enc(r[i], c->out_width);
    out[12] = (st & KH_DH_OUT_OF_RANGE) ? 1u : 0u;
    out[13] = oor;
}

void kh_model_dh(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_dh_cfg *c = (const kh_dh_cfg *)ctx;
    int64_t q[KH_DH_MAX_JOINTS] = {0}, p[3], r[9];
    uint32_t oor = 0;
    unsigned j, st;
    for (j = 0; j < c->n_joints; j++) q[j] = dec(in[j], c->in_width);
    st = kh_dh_fk(c, q, p, r, &oor); /* before dh_out reads oor */
    dh_out(c, st, p, r, oor, out);
}

void kh_model_dh_cfr(const void *ctx, const uint64_t *in, uint64_t *out)
{
    const kh_model_dh_cfr_ctx *x = (const kh_model_dh_cfr_ctx *)ctx;
    int64_t q[KH_DH_MAX_JOINTS] = {0}, p[3], r[9];
    uint32_t oor = 0;
    unsigned j, st;
    for (j = 0; j < x->dh->n_joints; j++) q[j] = dec(in[j], x->dh->in_width);
    st = kh_dh_fk_cfr(x->dh, x->cfr, q, p, r, &oor);
    dh_out(x->dh, st, p, r, oor, out);
}
