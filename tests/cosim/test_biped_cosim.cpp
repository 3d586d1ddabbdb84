// test_biped_cosim.cpp - the generated pipelined biped IK RTL == the C model, bit for bit.
// Built once per kernel spec and variant with KH_VTOP / KH_VTOP_H, KH_CFG / KH_CFG_H, KH_PIPE
// (1 streaming: the pipeline or the dataflow graph at II KH_II; 0 folded), KH_CYCLES (latency,
// or cycles per solution), KH_II, KH_TEST_NAME.
#ifndef KH_TAKE_WAIT
#define KH_TAKE_WAIT 0  // the manifest's take_wait: a core that takes an offered item at once
#endif
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include KH_CFG_H
#include KH_VTOP_H
#include "cosim_main.h"

namespace {

const kh_biped_cfg& C = KH_CFG;
const unsigned AO = C.angle_frac + 4;

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }
uint64_t mask(int64_t v, unsigned w) { return (uint64_t)v & ((1ull << w) - 1); }

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        std::array<kh_ik_leg_in, 2> leg{};
    };
    struct Out {
        std::array<int64_t, 10> th{};
        unsigned flags_r = 0, flags_l = 0;
        bool operator==(const Out& o) const { return th == o.th && flags_r == o.flags_r && flags_l == o.flags_l; }
    };
    static void drive(Top& t, const In& in)
    {
        const auto &r = in.leg[0], &l = in.leg[1];
        t.s_xr = mask(r.x, C.in_width), t.s_yr = mask(r.y, C.in_width), t.s_zr = mask(r.z, C.in_width);
        t.s_l1r = mask(r.l1, C.len_width), t.s_l2r = mask(r.l2, C.len_width);
        t.s_xl = mask(l.x, C.in_width), t.s_yl = mask(l.y, C.in_width), t.s_zl = mask(l.z, C.in_width);
        t.s_l1l = mask(l.l1, C.len_width), t.s_l2l = mask(l.l2, C.len_width);
    }
    static Out read(const Top& t)
    {
        Out o;
        const uint64_t v[10] = {t.m_th1, t.m_th2, t.m_th3, t.m_th4, t.m_th5,
                                t.m_th6, t.m_th7, t.m_th8, t.m_th9, t.m_th10};
        for (int i = 0; i < 10; i++) o.th[i] = sext(v[i], AO);
        o.flags_r = t.m_flags_r;
        o.flags_l = t.m_flags_l;
        return o;
    }
    static Out model(const In& in)
    {
        kh_ik_leg_out r[2];
        kh_biped_ik(&C, in.leg.data(), r);
        EXPECT_EQ((r[0].flags | r[1].flags) & (KH_IK_EINTERNAL | KH_IK_OUT_OF_RANGE), 0u);
        Out o;
        o.th = {r[0].front[0], r[0].front[1], r[1].front[0], r[1].front[1], r[0].side[0],
                r[0].side[1], r[0].side[2], r[1].side[0], r[1].side[1], r[1].side[2]};
        o.flags_r = r[0].flags;
        o.flags_l = r[1].flags;
        return o;
    }
    static std::string show(const In& in)
    {
        std::ostringstream s;
        for (const auto& l : in.leg) s << "(" << l.x << "," << l.y << "," << l.z << "," << l.l1 << "," << l.l2 << ")";
        return s.str();
    }
    static std::string show(const Out& o)
    {
        std::ostringstream s;
        for (auto v : o.th) s << v << " ";
        s << "flags " << o.flags_r << "/" << o.flags_l;
        return s.str();
    }
};

using H = kh::cosim::Harness<Adapter>;

int32_t rand_s(std::mt19937_64& g, unsigned w) { return (int32_t)sext(g(), w); }
int32_t rand_u(std::mt19937_64& g, unsigned w) { return (int32_t)(g() & ((1ull << w) - 1)); }

kh_ik_leg_in rand_leg(std::mt19937_64& g)
{
    kh_ik_leg_in l{rand_s(g, C.in_width), rand_s(g, C.in_width), rand_s(g, C.in_width),
                   rand_u(g, C.len_width), rand_u(g, C.len_width)};
    if (g() % 2) {  // half of them: a foot inside the reachable annulus
        const double lo = std::fabs((double)(l.l1 - l.l2)), hi = (double)(l.l1 + l.l2);
        const double r = lo + (hi - lo) * (double)(g() >> 11) / 9007199254740992.0;
        const double ph = 6.283185307179586 * (double)(g() >> 11) / 9007199254740992.0;
        const double lim = std::ldexp(1.0, C.in_width - 1) - 1;
        l.x = (int32_t)std::fmax(-lim, std::fmin(lim, std::round(r * std::sin(ph))));
        l.z = (int32_t)std::fmax(-lim, std::fmin(lim, std::round(-r * std::cos(ph))));
    }
    return l;
}

