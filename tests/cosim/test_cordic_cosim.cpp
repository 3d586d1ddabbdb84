// test_cordic_cosim.cpp - generated CORDIC RTL == C model, bit for bit.
//
// Built once per core and variant (tests/CMakeLists.txt) with:
//   KH_VTOP / KH_VTOP_H     the Verilated class and its header
//   KH_CFG / KH_CFG_H       the generated configuration and its header
//   KH_MODE                 0 = cv, 1 = cr, 2 = hv
//   KH_PIPE                 1 = streaming (the pipeline, or a dataflow graph at II KH_II), 0 = folded
//   KH_CYCLES               generator's latency (streaming) or cycles per result (folded)
//   KH_II                   the manifest's initiation interval
#ifndef KH_TAKE_WAIT
#define KH_TAKE_WAIT 0  // the manifest's take_wait: a core that takes an offered item at once
#endif
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include KH_CFG_H
#include KH_VTOP_H
#include "cosim_main.h"

namespace {

const kh_cordic_cfg& C = KH_CFG;

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }
uint64_t mask(int64_t v, unsigned w) { return (uint64_t)v & ((w >= 64) ? ~0ull : ((1ull << w) - 1)); }

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        int64_t p = 0, q = 0, t = 0;  // cv: x, y; cr: x, y, theta; hv: a, b
    };
    struct Out {
        int64_t u = 0, w = 0;  // cv: mag, ang; cr: x, y; hv: r, ok
        bool operator==(const Out& o) const { return u == o.u && w == o.w; }
    };
    static void drive(Top& t, const In& in)
    {
#if KH_MODE == 0
        t.s_x = mask(in.p, C.width);
        t.s_y = mask(in.q, C.width);
#elif KH_MODE == 1
        t.s_x = mask(in.p, C.width);
        t.s_y = mask(in.q, C.width);
        t.s_theta = mask(in.t, C.angle_frac + 3);
#else
        t.s_a = mask(in.p, C.width);
        t.s_b = mask(in.q, C.width);
#endif
    }
    static Out read(const Top& t)
    {
        Out o;
#if KH_MODE == 0
        o.u = (int64_t)t.m_mag;
        o.w = sext(t.m_ang, C.angle_frac + 3);
#elif KH_MODE == 1
        o.u = sext(t.m_x, C.out_width);
        o.w = sext(t.m_y, C.out_width);
#else
        o.u = (int64_t)t.m_r;
        o.w = t.m_ok;
#endif
        return o;
    }
    static Out model(const In& in)
    {
        Out o;
        unsigned st;
#if KH_MODE == 0
        uint64_t m;
        st = kh_cordic_cv(&C, in.p, in.q, &m, &o.w);
        o.u = (int64_t)m;
#elif KH_MODE == 1
        st = kh_cordic_cr(&C, in.p, in.q, in.t, &o.u, &o.w);
#else
        uint64_t r;
        st = kh_cordic_hv(&C, in.p, in.q, &r);
        o.u = (int64_t)r;
        o.w = (st & KH_CORDIC_EDOMAIN) ? 0 : 1;
        st &= ~KH_CORDIC_EDOMAIN;
#endif
        // the model must never leave the RTL's word widths (tests/accuracy checks it broadly)
        EXPECT_EQ(st, 0u) << "model status for " << show(in);
        return o;
    }
    static std::string show(const In& in)
    {
        std::ostringstream s;
        s << "(" << in.p << ", " << in.q;
        if (KH_MODE == 1) s << ", " << in.t;
        s << ")";
        return s.str();
    }
    static std::string show(const Out& o)
    {
        std::ostringstream s;
        s << "(" << o.u << ", " << o.w << ")";
        return s.str();
    }
};

using H = kh::cosim::Harness<Adapter>;

int64_t smin(unsigned w) { return -((int64_t)1 << (w - 1)); }
int64_t smax(unsigned w) { return ((int64_t)1 << (w - 1)) - 1; }

// Random W-bit value: half uniform over the range, half with a random bit length so that
// small vectors (where vectoring is least accurate) are well represented.
int64_t rand_word(std::mt19937_64& g, unsigned w)
{
    if (g() & 1) return sext(g(), w);
    const unsigned bits = 1 + (unsigned)(g() % w);  // a value of 'bits' significant bits
    return sext(g(), bits);
}

std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    std::vector<Adapter::In> v(n);
    const unsigned aw = C.angle_frac + 3;
    for (auto& in : v) {
        in.p = rand_word(g, C.width);
        in.q = rand_word(g, C.width);
        if (KH_MODE == 1) in.t = sext(g(), aw);
        if (KH_MODE == 2 && (g() % 8) != 0) {  // mostly inside the domain a >= |b|
            int64_t a = in.p < 0 ? (in.p == smin(C.width) ? smax(C.width) : -in.p) : in.p;
            int64_t b = a == 0 ? 0 : (int64_t)(g() % (uint64_t)(a + 1));
            in.p = a;
            in.q = (g() & 1) ? -b : b;
        }
    }
    return v;
}

