// test_kernels.cpp - libkinhls per kernel (host/driver/kh_kernels.h) on the model backend:
// each layout written from a configuration equals the one rtl_gen wrote into the kernel's bus
// wrapper header (kh_axi_<x>.h, from the RTL's ports); each typed batch equals the kernel's C
// model called directly; each refusal happens before anything runs. The same calls on the
// simulated device are in tests/cosim/test_axi.cpp. Runs in the sanitizer and cross builds.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "kh_axi_biped_ik16_fold.h"
#include "kh_axi_biped_ik8_pipe.h"
#include "kh_axi_dh_panda_d32_pipe.h"
#include "kh_axi_dh_ur5_d12_cfr.h"
#include "kh_axi_dh_ur5_d12_pipe.h"
#include "kh_axi_fp_fp24_fk5_pipe.h"
#include "kh_axi_fp_fp24_sin.h"
#include "kh_axi_fp_fp64_mul.h"
#include "kh_biped_ik16.h"
#include "kh_biped_ik8.h"
#include "kh_dh_panda_d32.h"
#include "kh_dh_ur5_d12.h"
#include "kh_fp_fp24.h"
#include "kh_fp_fp64.h"
#include "kh_fp_trig.h"
#include "kh_fpdh_puma560_fp32.h"
#include "kh_kernels.h"

