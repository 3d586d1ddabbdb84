// test_dh_fk.cpp - DH forward kinematics C model (hls/kernels/kh_dh_fk.c) against the Eigen
// double reference (host/ref/kh_ref_dh.hpp): every built-in robot in every arithmetic
// configuration (the compiled headers, as an HLS flow uses them), and random robots through the
// configurations a host loads at run time. Bounds: dh_bounds.h.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "dh_bounds.h"
#include "dh_sweep.h"
#include "kh_dh_config.hpp"
#include "kh_dh_fk.h"
#include "kh_ref_dh.hpp"
#include "kh_robot.hpp"
#define KH_DH_KERNEL(robot, arith, sym) static_assert(sizeof(sym) > 0, "");
#include "dh_kernels.inc"  // every kh_dh_<robot>_<arith>.h
#undef KH_DH_KERNEL

#ifndef KH_TEST_SCALE
#define KH_TEST_SCALE 1  // the sanitizer build divides the sweeps (CMakeLists.txt)
#endif

namespace {

using namespace dh_test;

const auto conventional = [](const kh_dh_cfg *c, const int64_t *q, int64_t *p, int64_t *r, uint32_t *oor) {
    return kh_dh_fk(c, q, p, r, oor);
};

struct Kernel {
    const char *robot, *arith;
    const kh_dh_cfg *cfg;
};

const std::vector<Kernel> &builtin_kernels()
{
    static const std::vector<Kernel> k = {
#define KH_DH_KERNEL(robot, arith, sym) {#robot, #arith, &sym},
#include "dh_kernels.inc"
#undef KH_DH_KERNEL
    };
    return k;
}

void expect_within_bounds(const kh_dh_cfg *c, const kh::Robot &r, const Errors &e, const char *arith)
{
    const bool d32 = std::string(arith) == "d32";
    const double B = chain_bound(r), reach = r.reach();
    EXPECT_EQ(e.bad_status, 0) << "a status other than ok inside the limits";
    EXPECT_LE(e.pos, dh_pos_bound(c, B));
    EXPECT_LE(e.rot, dh_rot_bound(c));
    EXPECT_LE(e.pos_e2e, dh_pos_bound(c, B) + dh_input_bound(c, B));
    EXPECT_LE(e.rot_e2e, dh_rot_bound(c) + dh_input_bound(c, 1.0));
    if (d32) {
        EXPECT_LE(e.pos_e2e, DH_D32_POS_REL * reach);
        EXPECT_LE(e.rot_e2e, DH_D32_ROT);
    }
    std::printf("    %-10s %-3s: %ld poses, position max %.3g (%.3g x reach; bound %.3g), mean %.3g,"
                " end to end %.3g x reach; rotation max %.3g (bound %.3g), end to end %.3g\n",
                r.name.c_str(), arith, e.n, e.pos, e.pos / reach, dh_pos_bound(c, B),
                e.pos_sum / (3.0 * e.n), e.pos_e2e / reach, e.rot, dh_rot_bound(c), e.rot_e2e);
}

TEST(DhFkModel, BuiltinRobotsEveryConfigurationWithinTheWrittenBoundOn100kPoses)
{
    ASSERT_GE(builtin_kernels().size(), 8u);
    for (const Kernel &k : builtin_kernels()) {
        SCOPED_TRACE(std::string(k.robot) + "_" + k.arith);
        const kh::Robot r = kh::load_robot(k.robot);
        ASSERT_EQ(r.links.size(), k.cfg->n_joints);
        expect_within_bounds(k.cfg, r, sweep(conventional, k.cfg, r, 100000 / KH_TEST_SCALE, 42), k.arith);
    }
}

TEST(DhFkModel, RandomRobotsThroughRunTimeConfigurationsWithinTheWrittenBound)
{
    namespace fs = std::filesystem;
    int robots = 0;
    long poses = 0;
    for (int k = 0;; k++) {
        const std::string base = std::string(KH_DH_RANDOM_DIR) + "/rand_" + std::to_string(k);
        if (!fs::exists(base + ".yaml"))
            break;
        SCOPED_TRACE(base);
        const kh::Robot r = kh::load_robot_file(base + ".yaml");
        kh_dh_cfg c;
        std::string err;
        ASSERT_TRUE(kh::dh_config_from_file(base + "_d32/kh_dh_rand_" + std::to_string(k) + "_d32.json", c, err)) << err;
        const Errors e = sweep(conventional, &c, r, 10000 / KH_TEST_SCALE, 1000 + k);
        expect_within_bounds(&c, r, e, "d32");
        robots++;
        poses += e.n;
    }
    EXPECT_GE(robots, 50);
    EXPECT_GE(poses, 500000 / KH_TEST_SCALE);
}

TEST(DhFkModel, RunTimeConfigurationEqualsTheCompiledHeader)
{
    for (const Kernel &k : builtin_kernels()) {
        SCOPED_TRACE(std::string(k.robot) + "_" + k.arith);
        kh_dh_cfg c;
        std::string err;
        const std::string tag = std::string(k.robot) + "_" + k.arith;
        ASSERT_TRUE(kh::dh_config_from_file(std::string(KH_DH_GEN_DIR) + "/" + tag + "/kh_dh_" + tag + ".json", c, err)) << err;
        const kh_dh_cfg &h = *k.cfg;
        EXPECT_EQ(c.n_joints, h.n_joints);
        EXPECT_EQ(c.n_ops, h.n_ops);
        EXPECT_EQ(c.iters, h.iters);
        EXPECT_EQ(c.n_csd, h.n_csd);
        EXPECT_EQ(c.iw, h.iw);
        EXPECT_EQ(c.zw, h.zw);
        EXPECT_EQ(c.out_shift, h.out_shift);
        EXPECT_EQ(c.angle_frac, h.angle_frac);
        EXPECT_EQ(c.len_frac, h.len_frac);
        EXPECT_EQ(c.len_shift, h.len_shift);
        EXPECT_EQ(c.pos_out_frac, h.pos_out_frac);
        EXPECT_EQ(c.pi_z, h.pi_z);
        for (unsigned j = 0; j < KH_DH_MAX_JOINTS; j++) {
            EXPECT_EQ(c.offset[j], h.offset[j]);
            EXPECT_EQ(c.lo[j], h.lo[j]);
            EXPECT_EQ(c.hi[j], h.hi[j]);
            EXPECT_EQ(c.n_red[j], h.n_red[j]);
        }
        for (unsigned j = 0; j < KH_ROT_MAX_ITERS; j++) EXPECT_EQ(c.atan[j], h.atan[j]);
        for (unsigned j = 0; j < KH_ROT_MAX_CSD; j++) EXPECT_EQ(c.csd_shift[j] * c.csd_sign[j], h.csd_shift[j] * h.csd_sign[j]);
        for (unsigned i = 0; i < 4; i++)
            for (unsigned j = 0; j < 3; j++) EXPECT_EQ(c.init[i][j], h.init[i][j]);
        for (unsigned n = 0; n < h.n_ops; n++) {
            EXPECT_EQ(c.ops[n].kind, h.ops[n].kind);
            EXPECT_EQ(c.ops[n].axis, h.ops[n].axis);
            EXPECT_EQ(c.ops[n].joint, h.ops[n].joint);
            EXPECT_EQ(c.ops[n].pre, h.ops[n].pre);
            EXPECT_EQ(c.ops[n].live, h.ops[n].live);
            EXPECT_EQ(c.ops[n].sigma, h.ops[n].sigma);
            EXPECT_EQ(c.ops[n].value, h.ops[n].value);
        }
    }
}

TEST(DhFkModel, JointOutsideItsLimitsGivesOutOfRangeAndNoPose)
{
    for (const Kernel &k : builtin_kernels()) {
        SCOPED_TRACE(std::string(k.robot) + "_" + k.arith);
        const kh_dh_cfg *c = k.cfg;
        for (unsigned j = 0; j < c->n_joints; j++) {
            for (int side = 0; side < 2; side++) {
                int64_t q[KH_DH_MAX_JOINTS] = {0}, p[3] = {1, 1, 1}, r[9];
                for (unsigned i = 0; i < c->n_joints; i++) q[i] = (c->lo[i] + c->hi[i]) / 2;
                q[j] = side ? c->hi[j] + 1 : c->lo[j] - 1;  // one input unit outside
                uint32_t oor = 0;
                EXPECT_EQ(kh_dh_fk(c, q, p, r, &oor), KH_DH_OUT_OF_RANGE);
                EXPECT_EQ(oor, 1u << j);
                for (int i = 0; i < 3; i++) EXPECT_EQ(p[i], 0);
                for (int i = 0; i < 9; i++) EXPECT_EQ(r[i], 0);
                q[j] = side ? c->hi[j] : c->lo[j];  // on the limit: inside
                EXPECT_EQ(kh_dh_fk(c, q, p, r, &oor), KH_DH_OK);
                EXPECT_EQ(oor, 0u);
            }
        }
    }
}

TEST(DhFkModel, TheRejectionIsNotAStub)
{
    // a configuration with one operation removed must break the bound: the comparison can fail
    const Kernel &k = builtin_kernels().front();
    kh_dh_cfg c = *k.cfg;
    const kh::Robot r = kh::load_robot(k.robot);
    for (unsigned n = 0; n < c.n_ops; n++)
        if (c.ops[n].kind == KH_DH_ADD_CONST) {
            c.ops[n].value += c.ops[n].value / 1000 + 1000;
            break;
        }
    const Errors e = sweep(conventional, &c, r, 1000, 7);
    EXPECT_GT(e.pos, dh_pos_bound(&c, chain_bound(r)));
}

}  // namespace
