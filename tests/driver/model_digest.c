/*
 * model_digest.c - a digest (FNV-1a, 64 bits) of what the C models give, through the driver's model
 * backend, for a fixed pseudo-random set of items per core: one line per core. The models are
 * integer arithmetic and soft floating point, so every machine must print the same lines;
 * scripts/test_cross.sh runs this natively and under qemu for each cross target and compares.
 * C99, no allocation; with KH_DIGEST_FIXED_ONLY only the fixed-point cores (the bare-metal build).
 */
#include <stdint.h>
#include <stdio.h>

#include "kh_axi_biped_ik8_fold.h"
#include "kh_axi_cordic_cr32_pipe.h"
#include "kh_axi_cordic_cv16_pipe.h"
#include "kh_axi_cordic_hv8_pipe.h"
#include "kh_axi_dh_panda_d32_pipe.h"
#include "kh_axi_dh_ur5_d12_cfr.h"
#include "kh_axi_dh_ur5_d12_pipe.h"
#include "kh_biped_ik8.h"
#include "kh_cordic_cr32.h"
#include "kh_cordic_cv16.h"
#include "kh_cordic_hv8.h"
#include "kh_dh_panda_d32.h"
#include "kh_dh_ur5_d12.h"
#include "kh_models.h"
#include "kinhls.h"
#ifndef KH_DIGEST_FIXED_ONLY
#include "kh_axi_fp_fp24_sin.h"
#include "kh_axi_fp_fp32_fk5_pipe.h"
#include "kh_axi_fp_fp32_mul.h"
#include "kh_axi_fp_fp64_add.h"
#include "kh_axi_fp_fp64_atan.h"
#include "kh_fp_fp24.h"
#include "kh_fp_fp32.h"
#include "kh_fp_fp64.h"
#endif

#define ITEMS 20000u
#define BATCH 50u

static uint64_t lcg = 0x853c49e6748fea9bull;
static uint32_t next32(void)
{
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(lcg >> 32);
}

/* items of random fields within their widths, through the model backend, batch by batch */
static int digest(const char *name, const kh_core *c)
{
    static uint32_t in[BATCH * KH_MAX_WORDS], out[BATCH * KH_MAX_WORDS];
    const unsigned iw = kh_in_words(c), ow = kh_out_words(c);
    uint64_t h = 0xcbf29ce484222325ull;
    uint32_t done, i, k;
    kh_dev d;
    int e = kh_open_model(&d, c);
    if (e) return e;
    for (done = 0; done < ITEMS; done += BATCH) {
        for (i = 0; i < BATCH; i++) {
            uint64_t f[KH_MAX_FIELDS];
            for (k = 0; k < c->n_in; k++) {
                const uint64_t r = (uint64_t)next32() << 32 | next32();
                f[k] = c->in_bits[k] >= 64 ? r : r & (((uint64_t)1 << c->in_bits[k]) - 1u);
            }
            if ((e = kh_pack(c->in_bits, c->n_in, f, in + i * iw)) != 0) return e;
        }
        if ((e = kh_run(&d, in, BATCH, out, 0)) != 0) return e;
        for (i = 0; i < BATCH * ow; i++)
            for (k = 0; k < 4; k++) {
                h ^= (out[i] >> (8 * k)) & 0xffu;
                h *= 0x100000001b3ull;
            }
    }
    printf("%-26s %u items %016llx\n", name, ITEMS, (unsigned long long)h);
    return 0;
}

int main(void)
{
    static const kh_model_dh_cfr_ctx cfr = {&KH_DH_UR5_D12, &KH_DH_UR5_D12_CFR};
    static const kh_core fixed[] = {
        KH_AXI_CORDIC_CV16_PIPE_CORE(kh_model_cordic, &KH_CORDIC_CV16),
        KH_AXI_CORDIC_CR32_PIPE_CORE(kh_model_cordic, &KH_CORDIC_CR32),
        KH_AXI_CORDIC_HV8_PIPE_CORE(kh_model_cordic, &KH_CORDIC_HV8),
        KH_AXI_BIPED_IK8_FOLD_CORE(kh_model_biped, &KH_BIPED_IK8),
        KH_AXI_DH_UR5_D12_PIPE_CORE(kh_model_dh, &KH_DH_UR5_D12),
        KH_AXI_DH_PANDA_D32_PIPE_CORE(kh_model_dh, &KH_DH_PANDA_D32),
        KH_AXI_DH_UR5_D12_CFR_CORE(kh_model_dh_cfr, &cfr),
    };
    unsigned i;
    int bad = 0;
    for (i = 0; i < sizeof fixed / sizeof fixed[0]; i++) bad |= digest(fixed[i].name, &fixed[i]);
#ifndef KH_DIGEST_FIXED_ONLY
    {
        static const kh_model_fp_ctx sin24 = {KH_FP_FP24_FMT, 3}, mul32 = {KH_FP_FP32_FMT, 2},
                                     add64 = {KH_FP_FP64_FMT, 0}, atan64 = {KH_FP_FP64_FMT, 5};
        static const kh_fp_fk5_cfg fk5 = {KH_FP_FP32_FMT, KH_FP_FP32_FMT, KH_FP_FP32_FK5_D1, KH_FP_FP32_FK5_D2,
                                          KH_FP_FP32_FK5_L2};
        static const kh_core fp[] = {
            KH_AXI_FP_FP24_SIN_CORE(kh_model_fp, &sin24),  KH_AXI_FP_FP32_MUL_CORE(kh_model_fp, &mul32),
            KH_AXI_FP_FP64_ADD_CORE(kh_model_fp, &add64),  KH_AXI_FP_FP64_ATAN_CORE(kh_model_fp, &atan64),
            KH_AXI_FP_FP32_FK5_PIPE_CORE(kh_model_fk5, &fk5),
        };
        for (i = 0; i < sizeof fp / sizeof fp[0]; i++) bad |= digest(fp[i].name, &fp[i]);
    }
#endif
    if (bad) printf("model_digest: a driver call failed\n");
    return bad ? 1 : 0;
}
