/*
 * kh_kernels.c - the batch engine and the fixed-point kernels' typed batches (kh_kernels.h).
 * The field order is kh_items.h's (the ports'); the layouts are written from the configuration
 * here and checked against every generated kh_axi_<x>.h by tests/driver/test_kernels.cpp.
 */
#include "kh_kernels.h"

int kh_same_layout(const kh_core *a, const kh_core *b)
{
    unsigned i;
    if (!a || !b || a->n_in != b->n_in || a->n_out != b->n_out) return KH_E_ARG;
    for (i = 0; i < a->n_in; i++)
        if (a->in_bits[i] != b->in_bits[i]) return KH_E_ARG;
    for (i = 0; i < a->n_out; i++)
        if (a->out_bits[i] != b->out_bits[i]) return KH_E_ARG;
    return KH_OK;
}

int kh_run_fields(kh_dev *d, uint32_t n, kh_put_fn put, kh_take_fn take, void *ctx, uint32_t timeout_us)
{
    uint32_t in[KH_CHUNK * KH_MAX_WORDS], out[KH_CHUNK * KH_MAX_WORDS];
    uint64_t f[KH_MAX_FIELDS];
    uint32_t i, k;
    int e;
    if (!d || !d->core || !put || !take) return KH_E_ARG;
    /* every item first: a bad one is reported before anything runs */
    for (i = 0; i < n; i++) {
        if ((e = put(ctx, i, f)) != 0) return e;
        if ((e = kh_pack(d->core->in_bits, d->core->n_in, f, in)) != 0) return e;
    }
    for (i = 0; i < n; i += k) {
        const uint32_t m = n - i < KH_CHUNK ? n - i : KH_CHUNK;
        for (k = 0; k < m; k++) {
            if ((e = put(ctx, i + k, f)) != 0) return e;
            if ((e = kh_pack(d->core->in_bits, d->core->n_in, f, in + k * d->in_words)) != 0) return e;
        }
        if ((e = kh_run(d, in, m, out, timeout_us)) != 0) return e;
        for (k = 0; k < m; k++) {
            if ((e = kh_unpack(d->core->out_bits, d->core->n_out, out + k * d->out_words, f)) != 0) return e;
            take(ctx, i + k, f);
        }
    }
    return KH_OK;
}

static void layout(kh_core *c, const char *name, unsigned n_in, unsigned in_bits, unsigned n_out,
                   unsigned out_bits)
{
    unsigned i;
    c->name = name;
    c->id = 0;
    c->n_in = (uint8_t)n_in;
    c->n_out = (uint8_t)n_out;
    for (i = 0; i < KH_MAX_FIELDS; i++) {
        c->in_bits[i] = (uint8_t)(i < n_in ? in_bits : 0u);
        c->out_bits[i] = (uint8_t)(i < n_out ? out_bits : 0u);
    }
}

/* ---- biped ---------------------------------------------------------------------------------- */

void kh_core_biped(kh_core *c, const kh_biped_cfg *cfg)
{
    unsigned k;
    layout(c, "biped", 10, cfg->in_width, 12, cfg->angle_frac + 4u); /* the ports' Q3.angle_frac */
    for (k = 0; k < 2; k++) c->in_bits[5 * k + 3] = c->in_bits[5 * k + 4] = cfg->len_width;
    c->out_bits[10] = c->out_bits[11] = 4; /* the flags without EINTERNAL (never expected) */
    c->model = kh_model_biped;
    c->model_ctx = cfg;
}

typedef struct {
    const kh_biped_cfg *c;
    const kh_ik_leg_in (*in)[2];
    kh_ik_leg_out (*out)[2];
} biped_job;

static uint64_t unsigned_field(int64_t v, unsigned bits, int *ok)
{
    if (v < 0 || (bits < 63 && v >= (int64_t)1 << bits)) *ok = 0;
    return (uint64_t)v;
}