namespace {

const kh_fp_fk5_cfg kFk5 = {KH_FP_FP24_FMT, KH_FP_FP24_FMT, KH_FP_FP24_FK5_D1, KH_FP_FP24_FK5_D2,
                            KH_FP_FP24_FK5_L2};
const kh_fp_dh_cfg kFpdh = KH_FPDH_PUMA560_FP32;
const kh_model_dh_cfr_ctx kCfr = {&KH_DH_UR5_D12, &KH_DH_UR5_D12_CFR};
const kh_model_fp_ctx kSin24 = {KH_FP_FP24_FMT, 3}, kMul64 = {KH_FP_FP64_FMT, 2};

void expect_layout(const kh_core& ours, const kh_core& generated)
{
    ASSERT_EQ(ours.n_in, generated.n_in) << generated.name;
    ASSERT_EQ(ours.n_out, generated.n_out) << generated.name;
    for (unsigned i = 0; i < ours.n_in; i++) EXPECT_EQ(ours.in_bits[i], generated.in_bits[i]) << generated.name << " in " << i;
    for (unsigned i = 0; i < ours.n_out; i++)
        EXPECT_EQ(ours.out_bits[i], generated.out_bits[i]) << generated.name << " out " << i;
    EXPECT_EQ(kh_same_layout(&ours, &generated), KH_OK) << generated.name;
}

TEST(Kernels, LayoutsFromConfigurationsEqualTheGeneratedWrappersPorts)
{
    kh_core c;
    kh_core_biped(&c, &KH_BIPED_IK8);
    expect_layout(c, kh_core KH_AXI_BIPED_IK8_PIPE_CORE(nullptr, nullptr));
    kh_core_biped(&c, &KH_BIPED_IK16);
    expect_layout(c, kh_core KH_AXI_BIPED_IK16_FOLD_CORE(nullptr, nullptr));
    kh_core_dh(&c, &KH_DH_UR5_D12);
    expect_layout(c, kh_core KH_AXI_DH_UR5_D12_PIPE_CORE(nullptr, nullptr));
    kh_core_dh(&c, &KH_DH_PANDA_D32);
    expect_layout(c, kh_core KH_AXI_DH_PANDA_D32_PIPE_CORE(nullptr, nullptr));
    kh_core_dh_cfr(&c, &kCfr);
    expect_layout(c, kh_core KH_AXI_DH_UR5_D12_CFR_CORE(nullptr, nullptr));
    kh_core_fp(&c, &kSin24);
    expect_layout(c, kh_core KH_AXI_FP_FP24_SIN_CORE(nullptr, nullptr));
    kh_core_fp(&c, &kMul64);
    expect_layout(c, kh_core KH_AXI_FP_FP64_MUL_CORE(nullptr, nullptr));
    kh_core_fk5(&c, &kFk5);
    expect_layout(c, kh_core KH_AXI_FP_FP24_FK5_PIPE_CORE(nullptr, nullptr));
    // (the DH chain's layout is fk5's pose_layout with its own joint count; its wrapper is
    // generated only with the RTL, and tests/cosim/test_axi.cpp runs the chain through it)
}

// n = 21: two full chunks of KH_CHUNK = 8 and a part one
constexpr uint32_t kN = 21;
constexpr uint32_t kTimeout = 1000;

int64_t random_signed(std::mt19937_64& g, unsigned bits)
{
    return (int64_t)(g() >> (64 - bits)) - ((int64_t)1 << (bits - 1));
}

TEST(Kernels, BipedBatchEqualsTheModelOnBothLegs)
{
    for (const kh_biped_cfg* cfg : {&KH_BIPED_IK8, &KH_BIPED_IK16}) {
        kh_core core;
        kh_core_biped(&core, cfg);
        kh_dev d;
        ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
        std::mt19937_64 g(7);
        kh_ik_leg_in in[kN][2];
        kh_ik_leg_out out[kN][2];
        for (auto& item : in)
            for (auto& l : item) {
                l.x = (int32_t)random_signed(g, cfg->in_width);
                l.y = (int32_t)random_signed(g, cfg->in_width);
                l.z = (int32_t)random_signed(g, cfg->in_width);
                l.l1 = (int32_t)(g() >> (64 - cfg->len_width));
                l.l2 = (int32_t)(g() >> (64 - cfg->len_width));
            }
        ASSERT_EQ(kh_biped_fx(&d, cfg, in, kN, out, kTimeout), KH_OK);
        unsigned solved = 0;
        for (uint32_t i = 0; i < kN; i++) {
            kh_ik_leg_out want[2];
            kh_biped_ik(cfg, in[i], want);
            for (int k = 0; k < 2; k++) {
                EXPECT_EQ(out[i][k].flags, want[k].flags & 0xfu) << i;
                for (int a = 0; a < 2; a++) EXPECT_EQ(out[i][k].front[a], want[k].front[a]) << i;
                for (int a = 0; a < 3; a++) EXPECT_EQ(out[i][k].side[a], want[k].side[a]) << i;
                solved += want[k].flags == KH_IK_OK;
            }
        }
        EXPECT_GT(solved, 0u) << "no leg was reachable: the comparison saw only zeros";
    }
}

TEST(Kernels, DhBatchEqualsTheModelForBothCordicKinds)
{
    for (int cfr = 0; cfr < 2; cfr++) {
        const kh_dh_cfg* cfg = &KH_DH_UR5_D12;
        kh_core core;
        cfr ? kh_core_dh_cfr(&core, &kCfr) : kh_core_dh(&core, cfg);
        kh_dev d;
        ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
        std::mt19937_64 g(11);
        int64_t q[kN][KH_DH_MAX_JOINTS] = {};
        for (auto& row : q)
            for (unsigned j = 0; j < cfg->n_joints; j++)  // inside the limits: a pose to compare
                row[j] = cfg->lo[j] + (int64_t)(g() % (uint64_t)(cfg->hi[j] - cfg->lo[j] + 1));
        q[3][1] = cfg->hi[1] + 1;  // one joint past its limit
        kh_dh_pose_fx out[kN];
        ASSERT_EQ(kh_dh_fx(&d, cfg, q, kN, out, kTimeout), KH_OK);
        for (uint32_t i = 0; i < kN; i++) {
            int64_t p[3], r[9];
            uint32_t oor = 0;
            const unsigned st = cfr ? kh_dh_fk_cfr(cfg, &KH_DH_UR5_D12_CFR, q[i], p, r, &oor)
                                    : kh_dh_fk(cfg, q[i], p, r, &oor);
            EXPECT_EQ(out[i].status, st & KH_DH_OUT_OF_RANGE) << i;
            EXPECT_EQ(out[i].oor_joints, oor) << i;
            for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], p[k]) << i;
            for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], r[k]) << i;
        }
        EXPECT_EQ(out[3].status, KH_DH_OUT_OF_RANGE);
        EXPECT_EQ(out[3].oor_joints, 2u);
    }
}