std::vector<Adapter::In> corner_inputs()
{
    const unsigned w = C.width, aw = C.angle_frac + 3;
    std::vector<int64_t> vals = {0, 1, -1, 2, -2, 3, smax(w), smin(w), smax(w) - 1, smin(w) + 1,
                                 smax(w) / 2, smin(w) / 2};
    std::vector<int64_t> angs = {0, 1, -1, smax(aw), smin(aw), C.pi_half_z >> C.angle_guard,
                                 -(C.pi_half_z >> C.angle_guard), C.pi_z >> C.angle_guard,
                                 -(C.pi_z >> C.angle_guard)};
    std::vector<Adapter::In> v;
    for (int64_t p : vals)
        for (int64_t q : vals) {
            if (KH_MODE == 1) {
                for (int64_t t : angs) v.push_back({p, q, t});
            } else {
                v.push_back({p, q, 0});
            }
        }
    if (KH_MODE == 2)  // |b| = a, |b| = a - 1 (the hardest ratios) for many a
        for (int64_t a : vals)
            if (a > 0)
                for (int64_t d : {0, 1, 2}) {
                    v.push_back({a, a - d, 0});
                    v.push_back({a, -(a - d), 0});
                }
    return v;
}

TEST(KH_TEST_NAME, BitExactOnRandomVectorsWithRandomGapsAndStalls)
{
    kh::cosim::Options o;
    o.seed = kh::cosim::seed_option();
    o.gap_prob = 0.3;
    o.stall_prob = 0.3;
    kh::cosim::expect_bit_exact<Adapter>(random_inputs(kh::cosim::vectors_option(), o.seed), o, "random, 30% gaps, 30% stalls");
}

TEST(KH_TEST_NAME, BitExactOnCornersWithAndWithoutStalls)
{
    auto ins = corner_inputs();
    kh::cosim::expect_bit_exact_at_every_handshake_rate<Adapter>(ins, kh::cosim::seed_option() + 7);
}

TEST(KH_TEST_NAME, HoldsEveryResultThroughStallsLongerThanItsBuffer)
{
    // the sink stalls 4 * KH_CYCLES + 16 cycles at a time: longer than the pipelined core's
    // output FIFO (fewer than 2 * (latency + 1) entries) and than a folded core's one result,
    // so the core must hold the source off, and nothing may be lost or overwritten
    const uint64_t n = KH_PIPE ? 4000 : 40;
    kh::cosim::expect_bit_exact_through_long_stalls<Adapter>(random_inputs(n, 21), 4 * (uint64_t)KH_CYCLES + 16,
                                                             "random, sink stalls longer than the output buffer");
}

TEST(KH_TEST_NAME, LatencyAndThroughputMatchTheGenerator)
{
    H h;
    h.reset();
    kh::cosim::Options o;  // no gaps, no stalls
    const uint64_t n = 2000;
    auto ins = random_inputs(n, 99);
    auto r = h.run(ins, o);
    ASSERT_EQ(r.received, n);
    ASSERT_EQ(r.mismatches, 0u) << r.first_mismatch;
#if KH_PIPE
    // first result after the declared latency, then one result every II cycles
    EXPECT_EQ(r.first_latency, (uint64_t)KH_CYCLES);
    kh::cosim::expect_stream_cycles(r, n, KH_II, KH_CYCLES, KH_TAKE_WAIT);
    std::printf("[cosim] measured latency %llu cycles, %llu results in %llu cycles (II = %d)\n",
                (unsigned long long)r.first_latency, (unsigned long long)n,
                (unsigned long long)r.cycles, (int)KH_II);
#else
    const double ii = (double)r.cycles / (double)n;
    EXPECT_NEAR(ii, (double)KH_CYCLES, 0.01) << "cycles per result";
    std::printf("[cosim] measured latency %llu cycles, II %.3f cycles per result\n",
                (unsigned long long)r.first_latency, ii);
#endif
}

TEST(KH_TEST_NAME, ResetInTheMiddleOfAStreamLeavesNoStaleResult)
{
    H h;
    h.reset();
    // start a stream, abandon it mid-flight, reset, then check a clean stream
    auto ins = random_inputs(50, 5);
    auto& t = h.top();
    for (size_t i = 0; i < 10; i++) {
        Adapter::drive(t, ins[i]);
        t.s_valid = 1;
        t.m_ready = 0;
        h.tick();
    }
    h.reset();
    kh::cosim::Options o;
    o.stall_prob = 0.2;
    auto r = h.run(ins, o);
    EXPECT_EQ(r.received, ins.size());
    EXPECT_EQ(r.mismatches, 0u) << r.first_mismatch;
}

TEST(KH_TEST_NAME, EveryResultOnceAndInOrderThroughResetsAndSeeds)
{
    // quiet: longer than the pipeline and its output FIFO, so a stale result would show
    kh::cosim::expect_every_result_once_in_order_through_resets<Adapter>(random_inputs(2000, 31), 4 * (uint64_t)KH_CYCLES + 16);
}

}  // namespace