static int biped_put(void *ctx, uint32_t i, uint64_t *f)
{
    const biped_job *j = (const biped_job *)ctx;
    unsigned k;
    int ok = 1, fits;
    for (k = 0; k < 2; k++) {
        const kh_ik_leg_in *l = &j->in[i][k];
        f[5 * k] = kh_field_of(l->x, j->c->in_width, &fits), ok &= fits;
        f[5 * k + 1] = kh_field_of(l->y, j->c->in_width, &fits), ok &= fits;
        f[5 * k + 2] = kh_field_of(l->z, j->c->in_width, &fits), ok &= fits;
        f[5 * k + 3] = unsigned_field(l->l1, j->c->len_width, &ok);
        f[5 * k + 4] = unsigned_field(l->l2, j->c->len_width, &ok);
    }
    return ok ? KH_OK : KH_E_RANGE;
}

static void biped_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const biped_job *j = (const biped_job *)ctx;
    const unsigned ao = j->c->angle_frac + 4u;
    unsigned k;
    for (k = 0; k < 2; k++) {
        kh_ik_leg_out *o = &j->out[i][k];
        o->front[0] = kh_signed_of(f[2 * k], ao);
        o->front[1] = kh_signed_of(f[2 * k + 1], ao);
        o->side[0] = kh_signed_of(f[4 + 3 * k], ao);
        o->side[1] = kh_signed_of(f[5 + 3 * k], ao);
        o->side[2] = kh_signed_of(f[6 + 3 * k], ao);
        o->flags = (unsigned)f[10 + k];
    }
}

int kh_biped_fx(kh_dev *d, const kh_biped_cfg *cfg, const kh_ik_leg_in (*in)[2], uint32_t n,
                kh_ik_leg_out (*out)[2], uint32_t timeout_us)
{
    kh_core want;
    biped_job j;
    if (!d || !cfg || (n && (!in || !out))) return KH_E_ARG;
    kh_core_biped(&want, cfg);
    if (kh_same_layout(d->core, &want)) return KH_E_ARG;
    j.c = cfg, j.in = in, j.out = out;
    return kh_run_fields(d, n, biped_put, biped_take, &j, timeout_us);
}

/* ---- DH ------------------------------------------------------------------------------------- */

void kh_core_dh(kh_core *c, const kh_dh_cfg *cfg)
{
    layout(c, "dh", cfg->n_joints, cfg->in_width, 14, cfg->out_width);
    c->out_bits[12] = 1;             /* oor */
    c->out_bits[13] = cfg->n_joints; /* oor_mask */
    c->model = kh_model_dh;
    c->model_ctx = cfg;
}

void kh_core_dh_cfr(kh_core *c, const kh_model_dh_cfr_ctx *x)
{
    kh_core_dh(c, x->dh);
    c->name = "dh_cfr";
    c->model = kh_model_dh_cfr;
    c->model_ctx = x;
}

typedef struct {
    const kh_dh_cfg *c;
    const int64_t (*q)[KH_DH_MAX_JOINTS];
    kh_dh_pose_fx *out;
} dh_job;

static int dh_put(void *ctx, uint32_t i, uint64_t *f)
{
    const dh_job *j = (const dh_job *)ctx;
    unsigned k;
    int ok = 1, fits;
    for (k = 0; k < j->c->n_joints; k++) f[k] = kh_field_of(j->q[i][k], j->c->in_width, &fits), ok &= fits;
    return ok ? KH_OK : KH_E_RANGE;
}

static void dh_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const dh_job *j = (const dh_job *)ctx;
    kh_dh_pose_fx *o = &j->out[i];
    unsigned k;
    for (k = 0; k < 3; k++) o->p[k] = kh_signed_of(f[k], j->c->out_width);
    for (k = 0; k < 9; k++) o->r[k] = kh_signed_of(f[3 + k], j->c->out_width);
    o->status = f[12] ? KH_DH_OUT_OF_RANGE : KH_DH_OK;
    o->oor_joints = (uint32_t)f[13];
}

int kh_dh_fx(kh_dev *d, const kh_dh_cfg *cfg, const int64_t (*q)[KH_DH_MAX_JOINTS], uint32_t n,
             kh_dh_pose_fx *out, uint32_t timeout_us)
{
    kh_core want;
    dh_job j;
    if (!d || !cfg || (n && (!q || !out))) return KH_E_ARG;
    kh_core_dh(&want, cfg);
    if (kh_same_layout(d->core, &want)) return KH_E_ARG;
    j.c = cfg, j.q = q, j.out = out;
    return kh_run_fields(d, n, dh_put, dh_take, &j, timeout_us);
}
