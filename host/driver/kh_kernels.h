/*
 * kh_kernels.h - libkinhls per kernel: typed inputs and results instead of port fields.
 *
 * Each kernel has
 *   kh_core_<k>(core, cfg)   its item layout from its configuration (the generated kh_<k>.h's
 *                            kh_*_cfg), with the C model attached: for kh_open_model, and for a
 *                            bus device give the generated kh_axi_<x>.h's ID to core->id;
 *   kh_<k>_fx(dev, cfg, ...) a batch in the kernel's own integers (no FPU, no libm), and
 *   kh_<k>_double(...)       the same in radians and the robot's units (kh_kernels_double.c:
 *                            left out of the bare-metal archive, which has no floating point).
 *
 * The batch functions check every input before the first item is sent (KH_E_RANGE: a value
 * does not fit its port, and nothing was run), refuse a device whose layout is not the
 * configuration's (KH_E_ARG), and run the items KH_CHUNK at a time through kh_run with buffers
 * on the stack (no allocation): at most KH_CHUNK * KH_MAX_WORDS * 8 bytes. For a stream at full
 * rate, use kh_submit with buffers of your own and these functions' layouts.
 */
#ifndef KH_KERNELS_H
#define KH_KERNELS_H

#include <stdint.h>

#include "kh_models.h"
#include "kinhls.h"

