/*
 * kh_kernels_double.c - the double convenience API (kh_kernels.h): real values rounded to each
 * kernel's input codes, results as the exact values of its output codes. Needs an FPU (or soft
 * float) but not libm: scaling is by exact powers of two, rounding is done on the integer part.
 */
#include "kh_kernels.h"

/* 2^k, exactly, for -1074 <= k <= 1023 */
static double pow2(int k)
{
    double r = 1.0, b = k < 0 ? 0.5 : 2.0;
    unsigned n = (unsigned)(k < 0 ? -k : k);
    while (n) {
        if (n & 1u) r *= b;
        b *= b;
        n >>= 1;
    }
    return r;
}

static int finite(double v) { return v == v && v - v == 0.0; }

int kh_code_of(double v, int frac, unsigned width, int is_signed, int64_t *code)
{
    double s, lim, t, rest;
    int64_t c;
    if (!finite(v) || width < 1 || width > 62) return 0;
    /* Every finite v other than 0 has 2^-1074 <= |v| < 2^1024. So from frac >= 1136 on, |v| 2^frac
       >= 2^62 fits no word, and from frac <= -1025 on, |v| 2^frac < 1/2 rounds to 0; in between
       the scaling goes in two steps of at most 2^568, each exact but for an underflow or overflow
       that the exact product would have too (both steps go the same way). */
    if (v == 0.0 || frac <= -1025) {
        *code = 0;
        return 1;
    }
    if (frac >= 1136) return 0;
    s = v * pow2(frac / 2) * pow2(frac - frac / 2);
    lim = pow2((int)width - (is_signed ? 1 : 0));
    if (!finite(s)) return 0;
    if (!(s >= (is_signed ? -lim - 0.5 : -0.5) && s <= lim)) return 0; /* the cast below is defined */
    c = (int64_t)s;   /* toward zero */
    t = (double)c;    /* exact: |s| <= 2^62 */
    rest = s - t;     /* exact: the fraction of s */
    if (rest > 0.5 || (rest == 0.5 && (c & 1))) c++;
    else if (rest < -0.5 || (rest == -0.5 && (c & 1))) c--;
    if (is_signed ? (c < -(int64_t)lim || c >= (int64_t)lim) : (c < 0 || c >= (int64_t)lim)) return 0;
    *code = c;
    return 1;
}

static double nan_value(void)
{
    volatile double z = 0.0; /* 0/0 at run time: no libm's nan() */
    return z / z;
}

static void nan_pose(kh_pose *o, unsigned status)
{
    unsigned k;
    for (k = 0; k < 3; k++) o->p[k] = nan_value();
    for (k = 0; k < 9; k++) o->r[k] = nan_value();
    o->status = status;
}

/* ---- DH on CORDIC --------------------------------------------------------------------------- */

int kh_dh_double(kh_dev *d, const kh_dh_cfg *cfg, const double (*q)[KH_DH_MAX_JOINTS], uint32_t n, kh_pose *out,
                 uint32_t timeout_us)
{
    int64_t codes[KH_CHUNK][KH_DH_MAX_JOINTS];
    kh_dh_pose_fx fx[KH_CHUNK];
    uint32_t i, k, m;
    unsigned j;
    int e;
    if (!d || !cfg || (n && (!q || !out))) return KH_E_ARG;
    for (i = 0; i < n; i++) /* every value first: nothing runs if one is refused */
        for (j = 0; j < cfg->n_joints; j++)
            if (!kh_code_of(q[i][j], cfg->prismatic[j] ? cfg->len_frac : cfg->angle_frac, cfg->in_width, 1,
                            &codes[0][j]))
                return KH_E_RANGE;
    for (i = 0; i < n; i += m) {
        m = n - i < KH_CHUNK ? n - i : KH_CHUNK;
        for (k = 0; k < m; k++)
            for (j = 0; j < KH_DH_MAX_JOINTS; j++) {
                codes[k][j] = 0;
                if (j < cfg->n_joints)
                    (void)kh_code_of(q[i + k][j], cfg->prismatic[j] ? cfg->len_frac : cfg->angle_frac,
                                     cfg->in_width, 1, &codes[k][j]);
            }
        if ((e = kh_dh_fx(d, cfg, (const int64_t(*)[KH_DH_MAX_JOINTS])codes, m, fx, timeout_us)) != 0) return e;
        for (k = 0; k < m; k++) {
            kh_pose *o = &out[i + k];
            if (fx[k].status) {
                nan_pose(o, KH_POSE_OUT_OF_RANGE);
                continue;
            }
            for (j = 0; j < 3; j++) o->p[j] = (double)fx[k].p[j] * pow2(-cfg->pos_out_frac);
            for (j = 0; j < 9; j++) o->r[j] = (double)fx[k].r[j] * pow2(-(int)cfg->axis_out_frac);
            o->status = KH_POSE_OK;
        }
    }
    return KH_OK;
}

/* ---- floating point: fk5 and the DH chain --------------------------------------------------- */

static void fp_pose(kh_fp_fmt f, const kh_fp_pose_fx *x, kh_pose *o)
{
    unsigned j;
    if (x->status) {
        nan_pose(o, KH_POSE_DOMAIN);
        return;
    }
    for (j = 0; j < 3; j++) o->p[j] = kh_fp_to_double(f, x->p[j]);
    for (j = 0; j < 9; j++) o->r[j] = kh_fp_to_double(f, x->r[j]);
    o->status = KH_POSE_OK;
}

/* rows of joint values (stride doubles apart) rounded to the format as the batch goes */
typedef struct {
    kh_fp_fmt f;
    const double *q;
    unsigned stride, n_joints;
    kh_pose *out;
} fp_job;

