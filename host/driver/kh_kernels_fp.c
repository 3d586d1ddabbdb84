/*
 * kh_kernels_fp.c - the floating-point kernels' typed batches (kh_kernels.h), on bit patterns;
 * apart from kh_kernels.c so that the bare-metal archive leaves them out with their models.
 */
#include "kh_kernels.h"

static unsigned width_of(kh_fp_fmt f) { return 1u + f.e + f.m; }

void kh_core_fp(kh_core *c, const kh_model_fp_ctx *x)
{
    unsigned i;
    const unsigned w = width_of(x->f), n_in = x->op < 3 ? 2u : 1u; /* add, sub, mul take two */
    c->name = "fp";
    c->id = 0;
    c->n_in = (uint8_t)n_in;
    c->n_out = 1;
    for (i = 0; i < KH_MAX_FIELDS; i++) {
        c->in_bits[i] = (uint8_t)(i < n_in ? w : 0u);
        c->out_bits[i] = (uint8_t)(i < 1 ? w : 0u);
    }
    c->model = kh_model_fp;
    c->model_ctx = x;
}

/* q0.. -> p0 p1 p2 r0..r8 status: the kernels' ports (kh_items.h) */
static void pose_layout(kh_core *c, const char *name, unsigned n_joints, unsigned w)
{
    unsigned i;
    c->name = name;
    c->id = 0;
    c->n_in = (uint8_t)n_joints;
    c->n_out = 13;
    for (i = 0; i < KH_MAX_FIELDS; i++) {
        c->in_bits[i] = (uint8_t)(i < n_joints ? w : 0u);
        c->out_bits[i] = (uint8_t)(i < 12 ? w : i == 12 ? 1u : 0u);
    }
}

void kh_core_fk5(kh_core *c, const kh_fp_fk5_cfg *cfg)
{
    pose_layout(c, "fk5", 5, width_of(cfg->f));
    c->model = kh_model_fk5;
    c->model_ctx = cfg;
}

void kh_core_fpdh(kh_core *c, const kh_fp_dh_cfg *cfg)
{
    pose_layout(c, "fpdh", cfg->n_joints, width_of(cfg->f));
    c->model = kh_model_fpdh;
    c->model_ctx = cfg;
}

/* rows of bit patterns in (row stride `stride` values), each below 2^w; out: one value per row
   or one pose per row */
typedef struct {
    const uint64_t *in;
    unsigned stride, n_in;
    uint64_t *y;
    kh_fp_pose_fx *pose;
} fp_job;

static int fp_put(void *ctx, uint32_t i, uint64_t *f)
{
    const fp_job *j = (const fp_job *)ctx;
    unsigned k;
    for (k = 0; k < j->n_in; k++) f[k] = j->in[(uint64_t)i * j->stride + k];
    return KH_OK; /* kh_pack refuses a pattern wider than the format */
}

void kh_fp_pose_of(const uint64_t *fields, kh_fp_pose_fx *x)
{
    unsigned k;
    for (k = 0; k < 3; k++) x->p[k] = fields[k];
    for (k = 0; k < 9; k++) x->r[k] = fields[3 + k];
    x->status = (unsigned)fields[12];
}

static void fp_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const fp_job *j = (const fp_job *)ctx;
    if (j->y)
        j->y[i] = f[0];
    else
        kh_fp_pose_of(f, &j->pose[i]);
}

static int fp_run(kh_dev *d, const kh_core *want, const uint64_t *in, unsigned stride, uint32_t n, uint64_t *y,
                  kh_fp_pose_fx *pose, uint32_t timeout_us)
{
    fp_job j;
    if (!d || (n && (!in || (!y && !pose)))) return KH_E_ARG;
    if (kh_same_layout(d->core, want)) return KH_E_ARG;
    j.in = in, j.stride = stride, j.n_in = want->n_in, j.y = y, j.pose = pose;
    return kh_run_fields(d, n, fp_put, fp_take, &j, timeout_us);
}

int kh_fp_op_fx(kh_dev *d, const kh_model_fp_ctx *x, const uint64_t (*ab)[2], uint32_t n, uint64_t *y,
                uint32_t timeout_us)
{
    kh_core want;
    if (!x) return KH_E_ARG;
    kh_core_fp(&want, x);
    return fp_run(d, &want, ab ? ab[0] : 0, 2, n, y, 0, timeout_us);
}

int kh_fk5_fx(kh_dev *d, const kh_fp_fk5_cfg *cfg, const uint64_t (*q)[5], uint32_t n, kh_fp_pose_fx *out,
              uint32_t timeout_us)
{
    kh_core want;
    if (!cfg) return KH_E_ARG;
    kh_core_fk5(&want, cfg);
    return fp_run(d, &want, q ? q[0] : 0, 5, n, 0, out, timeout_us);
}

int kh_fpdh_fx(kh_dev *d, const kh_fp_dh_cfg *cfg, const uint64_t (*q)[KH_FP_DH_MAX_JOINTS], uint32_t n,
               kh_fp_pose_fx *out, uint32_t timeout_us)
{
    kh_core want;
    if (!cfg) return KH_E_ARG;
    kh_core_fpdh(&want, cfg);
    return fp_run(d, &want, q ? q[0] : 0, KH_FP_DH_MAX_JOINTS, n, 0, out, timeout_us);
}
