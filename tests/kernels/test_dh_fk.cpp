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

double chain_bound(const kh::Robot &r)
{
    return r.reach() + r.base.block<3, 1>(0, 3).norm() + r.tool.block<3, 1>(0, 3).norm();
}

// q rounded half to even to the input format, as kinhls does
int64_t to_input(const kh_dh_cfg *c, unsigned j, double q)
{
    return static_cast<int64_t>(std::nearbyint(std::ldexp(q, c->prismatic[j] ? c->len_frac : c->angle_frac)));
}
double from_input(const kh_dh_cfg *c, unsigned j, int64_t v)
{
    return std::ldexp(static_cast<double>(v), -(c->prismatic[j] ? c->len_frac : c->angle_frac));
}

struct Errors {
    double pos = 0, rot = 0, pos_e2e = 0, rot_e2e = 0, pos_sum = 0;
    long n = 0, bad_status = 0;
};

// One configuration: the model at the rounded q against the reference at the rounded q
// (arithmetic) and at the exact q (end to end).
void run_one(const kh_dh_cfg *c, const kh::Robot &r, const double *q, Errors &e)
{
    int64_t qi[KH_DH_MAX_JOINTS] = {0}, p[3], rr[9];
    double qr[KH_DH_MAX_JOINTS] = {0};
    for (unsigned j = 0; j < c->n_joints; j++) {
        qi[j] = to_input(c, j, q[j]);
        qr[j] = from_input(c, j, qi[j]);
    }
    uint32_t oor = 0;
    const unsigned st = kh_dh_fk(c, qi, p, rr, &oor);
    if (st != KH_DH_OK) {
        e.bad_status++;
        return;
    }
    const Eigen::Isometry3d T = kh::ref_fk(r, qr), T2 = kh::ref_fk(r, q);
    for (int k = 0; k < 3; k++) {
        const double pk = std::ldexp(static_cast<double>(p[k]), -c->pos_out_frac);
        e.pos = std::max(e.pos, std::fabs(pk - T.translation()(k)));
        e.pos_e2e = std::max(e.pos_e2e, std::fabs(pk - T2.translation()(k)));
        e.pos_sum += std::fabs(pk - T.translation()(k));
        for (int i = 0; i < 3; i++) {
            const double rk = std::ldexp(static_cast<double>(rr[3 * k + i]), -c->axis_out_frac);
            e.rot = std::max(e.rot, std::fabs(rk - T.linear()(k, i)));
            e.rot_e2e = std::max(e.rot_e2e, std::fabs(rk - T2.linear()(k, i)));
        }
    }
    e.n++;
}

Errors sweep(const kh_dh_cfg *c, const kh::Robot &r, long count, uint64_t seed)
{
    Errors e;
    std::mt19937_64 g(seed);
    const std::size_t n = r.links.size();
    std::vector<double> q(n);
    // corners: every joint at each limit and at 0 (if inside), in all 3^n combinations for small n
    // (capped), then uniform random values within the limits
    long corners = 1;
    for (std::size_t j = 0; j < n && corners < 6561; j++) corners *= 3;
    for (long k = 0; k < corners; k++) {
        long m = k;
        for (std::size_t j = 0; j < n; j++, m /= 3) {
            const kh::RobotLink &l = r.links[j];
            q[j] = m % 3 == 0 ? l.lo : m % 3 == 1 ? l.hi : std::min(std::max(0.0, l.lo), l.hi);
        }
        run_one(c, r, q.data(), e);
    }
    for (long t = 0; t < count; t++) {
        for (std::size_t j = 0; j < n; j++)
            q[j] = std::uniform_real_distribution<double>(r.links[j].lo, r.links[j].hi)(g);
        run_one(c, r, q.data(), e);
    }
    return e;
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
        expect_within_bounds(k.cfg, r, sweep(k.cfg, r, 100000 / KH_TEST_SCALE, 42), k.arith);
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
        const Errors e = sweep(&c, r, 10000 / KH_TEST_SCALE, 1000 + k);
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
    const Errors e = sweep(&c, r, 1000, 7);
    EXPECT_GT(e.pos, dh_pos_bound(&c, chain_bound(r)));
}

}  // namespace
