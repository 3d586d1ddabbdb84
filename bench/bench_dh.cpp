// bench_dh.cpp - poses per second of the DH forward kinematics on this CPU: the Eigen reference
// (host/ref/kh_ref_dh.hpp), Orocos KDL's recursive chain solver (host/ref/kh_ref_kdl.hpp), and
// the C model (hls/kernels/kh_dh_fk.c, the d32 and d12 configurations; the bit-accurate
// integer model, not a fast software path). Each run cycles through 4096 random joint vectors
// within the limits, drawn once. items_per_second = poses per second.
#include <benchmark/benchmark.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/jntarray.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kh_dh_fk.h"
#include "kh_ref_dh.hpp"
#include "kh_ref_kdl.hpp"
#include "kh_robot.hpp"
#define KH_DH_KERNEL(robot, arith, sym) static_assert(sizeof(sym) > 0, "");
#include "dh_kernels.inc"
#undef KH_DH_KERNEL

namespace {

constexpr int kPoses = 4096;

std::vector<std::vector<double>> random_joints(const kh::Robot &r)
{
    std::mt19937_64 g(7);
    std::vector<std::vector<double>> qs(kPoses, std::vector<double>(r.links.size()));
    for (auto &q : qs)
        for (std::size_t j = 0; j < q.size(); j++)
            q[j] = std::uniform_real_distribution<double>(r.links[j].lo, r.links[j].hi)(g);
    return qs;
}

void eigen_ref(benchmark::State &st, const char *robot)
{
    const kh::Robot r = kh::load_robot(robot);
    const auto qs = random_joints(r);
    std::size_t k = 0;
    for (auto _ : st) {
        Eigen::Isometry3d T = kh::ref_fk(r, qs[k].data());
        benchmark::DoNotOptimize(T);
        k = (k + 1) % kPoses;
    }
    st.SetItemsProcessed(st.iterations());
}

void kdl(benchmark::State &st, const char *robot)
{
    const kh::Robot r = kh::load_robot(robot);
    const auto qs = random_joints(r);
    const KDL::Chain c = kh::kdl_chain(r);
    KDL::ChainFkSolverPos_recursive solver(c);
    std::vector<KDL::JntArray> jq(kPoses, KDL::JntArray(static_cast<unsigned>(r.links.size())));
    for (int k = 0; k < kPoses; k++)
        for (std::size_t j = 0; j < r.links.size(); j++) jq[k](static_cast<unsigned>(j)) = qs[k][j];
    KDL::Frame f;
    std::size_t k = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(solver.JntToCart(jq[k], f));
        benchmark::DoNotOptimize(f);
        k = (k + 1) % kPoses;
    }
    st.SetItemsProcessed(st.iterations());
}

void c_model(benchmark::State &st, const char *robot, const kh_dh_cfg *c)
{
    const kh::Robot r = kh::load_robot(robot);
    const auto qs = random_joints(r);
    std::vector<std::vector<int64_t>> qi(kPoses, std::vector<int64_t>(KH_DH_MAX_JOINTS, 0));
    for (int k = 0; k < kPoses; k++)
        for (unsigned j = 0; j < c->n_joints; j++)
            qi[k][j] = static_cast<int64_t>(std::nearbyint(std::ldexp(qs[k][j], c->prismatic[j] ? c->len_frac : c->angle_frac)));
    int64_t p[3], rr[9];
    uint32_t oor = 0;
    std::size_t k = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(kh_dh_fk(c, qi[k].data(), p, rr, &oor));
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(rr);
        k = (k + 1) % kPoses;
    }
    st.SetItemsProcessed(st.iterations());
}

int register_all()
{
#define KH_DH_KERNEL(robot, arith, sym)                                                           \
    benchmark::RegisterBenchmark("dh_fk/" #robot "/c_model_" #arith, c_model, #robot, &sym);
#include "dh_kernels.inc"
#undef KH_DH_KERNEL
    for (const char *robot : {"puma560", "ur5", "panda", "sanchez5"}) {
        benchmark::RegisterBenchmark((std::string("dh_fk/") + robot + "/eigen").c_str(), eigen_ref, robot);
        benchmark::RegisterBenchmark((std::string("dh_fk/") + robot + "/kdl").c_str(), kdl, robot);
    }
    return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