TEST(Kernels, FloatingPointBatchesEqualTheModels)
{
    std::mt19937_64 g(13);
    kh_core core;
    kh_dev d;
    uint64_t ab[kN][2], y[kN];
    for (const kh_model_fp_ctx* x : {&kSin24, &kMul64}) {
        const unsigned w = 1u + x->f.e + x->f.m;
        for (auto& row : ab)
            for (auto& v : row) v = g() >> (64 - w);
        kh_core_fp(&core, x);
        ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
        ASSERT_EQ(kh_fp_op_fx(&d, x, ab, kN, y, kTimeout), KH_OK);
        for (uint32_t i = 0; i < kN; i++)
            EXPECT_EQ(y[i], x->op == 3 ? kh_fp_sin(x->f, ab[i][0]) : kh_fp_mul(x->f, ab[i][0], ab[i][1])) << i;
    }
    // seed 002's kernel and the DH chain on angles within a few turns (double -> format)
    std::uniform_real_distribution<double> angle(-4.0, 4.0);
    uint64_t q5[kN][5], qd[kN][KH_FP_DH_MAX_JOINTS] = {};
    for (uint32_t i = 0; i < kN; i++) {
        for (auto& v : q5[i]) v = kh_fp_from_double(kFk5.f, angle(g));
        for (unsigned j = 0; j < kFpdh.n_joints; j++) qd[i][j] = kh_fp_from_double(kFpdh.f, angle(g));
    }
    q5[5][0] = kh_fp_from_double(kFk5.f, 3000.0);  // beyond the sin/cos domain (|q| >= 2^10)
    kh_fp_pose_fx out[kN];
    kh_core_fk5(&core, &kFk5);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    ASSERT_EQ(kh_fk5_fx(&d, &kFk5, q5, kN, out, kTimeout), KH_OK);
    for (uint32_t i = 0; i < kN; i++) {
        uint64_t p[3], r[9];
        EXPECT_EQ(out[i].status, kh_fp_fk5(&kFk5, q5[i], p, r)) << i;
        for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], p[k]) << i;
        for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], r[k]) << i;
    }
    EXPECT_EQ(out[5].status, KH_FP_FK5_DOMAIN);
    kh_core_fpdh(&core, &kFpdh);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    ASSERT_EQ(kh_fpdh_fx(&d, &kFpdh, qd, kN, out, kTimeout), KH_OK);
    for (uint32_t i = 0; i < kN; i++) {
        uint64_t p[3], r[9];
        EXPECT_EQ(out[i].status, kh_fp_dh(&kFpdh, qd[i], p, r) == KH_FP_DH_OK ? 0u : 1u) << i;
        for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], p[k]) << i;
        for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], r[k]) << i;
    }
}

TEST(Kernels, AValueThatDoesNotFitItsPortRunsNothing)
{
    const kh_dh_cfg* cfg = &KH_DH_UR5_D12;
    kh_core core;
    kh_core_dh(&core, cfg);
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    int64_t q[kN][KH_DH_MAX_JOINTS] = {};
    q[kN - 1][2] = (int64_t)1 << (cfg->in_width - 1);  // one past the largest code, in the last chunk
    kh_dh_pose_fx out[kN];
    std::memset(out, 0x5a, sizeof out);
    EXPECT_EQ(kh_dh_fx(&d, cfg, q, kN, out, kTimeout), KH_E_RANGE);
    kh_counters k;
    ASSERT_EQ(kh_read_counters(&d, &k), KH_OK);
    EXPECT_EQ(k.results, 0u) << "an item ran before the refusal";
    EXPECT_EQ(out[0].p[0], (int64_t)0x5a5a5a5a5a5a5a5all) << "a result was written";

    kh_ik_leg_in legs[1][2] = {};
    kh_ik_leg_out lo[1][2];
    kh_core_biped(&core, &KH_BIPED_IK8);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    legs[0][1].l2 = -1;  // lengths are unsigned
    EXPECT_EQ(kh_biped_fx(&d, &KH_BIPED_IK8, legs, 1, lo, kTimeout), KH_E_RANGE);
    legs[0][1].l2 = 1 << KH_BIPED_IK8.len_width;
    EXPECT_EQ(kh_biped_fx(&d, &KH_BIPED_IK8, legs, 1, lo, kTimeout), KH_E_RANGE);

    uint64_t ab[1][2] = {{(uint64_t)1 << 24, 0}};  // bit 24 of a 24-bit format
    uint64_t y[1];
    kh_core_fp(&core, &kSin24);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    EXPECT_EQ(kh_fp_op_fx(&d, &kSin24, ab, 1, y, kTimeout), KH_E_RANGE);
}

