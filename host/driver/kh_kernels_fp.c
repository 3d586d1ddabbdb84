/*
 * kh_kernels_fp.c - the floating-point kernels' typed batches (kh_kernels.h), on bit patterns;
 * apart from kh_kernels.c so that the bare-metal archive leaves them out with their models.
 */
#include "kh_kernels.h"

#include "kh_layouts.h"

void kh_core_fp(kh_core *c, const kh_model_fp_ctx *x)
{
    kh_core_init(c, "fp", kh_model_fp, x);
    if (x->op < 3) /* add, sub, mul take two */
        kh_fp2_layout(&x->f, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
    else
        kh_fp1_layout(&x->f, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
}

void kh_core_fk5(kh_core *c, const kh_fp_fk5_cfg *cfg)
{
    kh_core_init(c, "fk5", kh_model_fk5, cfg);
    kh_fk5_layout(cfg, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
}

void kh_core_fpdh(kh_core *c, const kh_fp_dh_cfg *cfg)
{
    kh_core_init(c, "fpdh", kh_model_fpdh, cfg);
    kh_fpdh_layout(cfg, c->in_bits, c->out_bits, &c->n_in, &c->n_out);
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
    for (k = 0; k < j->n_in; k++) f[k] = j->in[(uint64_t)i * j->stride + k]; /* every layout: operands first */
    return KH_OK; /* kh_pack refuses a pattern wider than the format */
}

void kh_fp_pose_of(const uint64_t *fields, kh_fp_pose_fx *x)
{
    unsigned k;
    /* fk5's and fpdh's results are one layout (rtl_gen/layout.py; hls/top/kh_items_fp.c checks it) */
    for (k = 0; k < 3; k++) x->p[k] = fields[KH_FK5_OUT_P(k)];
    for (k = 0; k < 9; k++) x->r[k] = fields[KH_FK5_OUT_R(k)];
    x->status = (unsigned)fields[KH_FK5_OUT_STATUS];
}

static void fp_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const fp_job *j = (const fp_job *)ctx;
    if (j->y)
        j->y[i] = f[KH_FP2_OUT_Y];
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