std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    std::vector<Adapter::In> v(n);
    for (auto& in : v) in.leg = {rand_leg(g), rand_leg(g)};
    return v;
}

std::vector<Adapter::In> corner_inputs()
{
    const int32_t mx = (1 << (C.in_width - 1)) - 1, mn = -mx - 1, lm = (1 << C.len_width) - 1;
    const int32_t vals[] = {0, 1, -1, mx, mn}, lens[] = {0, 1, lm, lm / 2};
    std::vector<Adapter::In> v;
    for (int32_t x : vals)
        for (int32_t y : vals)
            for (int32_t z : vals)
                for (int32_t l1 : lens)
                    for (int32_t l2 : lens) {
                        Adapter::In in;
                        in.leg = {kh_ik_leg_in{x, y, z, l1, l2}, kh_ik_leg_in{z, x, y, l2, l1}};
                        v.push_back(in);
                    }
    // full extension and full fold on the axes
    for (int32_t l1 = 1; l1 < lm; l1 += lm / 7 + 1)
        for (int32_t l2 = 1; l2 < lm; l2 += lm / 5 + 1)
            for (int32_t r : {l1 + l2, std::abs(l1 - l2)})
                if (r <= mx) {
                    Adapter::In in;
                    in.leg = {kh_ik_leg_in{0, 3, -r, l1, l2}, kh_ik_leg_in{r, 0, 0, l1, l2}};
                    v.push_back(in);
                }
    return v;
}

TEST(KH_TEST_NAME, BitExactOnRandomInputsWithRandomGapsAndStalls)
{
    kh::cosim::Options o;
    o.seed = kh::cosim::seed_option();
    o.gap_prob = 0.3;
    o.stall_prob = 0.3;
    kh::cosim::expect_bit_exact<Adapter>(random_inputs(kh::cosim::vectors_option(), o.seed), o, "random two-leg inputs, 30% gaps, 30% stalls");
}

TEST(KH_TEST_NAME, BitExactOnCornersWithAndWithoutStalls)
{
    auto ins = corner_inputs();
    for (double p : {0.0, 0.5}) {
        kh::cosim::Options o;
        o.seed = 11;
        o.gap_prob = p;
        o.stall_prob = p;
        kh::cosim::expect_bit_exact<Adapter>(ins, o);
    }
}

TEST(KH_TEST_NAME, HoldsEveryResultThroughStallsLongerThanItsBuffer)
{
    // the sink stalls 4 * KH_CYCLES + 16 cycles at a time: longer than the pipelined core's
    // output FIFO (fewer than 2 * (latency + 1) entries) and than a folded core's one result,
    // so the core must hold the source off, and nothing may be lost or overwritten
    const uint64_t n = KH_PIPE ? 4000 : 40;
    kh::cosim::expect_bit_exact_through_long_stalls<Adapter>(random_inputs(n, 21), 4 * (uint64_t)KH_CYCLES + 16,
                                                             "random two-leg inputs, sink stalls longer than the output buffer");
}

TEST(KH_TEST_NAME, LatencyAndThroughputMatchTheGenerator)
{
    H h;
    h.reset();
    kh::cosim::Options o;
    const uint64_t n = KH_PIPE ? 2000 : 200;
    auto ins = random_inputs(n, 5);
    auto r = h.run(ins, o);
    ASSERT_EQ(r.mismatches, 0u) << r.first_mismatch;
#if KH_PIPE
    EXPECT_EQ(r.first_latency, (uint64_t)KH_CYCLES);
    kh::cosim::expect_stream_cycles(r, n, KH_II, KH_CYCLES, KH_TAKE_WAIT);
    std::printf("[cosim] measured latency %llu cycles, %llu solutions in %llu cycles (II = %d)\n",
                (unsigned long long)r.first_latency, (unsigned long long)n, (unsigned long long)r.cycles, (int)KH_II);
#else
    const double ii = (double)r.cycles / (double)n;
    std::printf("[cosim] measured latency %llu cycles, II %.2f cycles per two-leg solution\n",
                (unsigned long long)r.first_latency, ii);
    EXPECT_NEAR(ii, (double)KH_CYCLES, 0.02 * KH_CYCLES) << "cycles per solution";
#endif
}

TEST(KH_TEST_NAME, EveryResultOnceAndInOrderThroughResetsAndSeeds)
{
    // quiet: longer than the pipeline and its output FIFO, so a stale result would show
    kh::cosim::expect_every_result_once_in_order_through_resets<Adapter>(random_inputs(2000, 31), 4 * (uint64_t)KH_CYCLES + 16);
}

}  // namespace