TEST(Kernels, ADeviceOfAnotherLayoutIsRefused)
{
    kh_core core;
    kh_core_dh(&core, &KH_DH_PANDA_D32);  // 7 joints, 32-bit words
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    int64_t q[1][KH_DH_MAX_JOINTS] = {};
    kh_dh_pose_fx out[1];
    EXPECT_EQ(kh_dh_fx(&d, &KH_DH_UR5_D12, q, 1, out, kTimeout), KH_E_ARG);
    kh_fp_pose_fx fo[1];
    uint64_t q5[1][5] = {};
    EXPECT_EQ(kh_fk5_fx(&d, &kFk5, q5, 1, fo, kTimeout), KH_E_ARG);
    EXPECT_EQ(kh_dh_fx(&d, &KH_DH_PANDA_D32, q, 1, nullptr, kTimeout), KH_E_ARG);
}

// ---- the double API ----------------------------------------------------------------------------

TEST(KernelsDouble, CodesRoundToNearestEvenAndRefuseWhatDoesNotFit)
{
    struct Case {
        double v;
        int frac;
        unsigned width;
        int is_signed;
        int fits;
        int64_t code;
    } cases[] = {
        {0.5, 0, 8, 1, 1, 0},      {1.5, 0, 8, 1, 1, 2},      {2.5, 0, 8, 1, 1, 2},
        {-0.5, 0, 8, 1, 1, 0},     {-1.5, 0, 8, 1, 1, -2},    {-2.5, 0, 8, 1, 1, -2},
        {0.75, 2, 8, 1, 1, 3},     {0.3, 4, 8, 1, 1, 5},      {-0.3, 4, 8, 1, 1, -5},
        {127.0, 0, 8, 1, 1, 127},  {127.4, 0, 8, 1, 1, 127},  {127.5, 0, 8, 1, 0, 0},  // 128 (even)
        {-128.5, 0, 8, 1, 1, -128}, {-128.6, 0, 8, 1, 0, 0},  {255.0, 0, 8, 0, 1, 255},
        {255.5, 0, 8, 0, 0, 0},    {-0.5, 0, 8, 0, 1, 0},     {-0.6, 0, 8, 0, 0, 0},
        {1e300, 10, 32, 1, 0, 0},  {-1e300, 10, 32, 1, 0, 0}, {0x1p-1074, 1000, 62, 1, 1, 0},
    };
    for (const Case& c : cases) {
        int64_t code = 0;
        EXPECT_EQ(kh_code_of(c.v, c.frac, c.width, c.is_signed, &code), c.fits) << c.v;
        if (c.fits) EXPECT_EQ(code, c.code) << c.v;
    }
    int64_t code;
    EXPECT_EQ(kh_code_of(NAN, 0, 8, 1, &code), 0);
    EXPECT_EQ(kh_code_of(INFINITY, 0, 8, 1, &code), 0);
    EXPECT_EQ(kh_code_of(-INFINITY, 0, 8, 1, &code), 0);
}

