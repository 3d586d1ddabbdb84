// test_dh_cosim.cpp - the generated DH forward-kinematics RTL == the C model, bit for bit. Built
// once per robot, arithmetic spec and variant with KH_VTOP / KH_VTOP_H, KH_CFG / KH_CFG_H,
// KH_PIPE (1 streaming: a pipeline or the dataflow graph at II KH_II; 0 folded), KH_II, KH_MODEL_CFR (1: the CFR-CORDIC model kh_dh_fk_cfr), KH_CYCLES (latency; folded: clocks per pose, with KH_FOLD_LATENCY),
// KH_TEST_NAME.
#ifndef KH_TAKE_WAIT
#define KH_TAKE_WAIT 0  // the manifest's take_wait: a core that takes an offered item at once
#endif
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include KH_CFG_H
#include KH_VTOP_H
#include "cosim_main.h"

namespace {

const kh_dh_cfg& C = KH_CFG;
#if KH_MODEL_CFR
#define KH_CAT2(a, b) a##b
#define KH_CAT(a, b) KH_CAT2(a, b)
const kh_dh_cfr_cfg& CFR = KH_CAT(KH_CFG, _CFR);  // the CFR-CORDIC core's own model
#endif

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }
uint64_t mask(int64_t v, unsigned w) { return (uint64_t)v & ((1ull << w) - 1); }

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        std::array<int64_t, KH_DH_MAX_JOINTS> q{};
    };
    struct Out {
        std::array<int64_t, 12> v{};  // px, py, pz, r11 .. r33
        unsigned oor = 0, oor_mask = 0;
        bool operator==(const Out& o) const { return v == o.v && oor == o.oor && oor_mask == o.oor_mask; }
    };
    static void drive(Top& t, const In& in)
    {
#define KH_Q(j) t.s_q##j = mask(in.q[j], C.in_width);
        KH_DRIVE_JOINTS
#undef KH_Q
    }
    static Out read(const Top& t)
    {
        Out o;
        const uint64_t v[12] = {t.m_px, t.m_py, t.m_pz, t.m_r0, t.m_r1, t.m_r2,
                                t.m_r3, t.m_r4, t.m_r5, t.m_r6, t.m_r7, t.m_r8};
        for (int i = 0; i < 12; i++) o.v[i] = sext(v[i], C.out_width);
        o.oor = t.m_oor;
        o.oor_mask = t.m_oor_mask;
        return o;
    }
    static Out model(const In& in)
    {
        int64_t p[3], r[9];
        uint32_t oor = 0;
#if KH_MODEL_CFR
        const unsigned st = kh_dh_fk_cfr(&C, &CFR, in.q.data(), p, r, &oor);
#else
        const unsigned st = kh_dh_fk(&C, in.q.data(), p, r, &oor);
#endif
        EXPECT_EQ(st & KH_DH_EINTERNAL, 0u) << show(in);
        Out o;
        for (int i = 0; i < 3; i++) o.v[i] = p[i];
        for (int i = 0; i < 9; i++) o.v[3 + i] = r[i];
        o.oor = (st & KH_DH_OUT_OF_RANGE) ? 1 : 0;
        o.oor_mask = oor;
        return o;
    }
    static std::string show(const In& in)
    {
        std::ostringstream s;
        for (unsigned j = 0; j < C.n_joints; j++) s << in.q[j] << " ";
        return s.str();
    }
    static std::string show(const Out& o)
    {
        std::ostringstream s;
        for (auto x : o.v) s << x << " ";
        s << "oor " << o.oor << " mask " << o.oor_mask;
        return s.str();
    }
};

using H = kh::cosim::Harness<Adapter>;

