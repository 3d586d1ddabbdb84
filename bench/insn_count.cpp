// insn_count.cpp - the work whose instructions scripts/insn_count.py counts under valgrind's
// callgrind (--toggle-collect=<function>): for a CPU without an FPU, the fixed-point C model of a
// kinematics kernel beside the same kinematics in double precision with libm. Each kh_count_*
// function runs N items (inputs prepared before it, outside the count); the script divides the
// instructions counted inside it by N. Counted on this machine's x86-64 build: a proxy for an
// embedded core's instruction count, not that count.
//
//   insn_count biped_model|biped_double|dh_model|dh_double N
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "kh_biped_ik.h"
#include "kh_biped_ik8.h"
#include "kh_dh_fk.h"
#include "kh_dh_ur5_d32.h"
#include "kh_ref_biped.hpp"
#include "kh_ref_dh.hpp"
#include "kh_robot.hpp"

namespace {
volatile int64_t sink;  // keeps each result alive
}

// both legs of n items of the seed's workspace (legs of 60 and 60), codes of ik8
extern "C" __attribute__((noinline)) void kh_count_biped_model(const kh_ik_leg_in* in, int n)
{
    kh_ik_leg_out out[2];
    for (int i = 0; i < n; i++) {
        kh_biped_ik(&KH_BIPED_IK8, &in[2 * i], out);
        sink = out[0].side[0] + out[1].side[0];
    }
}

extern "C" __attribute__((noinline)) void kh_count_biped_double(const double* v, int n)
{
    for (int i = 0; i < n; i++)
        for (int leg = 0; leg < 2; leg++) {
            const double* p = &v[6 * i + 3 * leg];
            const auto r = kh::ref::biped_leg_in<double>(p[0], p[1], p[2], 60.0, 60.0);
            sink = static_cast<int64_t>(r.side[0] * 1e6);
        }
}

extern "C" __attribute__((noinline)) void kh_count_dh_model(const int64_t (*q)[KH_DH_MAX_JOINTS], int n)
{
    int64_t p[3], r[9];
    uint32_t oor = 0;
    for (int i = 0; i < n; i++) {
        kh_dh_fk(&KH_DH_UR5_D32, q[i], p, r, &oor);
        sink = p[0] + r[0];
    }
}

extern "C" __attribute__((noinline)) void kh_count_dh_double(const kh::Robot* robot, const double (*q)[KH_DH_MAX_JOINTS],
                                                              int n)
{
    for (int i = 0; i < n; i++) {
        const Eigen::Isometry3d T = kh::ref_fk(*robot, q[i]);
        sink = static_cast<int64_t>(T.translation()(0) * 1e6);
    }
}

int main(int argc, char** argv)
{
    const int n = argc == 3 ? std::atoi(argv[2]) : 0;
    if (n <= 0) {
        std::fprintf(stderr, "usage: insn_count biped_model|biped_double|dh_model|dh_double N\n");
        return 2;
    }
    std::mt19937_64 g(3);
    const char* what = argv[1];
    if (!std::strncmp(what, "biped", 5)) {
        std::uniform_real_distribution<double> xy(-40, 40), z(-110, -20);
        std::vector<double> v;
        for (int i = 0; i < 2 * n; i++) v.insert(v.end(), {xy(g), xy(g), z(g)});
        std::vector<kh_ik_leg_in> in(2 * n);
        for (int i = 0; i < 2 * n; i++)  // ik8: in_frac 0, so the codes are the rounded values
            in[i] = {static_cast<int32_t>(std::nearbyint(v[3 * i])), static_cast<int32_t>(std::nearbyint(v[3 * i + 1])),
                     static_cast<int32_t>(std::nearbyint(v[3 * i + 2])), 60, 60};
        if (!std::strcmp(what, "biped_model")) kh_count_biped_model(in.data(), n);
        else if (!std::strcmp(what, "biped_double")) kh_count_biped_double(v.data(), n);
        else return 2;
        return 0;
    }
    const kh::Robot robot = kh::load_robot("ur5");
    const kh_dh_cfg& c = KH_DH_UR5_D32;
    std::vector<double> qd(static_cast<std::size_t>(n) * KH_DH_MAX_JOINTS, 0.0);
    std::vector<int64_t> qi(qd.size(), 0);
    for (int i = 0; i < n; i++)
        for (unsigned j = 0; j < c.n_joints; j++) {
            const double lo = robot.links[j].lo, hi = robot.links[j].hi;
            qd[i * KH_DH_MAX_JOINTS + j] = std::uniform_real_distribution<double>(lo, hi)(g);
            qi[i * KH_DH_MAX_JOINTS + j] =
                static_cast<int64_t>(std::nearbyint(std::ldexp(qd[i * KH_DH_MAX_JOINTS + j], c.prismatic[j] ? c.len_frac : c.angle_frac)));
        }
    if (!std::strcmp(what, "dh_model"))
        kh_count_dh_model(reinterpret_cast<const int64_t(*)[KH_DH_MAX_JOINTS]>(qi.data()), n);
    else if (!std::strcmp(what, "dh_double"))
        kh_count_dh_double(&robot, reinterpret_cast<const double(*)[KH_DH_MAX_JOINTS]>(qd.data()), n);
    else
        return 2;
    return 0;
}