TEST(KernelsDouble, CodeOfIsExactAtEveryScaleAndRefusesWidthsOutside1To62)
{
    // expected codes by hand: v 2^frac is a power of two (or 3/4, 3/8) in each case
    struct Case {
        double v;
        int frac;
        unsigned width;
        int is_signed, fits;
        int64_t code;
    };
    const Case cases[] = {
        {0x1p-1074, 1100, 32, 1, 1, (int64_t)1 << 26},  // 2^1100 alone is not a double
        {0x1p-1074, 1135, 62, 0, 1, (int64_t)1 << 61},  {0x1p-1074, 1135, 62, 1, 0, 0},  // 2^61
        {0x1p-1074, 1136, 62, 0, 0, 0},                // 2^62
        {0x1.8p1023, -1024, 8, 1, 1, 1},               // 0.75
        {0x1.8p1023, -1025, 8, 1, 1, 0},               // 0.375
        {-0x1.8p1023, -1024, 8, 1, 1, -1},             // -0.75
        {0x1p1023, -1024, 8, 1, 1, 0},                 // 0.5: ties to even
        {0.0, INT_MAX, 8, 1, 1, 0},                    {-0.0, INT_MIN, 8, 0, 1, 0},
        {1.0, INT_MIN, 8, 1, 1, 0},                    {-3.0, INT_MIN, 8, 0, 1, 0},
        {1.0, INT_MAX, 62, 0, 0, 0},                   {-1.0, INT_MAX, 62, 1, 0, 0},
        {1.0, 0, 62, 1, 1, 1},                         {1.0, 0, 1, 0, 1, 1},
        {1.0, 0, 0, 0, 0, 0},                          {1.0, 0, 63, 1, 0, 0},  // widths outside 1..62
        {0.0, 0, 0, 1, 0, 0},                          {0.0, 0, 63, 0, 0, 0},
    };
    for (const Case& c : cases) {
        int64_t code = 12345;
        EXPECT_EQ(kh_code_of(c.v, c.frac, c.width, c.is_signed, &code), c.fits)
            << c.v << " * 2^" << c.frac << " in " << c.width << (c.is_signed ? " signed" : " unsigned");
        EXPECT_EQ(code, c.fits ? c.code : 12345) << c.v << " * 2^" << c.frac;  // untouched when refused
    }
}

TEST(KernelsDouble, DhPosesAreTheCodesExactValuesAndLimitsGiveOutOfRange)
{
    const kh_dh_cfg* cfg = &KH_DH_UR5_D12;
    kh_core core;
    kh_core_dh(&core, cfg);
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    std::mt19937_64 g(17);
    std::uniform_real_distribution<double> u(0, 1);
    double q[kN][KH_DH_MAX_JOINTS] = {};
    int64_t codes[kN][KH_DH_MAX_JOINTS] = {};
    for (uint32_t i = 0; i < kN; i++)
        for (unsigned j = 0; j < cfg->n_joints; j++) {
            const int f = cfg->prismatic[j] ? cfg->len_frac : cfg->angle_frac;
            const double lo = std::ldexp((double)cfg->lo[j], -f), hi = std::ldexp((double)cfg->hi[j], -f);
            q[i][j] = lo + (hi - lo) * u(g);
            codes[i][j] = (int64_t)std::nearbyint(std::ldexp(q[i][j], f));  // ties to even (default mode)
        }
    q[2][0] = std::ldexp((double)(cfg->hi[0] + 1), -cfg->angle_frac);  // past the limit, inside the word
    codes[2][0] = cfg->hi[0] + 1;
    kh_pose out[kN];
    kh_dh_pose_fx fx[kN];
    ASSERT_EQ(kh_dh_double(&d, cfg, q, kN, out, kTimeout), KH_OK);
    ASSERT_EQ(kh_dh_fx(&d, cfg, codes, kN, fx, kTimeout), KH_OK);
    for (uint32_t i = 0; i < kN; i++) {
        if (i == 2) {
            EXPECT_EQ(out[i].status, KH_POSE_OUT_OF_RANGE);
            EXPECT_TRUE(std::isnan(out[i].p[0]) && std::isnan(out[i].r[8]));
            continue;
        }
        ASSERT_EQ(out[i].status, KH_POSE_OK) << i;
        for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], std::ldexp((double)fx[i].p[k], -cfg->pos_out_frac)) << i;
        for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], std::ldexp((double)fx[i].r[k], -cfg->axis_out_frac)) << i;
    }
    q[kN - 1][1] = NAN;
    EXPECT_EQ(kh_dh_double(&d, cfg, q, kN, out, kTimeout), KH_E_RANGE);
    q[kN - 1][1] = 1e6;  // beyond the input word
    EXPECT_EQ(kh_dh_double(&d, cfg, q, kN, out, kTimeout), KH_E_RANGE);
}