static int fp_put(void *ctx, uint32_t i, uint64_t *f)
{
    const fp_job *j = (const fp_job *)ctx;
    unsigned k;
    for (k = 0; k < j->n_joints; k++) f[k] = kh_fp_from_double(j->f, j->q[(uint64_t)i * j->stride + k]);
    return KH_OK;
}

static void fp_take(void *ctx, uint32_t i, const uint64_t *f)
{
    const fp_job *j = (const fp_job *)ctx;
    kh_fp_pose_fx x;
    kh_fp_pose_of(f, &x);
    fp_pose(j->f, &x, &j->out[i]);
}

static int fp_double(kh_dev *d, const kh_core *want, kh_fp_fmt f, const double *q, unsigned stride, uint32_t n,
                     kh_pose *out, uint32_t timeout_us)
{
    fp_job j;
    if (!d || (n && (!q || !out))) return KH_E_ARG;
    if (kh_same_layout(d->core, want)) return KH_E_ARG;
    j.f = f, j.q = q, j.stride = stride, j.n_joints = want->n_in, j.out = out;
    return kh_run_fields(d, n, fp_put, fp_take, &j, timeout_us);
}

int kh_fk5_double(kh_dev *d, const kh_fp_fk5_cfg *cfg, const double (*q)[5], uint32_t n, kh_pose *out,
                  uint32_t timeout_us)
{
    kh_core want;
    if (!cfg) return KH_E_ARG;
    kh_core_fk5(&want, cfg);
    return fp_double(d, &want, cfg->f, q ? q[0] : 0, 5, n, out, timeout_us);
}

int kh_fpdh_double(kh_dev *d, const kh_fp_dh_cfg *cfg, const double (*q)[KH_FP_DH_MAX_JOINTS], uint32_t n,
                   kh_pose *out, uint32_t timeout_us)
{
    kh_core want;
    if (!cfg) return KH_E_ARG;
    kh_core_fpdh(&want, cfg);
    return fp_double(d, &want, cfg->f, q ? q[0] : 0, KH_FP_DH_MAX_JOINTS, n, out, timeout_us);
}

/* ---- biped ---------------------------------------------------------------------------------- */

int kh_biped_codes(const kh_biped_cfg *cfg, const kh_leg_target *t, kh_ik_leg_in *codes)
{
    int64_t v[5];
    const int f = cfg->in_frac;
    if (!(kh_code_of(t->x, f, cfg->in_width, 1, &v[0]) && kh_code_of(t->y, f, cfg->in_width, 1, &v[1]) &&
          kh_code_of(t->z, f, cfg->in_width, 1, &v[2]) && kh_code_of(t->l1, f, cfg->len_width, 0, &v[3]) &&
          kh_code_of(t->l2, f, cfg->len_width, 0, &v[4])))
        return 0;
    codes->x = (int32_t)v[0], codes->y = (int32_t)v[1], codes->z = (int32_t)v[2];
    codes->l1 = (int32_t)v[3], codes->l2 = (int32_t)v[4];
    return 1;
}

static void leg_angles(const kh_biped_cfg *cfg, const kh_ik_leg_out *x, kh_leg_angles *o)
{
    const double s = pow2(-(int)cfg->angle_frac);
    const int front = !(x->flags & (KH_IK_OUT_OF_RANGE | KH_IK_FRONT_SINGULAR));
    const int side = !(x->flags & (KH_IK_OUT_OF_RANGE | KH_IK_UNREACHABLE | KH_IK_DEGENERATE));
    unsigned k;
    for (k = 0; k < 2; k++) o->front[k] = front ? (double)x->front[k] * s : nan_value();
    for (k = 0; k < 3; k++) o->side[k] = side ? (double)x->side[k] * s : nan_value();
    o->flags = x->flags;
}

int kh_biped_double(kh_dev *d, const kh_biped_cfg *cfg, const kh_leg_target (*in)[2], uint32_t n,
                    kh_leg_angles (*out)[2], uint32_t timeout_us)
{
    kh_ik_leg_in codes[KH_CHUNK][2];
    kh_ik_leg_out fx[KH_CHUNK][2];
    int fits[KH_CHUNK][2];
    uint32_t i, k, m;
    unsigned l;
    int e;
    if (!d || !cfg || (n && (!in || !out))) return KH_E_ARG;
    for (i = 0; i < n; i++)
        for (l = 0; l < 2; l++) {
            const kh_leg_target *t = &in[i][l];
            if (!(finite(t->x) && finite(t->y) && finite(t->z) && finite(t->l1) && finite(t->l2))) return KH_E_RANGE;
        }
    for (i = 0; i < n; i += m) {
        m = n - i < KH_CHUNK ? n - i : KH_CHUNK;
        for (k = 0; k < m; k++)
            for (l = 0; l < 2; l++) {
                fits[k][l] = kh_biped_codes(cfg, &in[i + k][l], &codes[k][l]);
                if (!fits[k][l]) codes[k][l].x = codes[k][l].y = codes[k][l].z = codes[k][l].l1 = codes[k][l].l2 = 0;
            }
        if ((e = kh_biped_fx(d, cfg, (const kh_ik_leg_in(*)[2])codes, m, fx, timeout_us)) != 0) return e;
        for (k = 0; k < m; k++)
            for (l = 0; l < 2; l++) {
                if (!fits[k][l]) fx[k][l].flags = KH_IK_OUT_OF_RANGE;
                leg_angles(cfg, &fx[k][l], &out[i + k][l]);
            }
    }
    return KH_OK;
}