#ifdef __cplusplus
extern "C" {
#endif

#define KH_CHUNK 8u

/* The batch engine under every kernel's functions: put(ctx, i, fields) writes item i's input
   fields (KH_OK, or KH_E_RANGE if they cannot be represented), take(ctx, i, fields) receives its
   result fields. put runs for every item before the first is sent, then again as each chunk goes. */
typedef int (*kh_put_fn)(void *ctx, uint32_t i, uint64_t *fields);
typedef void (*kh_take_fn)(void *ctx, uint32_t i, const uint64_t *fields);
int kh_run_fields(kh_dev *d, uint32_t n, kh_put_fn put, kh_take_fn take, void *ctx, uint32_t timeout_us);

/* KH_OK if the device's layout is the expected one's, else KH_E_ARG */
int kh_same_layout(const kh_core *a, const kh_core *b);

/* for kh_core_<k>: a core named name with its model and no fields, which the generated
   kh_<layout>_layout (kh_layouts.h) then fills from the configuration */
void kh_core_init(kh_core *c, const char *name, void (*model)(const void *, const uint64_t *, uint64_t *),
                  const void *model_ctx);

/* ---- biped IK (seed 000): both legs per item, in[0] / out[0] the right leg ---------------- */
void kh_core_biped(kh_core *c, const kh_biped_cfg *cfg);
/* codes as kh_biped_ik.h states them; out flags are KH_IK_* (EINTERNAL is not a port) */
int kh_biped_fx(kh_dev *d, const kh_biped_cfg *cfg, const kh_ik_leg_in (*in)[2], uint32_t n,
                kh_ik_leg_out (*out)[2], uint32_t timeout_us);

/* ---- DH forward kinematics on CORDIC (seed 001; the pipelined, folded, serial and CFR cores) */
void kh_core_dh(kh_core *c, const kh_dh_cfg *cfg);
void kh_core_dh_cfr(kh_core *c, const kh_model_dh_cfr_ctx *x);
typedef struct {
    int64_t p[3], r[9]; /* pos_out_frac and axis_out_frac fraction bits (kh_dh_fk.h) */
    unsigned status;    /* KH_DH_OK or KH_DH_OUT_OF_RANGE (then p and r are 0) */
    uint32_t oor_joints; /* bit j: joint j outside its limits */
} kh_dh_pose_fx;
/* q: n rows of n_joints codes (angle_frac or len_frac fraction bits, in_width-bit signed) */
int kh_dh_fx(kh_dev *d, const kh_dh_cfg *cfg, const int64_t (*q)[KH_DH_MAX_JOINTS], uint32_t n,
             kh_dh_pose_fx *out, uint32_t timeout_us);

/* ---- floating point: the operators, seed 002's kernel and the DH chain (kh_kernels_fp.c) ---- */
/* values are the format's bit patterns (kh_fp.h) */
void kh_core_fp(kh_core *c, const kh_model_fp_ctx *x);
/* ab: n rows of one operand (sin, cos, atan) or two (add, sub, mul) */
int kh_fp_op_fx(kh_dev *d, const kh_model_fp_ctx *x, const uint64_t (*ab)[2], uint32_t n, uint64_t *y,
                uint32_t timeout_us);
typedef struct {
    uint64_t p[3], r[9]; /* bit patterns in the kernel's format */
    unsigned status;     /* 0, or 1: an angle outside the sin/cos domain (the pose is NaN) */
} kh_fp_pose_fx;
/* the pose ports' fields (p0 p1 p2 r0..r8 status, fk5's and fpdh's) as a pose */
void kh_fp_pose_of(const uint64_t *fields, kh_fp_pose_fx *x);
void kh_core_fk5(kh_core *c, const kh_fp_fk5_cfg *cfg);
int kh_fk5_fx(kh_dev *d, const kh_fp_fk5_cfg *cfg, const uint64_t (*q)[5], uint32_t n, kh_fp_pose_fx *out,
              uint32_t timeout_us);
void kh_core_fpdh(kh_core *c, const kh_fp_dh_cfg *cfg);
int kh_fpdh_fx(kh_dev *d, const kh_fp_dh_cfg *cfg, const uint64_t (*q)[KH_FP_DH_MAX_JOINTS], uint32_t n,
               kh_fp_pose_fx *out, uint32_t timeout_us);

/* ---- the double convenience API (kh_kernels_double.c) ------------------------------------- */
#define KH_POSE_OK 0u
#define KH_POSE_OUT_OF_RANGE 1u /* a joint outside its limits (fixed point): no pose */
#define KH_POSE_DOMAIN 2u       /* an angle outside the sin/cos units' domain (floating point) */
typedef struct {
    double p[3], r[9]; /* the kernel's result, exactly; NaN when status is not KH_POSE_OK */
    unsigned status;
} kh_pose;
/* v * 2^frac rounded to nearest, ties to even, without libm: 1 and *code if it is finite and
   fits a width-bit word (two's complement if is_signed), else 0 (never wrapped, never clamped) */
int kh_code_of(double v, int frac, unsigned width, int is_signed, int64_t *code);
/* Joint values in radians (prismatic: the robot's length unit), rounded to the input format to
   nearest, ties to even. KH_E_RANGE (nothing run): a value that is not finite, or whose code
   does not fit the input word. A code inside the word but outside the joint's limits gives that
   item KH_POSE_OUT_OF_RANGE. */
int kh_dh_double(kh_dev *d, const kh_dh_cfg *cfg, const double (*q)[KH_DH_MAX_JOINTS], uint32_t n, kh_pose *out,
                 uint32_t timeout_us);
/* Joint values rounded to the format to nearest even (kh_fp_from_double); every input is
   representable, NaN and infinities included. */
int kh_fk5_double(kh_dev *d, const kh_fp_fk5_cfg *cfg, const double (*q)[5], uint32_t n, kh_pose *out,
                  uint32_t timeout_us);
int kh_fpdh_double(kh_dev *d, const kh_fp_dh_cfg *cfg, const double (*q)[KH_FP_DH_MAX_JOINTS], uint32_t n,
                   kh_pose *out, uint32_t timeout_us);
typedef struct {
    double x, y, z, l1, l2; /* the foot relative to the hip, thigh and calf: any one length unit */
} kh_leg_target;
typedef struct {
    double front[2], side[3]; /* radians; NaN where the flags say undefined */
    unsigned flags;           /* KH_IK_* */
} kh_leg_angles;
/* One leg's codes (kh_code_of with in_frac; x, y, z signed in_width bits, l1, l2 unsigned
   len_width bits): 1 if all five fit, else 0 */
int kh_biped_codes(const kh_biped_cfg *cfg, const kh_leg_target *t, kh_ik_leg_in *codes);
/* Values rounded to in_frac fraction bits, ties to even. A leg whose values do not fit their
   ports is not sent (the core gets zeros for it) and comes back KH_IK_OUT_OF_RANGE; the other
   leg of the item is solved. KH_E_RANGE (nothing run): a value that is not finite. */
int kh_biped_double(kh_dev *d, const kh_biped_cfg *cfg, const kh_leg_target (*in)[2], uint32_t n,
                    kh_leg_angles (*out)[2], uint32_t timeout_us);

#ifdef __cplusplus
}
#endif
#endif /* KH_KERNELS_H */