TEST(KernelsDouble, FloatingPointPosesAreTheFormatsValues)
{
    kh_core core;
    kh_dev d;
    double q5[kN][5], qd[kN][KH_FP_DH_MAX_JOINTS] = {};
    std::mt19937_64 g(19);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    for (uint32_t i = 0; i < kN; i++) {
        for (auto& v : q5[i]) v = angle(g);
        for (unsigned j = 0; j < kFpdh.n_joints; j++) qd[i][j] = angle(g);
    }
    q5[4][3] = 5000.0;  // outside the sin/cos domain
    kh_pose out[kN];
    kh_core_fk5(&core, &kFk5);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    ASSERT_EQ(kh_fk5_double(&d, &kFk5, q5, kN, out, kTimeout), KH_OK);
    for (uint32_t i = 0; i < kN; i++) {
        uint64_t b[5], p[3], r[9];
        for (int j = 0; j < 5; j++) b[j] = kh_fp_from_double(kFk5.f, q5[i][j]);
        const unsigned st = kh_fp_fk5(&kFk5, b, p, r);
        ASSERT_EQ(out[i].status, st ? KH_POSE_DOMAIN : KH_POSE_OK) << i;
        if (st) continue;
        for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], kh_fp_to_double(kFk5.f, p[k])) << i;
        for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], kh_fp_to_double(kFk5.f, r[k])) << i;
    }
    EXPECT_EQ(out[4].status, KH_POSE_DOMAIN);
    kh_core_fpdh(&core, &kFpdh);
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    ASSERT_EQ(kh_fpdh_double(&d, &kFpdh, qd, kN, out, kTimeout), KH_OK);
    for (uint32_t i = 0; i < kN; i++) {
        uint64_t b[KH_FP_DH_MAX_JOINTS] = {}, p[3], r[9];
        for (unsigned j = 0; j < kFpdh.n_joints; j++) b[j] = kh_fp_from_double(kFpdh.f, qd[i][j]);
        ASSERT_EQ(kh_fp_dh(&kFpdh, b, p, r), KH_FP_DH_OK) << i;
        ASSERT_EQ(out[i].status, KH_POSE_OK) << i;
        for (int k = 0; k < 3; k++) EXPECT_EQ(out[i].p[k], kh_fp_to_double(kFpdh.f, p[k])) << i;
        for (int k = 0; k < 9; k++) EXPECT_EQ(out[i].r[k], kh_fp_to_double(kFpdh.f, r[k])) << i;
    }
}

TEST(KernelsDouble, BipedLegThatDoesNotFitIsOutOfRangeAndTheOtherIsSolved)
{
    const kh_biped_cfg* cfg = &KH_BIPED_IK16;
    kh_core core;
    kh_core_biped(&core, cfg);
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    const double big = std::ldexp(1.0, cfg->in_width - 1 - cfg->in_frac);  // one past the largest x
    // a reachable leg on the right (|(x, z)| = 100.5 < l1 + l2), an x too large on the left
    kh_leg_target in[1][2] = {{{10, 20, 100, 60, 60}, {big, 0, 100, 60, 60}}};
    kh_leg_angles out[1][2];
    ASSERT_EQ(kh_biped_double(&d, cfg, in, 1, out, kTimeout), KH_OK);
    EXPECT_EQ(out[0][1].flags, KH_IK_OUT_OF_RANGE);
    for (double a : {out[0][1].front[0], out[0][1].front[1], out[0][1].side[0], out[0][1].side[1], out[0][1].side[2]})
        EXPECT_TRUE(std::isnan(a));
    kh_ik_leg_in codes;
    ASSERT_EQ(kh_biped_codes(cfg, &in[0][0], &codes), 1);
    kh_ik_leg_out want;
    kh_biped_leg(cfg, &codes, &want);
    ASSERT_EQ(out[0][0].flags, want.flags);
    ASSERT_EQ(want.flags, KH_IK_OK);
    for (int a = 0; a < 2; a++) EXPECT_EQ(out[0][0].front[a], std::ldexp((double)want.front[a], -cfg->angle_frac));
    for (int a = 0; a < 3; a++) EXPECT_EQ(out[0][0].side[a], std::ldexp((double)want.side[a], -cfg->angle_frac));
    in[0][0].z = NAN;
    EXPECT_EQ(kh_biped_double(&d, cfg, in, 1, out, kTimeout), KH_E_RANGE);
}

}  // namespace