// within the limits, except (wild) one input in ten drawn from the whole input word
std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed, bool wild_ones = true)
{
    std::mt19937_64 g(seed);
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        const bool wild = wild_ones && g() % 10 == 0;
        for (unsigned j = 0; j < C.n_joints; j++) {
            if (wild && g() % 2)
                in.q[j] = sext(g(), C.in_width);
            else
                in.q[j] = C.lo[j] + (int64_t)(g() % (uint64_t)(C.hi[j] - C.lo[j] + 1));
        }
    }
    return v;
}

// every joint at each of its limits, one unit beyond them, 0 and the word's extremes, the
// others at random values within the limits
std::vector<Adapter::In> corner_inputs()
{
    std::mt19937_64 g(3);
    const int64_t mx = (1ll << (C.in_width - 1)) - 1, mn = -mx - 1;
    std::vector<Adapter::In> v;
    for (unsigned j = 0; j < C.n_joints; j++) {
        for (int64_t x : {C.lo[j], C.hi[j], C.lo[j] - 1, C.hi[j] + 1, (int64_t)0, mx, mn}) {
            for (int rep = 0; rep < 4; rep++) {
                Adapter::In in;
                for (unsigned i = 0; i < C.n_joints; i++)
                    in.q[i] = C.lo[i] + (int64_t)(g() % (uint64_t)(C.hi[i] - C.lo[i] + 1));
                in.q[j] = x;
                v.push_back(in);
            }
        }
    }
    Adapter::In all_lo, all_hi;
    for (unsigned i = 0; i < C.n_joints; i++) all_lo.q[i] = C.lo[i], all_hi.q[i] = C.hi[i];
    v.push_back(all_lo);
    v.push_back(all_hi);
    return v;
}

TEST(KH_TEST_NAME, BitExactOnRandomInputsWithRandomGapsAndStalls)
{
    kh::cosim::Options o;
    o.seed = kh::cosim::seed_option();
    o.gap_prob = 0.3;
    o.stall_prob = 0.3;
    kh::cosim::expect_bit_exact<Adapter>(random_inputs(kh::cosim::vectors_option(), o.seed), o,
                                         "random joint values (10% from the whole word), 30% gaps, 30% stalls");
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
                                                             "random joint values, sink stalls longer than the output buffer");
}

TEST(KH_TEST_NAME, LatencyAndThroughputMatchTheGenerator)
{
    H h;
    h.reset();
    kh::cosim::Options o;
    const uint64_t n = KH_PIPE ? 2000 : 300;
    auto ins = random_inputs(n, 5, false);
    auto r = h.run(ins, o);
    ASSERT_EQ(r.mismatches, 0u) << r.first_mismatch;
#if KH_PIPE
    EXPECT_EQ(r.first_latency, (uint64_t)KH_CYCLES);
    kh::cosim::expect_stream_cycles(r, n, KH_II, KH_CYCLES, KH_TAKE_WAIT);
    std::printf("[cosim] measured latency %llu cycles, %llu poses in %llu cycles (II = %d)\n",
                (unsigned long long)r.first_latency, (unsigned long long)n, (unsigned long long)r.cycles, (int)KH_II);
#else
    // without stalls and with every joint in range, each pose takes the generator's count
    const double ii = (double)r.cycles / (double)n;
    std::printf("[cosim] measured latency %llu cycles, II %.2f cycles per pose (generator: %d, %d)\n",
                (unsigned long long)r.first_latency, ii, KH_FOLD_LATENCY, KH_CYCLES);
    EXPECT_EQ(r.first_latency, (uint64_t)KH_FOLD_LATENCY);
    EXPECT_EQ(r.cycles, n * KH_CYCLES) << "n poses in n times the clocks per pose";
#endif
}

TEST(KH_TEST_NAME, EveryResultOnceAndInOrderThroughResetsAndSeeds)
{
    // quiet: longer than the pipeline and its output FIFO, so a stale result would show
    kh::cosim::expect_every_result_once_in_order_through_resets<Adapter>(random_inputs(2000, 31), 4 * (uint64_t)KH_CYCLES + 16);
}

}  // namespace
