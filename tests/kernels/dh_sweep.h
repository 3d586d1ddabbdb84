// dh_sweep.h - the sweep shared by the DH model tests: a model (any callable with kh_dh_fk's
// signature) at the joint values rounded to the input format, against the Eigen reference at the
// rounded values (the arithmetic alone) and at the exact ones (end to end); corners first
// (every joint at each limit and at 0), then uniform random values within the limits.
#ifndef DH_SWEEP_H
#define DH_SWEEP_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "kh_dh_fk.h"
#include "kh_ref_dh.hpp"
#include "kh_robot.hpp"

namespace dh_test {

inline double chain_bound(const kh::Robot &r)
{
    return r.reach() + r.base.block<3, 1>(0, 3).norm() + r.tool.block<3, 1>(0, 3).norm();
}

// q rounded half to even to the input format, as kinhls does
inline int64_t to_input(const kh_dh_cfg *c, unsigned j, double q)
{
    return static_cast<int64_t>(std::nearbyint(std::ldexp(q, c->prismatic[j] ? c->len_frac : c->angle_frac)));
}
inline double from_input(const kh_dh_cfg *c, unsigned j, int64_t v)
{
    return std::ldexp(static_cast<double>(v), -(c->prismatic[j] ? c->len_frac : c->angle_frac));
}

struct Errors {
    double pos = 0, rot = 0, pos_e2e = 0, rot_e2e = 0, pos_sum = 0;
    long n = 0, bad_status = 0;
};

// One configuration: the model at the rounded q against the reference at the rounded q
// (arithmetic) and at the exact q (end to end).
template <class Model>
void run_one(const Model &model, const kh_dh_cfg *c, const kh::Robot &r, const double *q, Errors &e)
{
    int64_t qi[KH_DH_MAX_JOINTS] = {0}, p[3], rr[9];
    double qr[KH_DH_MAX_JOINTS] = {0};
    for (unsigned j = 0; j < c->n_joints; j++) {
        qi[j] = to_input(c, j, q[j]);
        qr[j] = from_input(c, j, qi[j]);
    }
    uint32_t oor = 0;
    const unsigned st = model(c, qi, p, rr, &oor);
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

template <class Model>
Errors sweep(const Model &model, const kh_dh_cfg *c, const kh::Robot &r, long count, uint64_t seed)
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
        run_one(model, c, r, q.data(), e);
    }
    for (long t = 0; t < count; t++) {
        for (std::size_t j = 0; j < n; j++)
            q[j] = std::uniform_real_distribution<double>(r.links[j].lo, r.links[j].hi)(g);
        run_one(model, c, r, q.data(), e);
    }
    return e;
}

}  // namespace dh_test

#endif /* DH_SWEEP_H */
