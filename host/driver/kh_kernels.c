/*
 * kh_kernels.c - the batch engine and the fixed-point kernels' typed batches (kh_kernels.h).
 * The field order and widths are kh_layouts.h's (generated with the ports, rtl_gen/layout.py),
 * checked against every generated kh_axi_<x>.h by tests/driver/test_kernels.cpp.
 */
#include "kh_kernels.h"

#include "kh_layouts.h"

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

void kh_core_init(kh_core *c, const char *name, void (*model)(const void *, const uint64_t *, uint64_t *),
                  const void *model_ctx)
{
    unsigned i;
    c->name = name;
    c->id = 0;
    c->n_in = c->n_out = 0;
    for (i = 0; i < KH_MAX_FIELDS; i++) c->in_bits[i] = c->out_bits[i] = 0;
    c->model = model;
    c->model_ctx = model_ctx;
}

/* ---- biped ---------------------------------------------------------------------------------- */

void kh_core_biped(kh_core *c, const kh_biped_cfg *cfg)
{
    kh_core_init(c, "biped", kh_model_biped, cfg);
    kh_biped_layout(cfg, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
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
    const unsigned leg = KH_BIPED_IN_XL - KH_BIPED_IN_XR; /* leg k's fields: the right leg's, k legs on */
    unsigned k;
    int ok = 1, fits;
    for (k = 0; k < 2; k++) {
        const kh_ik_leg_in *l = &j->in[i][k];
        f[KH_BIPED_IN_XR + leg * k] = kh_field_of(l->x, j->c->in_width, &fits), ok &= fits;
        f[KH_BIPED_IN_YR + leg * k] = kh_field_of(l->y, j->c->in_width, &fits), ok &= fits;
        f[KH_BIPED_IN_ZR + leg * k] = kh_field_of(l->z, j->c->in_width, &fits), ok &= fits;
        f[KH_BIPED_IN_L1R + leg * k] = unsigned_field(l->l1, j->c->len_width, &ok);
        f[KH_BIPED_IN_L2R + leg * k] = unsigned_field(l->l2, j->c->len_width, &ok);
    }
    return ok ? KH_OK : KH_E_RANGE;
}

static void biped_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const biped_job *j = (const biped_job *)ctx;
    const unsigned ao = j->c->angle_frac + 4u;
    unsigned k;
    /* the right leg's angles are theta1, theta2 (front), theta5..7 (side); the left leg's the next */
    const unsigned front = KH_BIPED_OUT_TH3 - KH_BIPED_OUT_TH1, side = KH_BIPED_OUT_TH8 - KH_BIPED_OUT_TH5;
    for (k = 0; k < 2; k++) {
        kh_ik_leg_out *o = &j->out[i][k];
        o->front[0] = kh_signed_of(f[KH_BIPED_OUT_TH1 + front * k], ao);
        o->front[1] = kh_signed_of(f[KH_BIPED_OUT_TH2 + front * k], ao);
        o->side[0] = kh_signed_of(f[KH_BIPED_OUT_TH5 + side * k], ao);
        o->side[1] = kh_signed_of(f[KH_BIPED_OUT_TH6 + side * k], ao);
        o->side[2] = kh_signed_of(f[KH_BIPED_OUT_TH7 + side * k], ao);
        o->flags = (unsigned)f[k ? KH_BIPED_OUT_FLAGS_L : KH_BIPED_OUT_FLAGS_R];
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
    kh_core_init(c, "dh", kh_model_dh, cfg);
    kh_dh_layout(cfg, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
}

void kh_core_dh_cfr(kh_core *c, const kh_model_dh_cfr_ctx *x)
{
    kh_core_init(c, "dh_cfr", kh_model_dh_cfr, x);
    kh_dh_layout(x->dh, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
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
    for (k = 0; k < j->c->n_joints; k++) f[KH_DH_IN_Q(k)] = kh_field_of(j->q[i][k], j->c->in_width, &fits), ok &= fits;
    return ok ? KH_OK : KH_E_RANGE;
}

static void dh_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const dh_job *j = (const dh_job *)ctx;
    kh_dh_pose_fx *o = &j->out[i];
    unsigned k;
    o->p[0] = kh_signed_of(f[KH_DH_OUT_PX], j->c->out_width);
    o->p[1] = kh_signed_of(f[KH_DH_OUT_PY], j->c->out_width);
    o->p[2] = kh_signed_of(f[KH_DH_OUT_PZ], j->c->out_width);
    for (k = 0; k < 9; k++) o->r[k] = kh_signed_of(f[KH_DH_OUT_R(k)], j->c->out_width);
    o->status = f[KH_DH_OUT_OOR] ? KH_DH_OUT_OF_RANGE : KH_DH_OK;
    o->oor_joints = (uint32_t)f[KH_DH_OUT_OOR_MASK];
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
