// bench_kernels.cpp - results per second on this CPU of the C models beside double-precision
// software: the biped IK (hls/kernels/kh_biped_ik.c, ik8 and ik16) against the same formulas in
// double and libm and in the long-double reference (host/ref/kh_ref_biped.hpp); seed 002's
// floating-point kernel (kh_fp_fk5.c) and the floating-point DH chain (kh_fp_dh.c) in their
// formats, whose double-precision counterparts (Eigen, KDL) are bench_dh's dh_fk/<robot>/eigen
// and /kdl. One item is one core item: both legs (10 angles), or one pose. Each run cycles
// through 4096 random inputs drawn once. items_per_second = items per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "kh_biped_ik.h"
#include "kh_biped_ik16.h"
#include "kh_biped_ik8.h"
#include "kh_fp.h"
#include "kh_fp_dh.h"
#include "kh_fp_fk5.h"
#include "kh_fp_fp24.h"
#include "kh_fp_fp32.h"
#include "kh_fp_fp64.h"
#include "kh_fpdh_puma560_fp32.h"
#include "kh_ref_biped.hpp"

namespace {

constexpr int kItems = 4096;

// Feet within the seed's workspace: |x|, |y| <= 40, z in [-110, -20] (legs of 60 and 60 in the
// length unit), so that most legs are reachable and every angle is computed.
struct Feet {
    std::vector<double> v;  // per item: xr yr zr xl yl zl
    Feet()
    {
        std::mt19937_64 g(5);
        std::uniform_real_distribution<double> xy(-40, 40), z(-110, -20);
        for (int i = 0; i < kItems; i++)
            for (int k = 0; k < 2; k++) v.insert(v.end(), {xy(g), xy(g), z(g)});
    }
};
constexpr double kL1 = 60, kL2 = 60;

void biped_c_model(benchmark::State& st, const kh_biped_cfg* c)
{
    const Feet f;
    std::vector<kh_ik_leg_in> in(2 * kItems);
    const double s = std::ldexp(1.0, c->in_frac);
    for (int i = 0; i < 2 * kItems; i++)
        in[i] = {static_cast<int32_t>(std::nearbyint(f.v[3 * i] * s)), static_cast<int32_t>(std::nearbyint(f.v[3 * i + 1] * s)),
                 static_cast<int32_t>(std::nearbyint(f.v[3 * i + 2] * s)), static_cast<int32_t>(kL1 * s),
                 static_cast<int32_t>(kL2 * s)};
    kh_ik_leg_out out[2];
    std::size_t k = 0;
    for (auto _ : st) {
        kh_biped_ik(c, &in[2 * k], out);
        benchmark::DoNotOptimize(out);
        k = (k + 1) % kItems;
    }
    st.SetItemsProcessed(st.iterations());
}

template <class T> void biped_ref(benchmark::State& st)
{
    const Feet f;
    std::vector<T> v(f.v.begin(), f.v.end());
    std::size_t k = 0;
    for (auto _ : st) {
        for (int leg = 0; leg < 2; leg++) {
            const T* p = &v[6 * k + 3 * leg];
            auto r = kh::ref::biped_leg_in<T>(p[0], p[1], p[2], static_cast<T>(kL1), static_cast<T>(kL2));
            benchmark::DoNotOptimize(r);
        }
        k = (k + 1) % kItems;
    }
    st.SetItemsProcessed(st.iterations());
}

std::vector<uint64_t> random_angles(kh_fp_fmt f, unsigned n)
{
    std::mt19937_64 g(9);
    std::uniform_real_distribution<double> a(-3.14, 3.14);
    std::vector<uint64_t> q(static_cast<std::size_t>(kItems) * n);
    for (auto& x : q) x = kh_fp_from_double(f, a(g));
    return q;
}

void fk5_c_model(benchmark::State& st, kh_fp_fk5_cfg c)
{
    const auto q = random_angles(c.f, 5);
    uint64_t p[3], r[9];
    std::size_t k = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(kh_fp_fk5(&c, &q[5 * k], p, r));
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(r);
        k = (k + 1) % kItems;
    }
    st.SetItemsProcessed(st.iterations());
}

void fpdh_c_model(benchmark::State& st)
{
    static const kh_fp_dh_cfg c = KH_FPDH_PUMA560_FP32;
    const auto q = random_angles(c.f, c.n_joints);
    uint64_t p[3], r[9];
    std::size_t k = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(kh_fp_dh(&c, &q[c.n_joints * k], p, r));
        benchmark::DoNotOptimize(p);
        benchmark::DoNotOptimize(r);
        k = (k + 1) % kItems;
    }
    st.SetItemsProcessed(st.iterations());
}

#define KH_FK5_CFG(F) kh_fp_fk5_cfg{KH_FP_##F##_FMT, KH_FP_##F##_FMT, KH_FP_##F##_FK5_D1, KH_FP_##F##_FK5_D2, KH_FP_##F##_FK5_L2}

int register_all()
{
    benchmark::RegisterBenchmark("biped_ik/c_model_ik8", biped_c_model, &KH_BIPED_IK8);
    benchmark::RegisterBenchmark("biped_ik/c_model_ik16", biped_c_model, &KH_BIPED_IK16);
    benchmark::RegisterBenchmark("biped_ik/double_libm", biped_ref<double>);
    benchmark::RegisterBenchmark("biped_ik/long_double_ref", biped_ref<long double>);
    benchmark::RegisterBenchmark("fp_fk5/sanchez5/c_model_fp24", fk5_c_model, KH_FK5_CFG(FP24));
    benchmark::RegisterBenchmark("fp_fk5/sanchez5/c_model_fp32", fk5_c_model, KH_FK5_CFG(FP32));
    benchmark::RegisterBenchmark("fp_fk5/sanchez5/c_model_fp64", fk5_c_model, KH_FK5_CFG(FP64));
    benchmark::RegisterBenchmark("fpdh/puma560/c_model_fp32", fpdh_c_model);
    return 0;
}
const int registered = register_all();

}  // namespace

BENCHMARK_MAIN();
