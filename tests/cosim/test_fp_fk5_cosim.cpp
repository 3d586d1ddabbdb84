// test_fp_fk5_cosim.cpp - the generated seed 002 kernel (kh_fp_<fmt>_fk5_pipe) == the C model
// kh_fp_fk5 with w = f, bit for bit, pose and status; and so is the scheduled kernel
// (kh_fp_<fmt>_fk5_sched, one pose at a time) and the modulo-scheduled ones (kh_fp_<fmt>_fk5_ii<II>,
// a pose every II cycles on shared units). Built once per format spec that names a robot and
// kernel, with KH_VTOP / KH_VTOP_H, KH_FMT_H, KH_FMT, KH_SYM (the header's KH_FP_<NAME>),
// KH_CYCLES (the top's latency), KH_II (cycles per pose: 1 for the pipeline, KH_CYCLES for the
// scheduled kernel, II for a modulo-scheduled one) and KH_TEST_NAME.
#ifndef KH_TAKE_WAIT
#define KH_TAKE_WAIT 0  // the manifest's take_wait: a core that takes an offered item at once
#endif
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <vector>

#include KH_FMT_H
#include KH_VTOP_H
#include "cosim_main.h"
#include "kh_fp.h"
#include "kh_fp_fk5.h"

#define KH_CAT2(a, b) a##b
#define KH_CAT(a, b) KH_CAT2(a, b)

namespace {

const kh_fp_fmt F = KH_FMT;
const unsigned N = 1u + F.e + F.m;
const uint64_t MASK = N == 64 ? ~0ull : (1ull << N) - 1;
const kh_fp_fk5_cfg CFG{F, F, KH_CAT(KH_SYM, _FK5_D1), KH_CAT(KH_SYM, _FK5_D2), KH_CAT(KH_SYM, _FK5_L2)};

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        std::array<uint64_t, 5> q{};
    };
    struct Out {
        std::array<uint64_t, 12> y{};  // p0..p2, r0..r8
        unsigned status = 0;
        bool operator==(const Out& o) const { return y == o.y && status == o.status; }
    };
    static void drive(Top& t, const In& in)
    {
        t.s_q0 = (decltype(t.s_q0))in.q[0];
        t.s_q1 = (decltype(t.s_q1))in.q[1];
        t.s_q2 = (decltype(t.s_q2))in.q[2];
        t.s_q3 = (decltype(t.s_q3))in.q[3];
        t.s_q4 = (decltype(t.s_q4))in.q[4];
    }
    static Out read(const Top& t)
    {
        Out o;
        o.y = {(uint64_t)t.m_p0 & MASK, (uint64_t)t.m_p1 & MASK, (uint64_t)t.m_p2 & MASK,
               (uint64_t)t.m_r0 & MASK, (uint64_t)t.m_r1 & MASK, (uint64_t)t.m_r2 & MASK,
               (uint64_t)t.m_r3 & MASK, (uint64_t)t.m_r4 & MASK, (uint64_t)t.m_r5 & MASK,
               (uint64_t)t.m_r6 & MASK, (uint64_t)t.m_r7 & MASK, (uint64_t)t.m_r8 & MASK};
        o.status = t.m_status;
        return o;
    }
    static Out model(const In& in)
    {
        Out o;
        uint64_t p[3], r[9];
        o.status = kh_fp_fk5(&CFG, in.q.data(), p, r);
        for (int i = 0; i < 3; i++) o.y[i] = p[i];
        for (int i = 0; i < 9; i++) o.y[3 + i] = r[i];
        return o;
    }
    static std::string show(const In& in)
    {
        std::ostringstream s;
        s << std::hex << "q";
        for (auto v : in.q) s << " 0x" << v;
        return s.str();
    }
    static std::string show(const Out& o)
    {
        std::ostringstream s;
        s << std::hex;
        for (auto v : o.y) s << "0x" << v << " ";
        s << "status " << o.status;
        return s.str();
    }
};

using H = kh::cosim::Harness<Adapter>;

// Joint values: 8 in 10 over the seed's test ranges (theta1, theta4, theta5 in [-90, 90] deg,
// theta2 in [-35, 20] deg, d3 in [160, 760] mm; specs/robots/sanchez5.yaml), 1 in 10 with
// every angle anywhere below 2^10 rad, 1 in 10 with one joint a random bit pattern (NaN,
// infinity, outside the sin/cos domain).
std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    auto uni = [&](double lo, double hi) { return lo + (hi - lo) * (double)(g() >> 11) * 0x1p-53; };
    const double D = 3.141592653589793 / 180.0;
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        const unsigned k = (unsigned)(g() % 10);
        double q[5] = {uni(-90, 90) * D, uni(-35, 20) * D, uni(160, 760), uni(-90, 90) * D, uni(-90, 90) * D};
        if (k == 8)
            for (int j : {0, 1, 3, 4}) q[j] = uni(-1023, 1023);
        for (int j = 0; j < 5; j++) in.q[j] = kh_fp_from_double(F, q[j]);
        if (k == 9) in.q[g() % 5] = g() & MASK;
    }
    return v;
}

TEST(KH_TEST_NAME, BitExactOnRandomPosesWithRandomGapsAndStalls)
{
    kh::cosim::Options o;
    o.seed = kh::cosim::seed_option();
    o.gap_prob = 0.3;
    o.stall_prob = 0.3;
    kh::cosim::expect_bit_exact<Adapter>(random_inputs(kh::cosim::vectors_option(), o.seed), o,
                                         "random poses, 30% gaps, 30% stalls");
}

TEST(KH_TEST_NAME, HoldsEveryResultThroughStallsLongerThanItsBuffer)
{
    // the sink stalls 4 * KH_CYCLES + 16 cycles at a time, longer than the output FIFO
    kh::cosim::expect_bit_exact_through_long_stalls<Adapter>(random_inputs(4000, 21), 4 * (uint64_t)KH_CYCLES + 16,
                                                             "random poses, sink stalls longer than the output buffer");
}

TEST(KH_TEST_NAME, LatencyAndThroughputMatchTheGenerator)
{
    H h;
    h.reset();
    kh::cosim::Options o;
    const uint64_t n = 2000;
    auto r = h.run(random_inputs(n, 5), o);
    ASSERT_EQ(r.mismatches, 0u) << r.first_mismatch;
    EXPECT_EQ(r.first_latency, (uint64_t)KH_CYCLES);
    kh::cosim::expect_stream_cycles(r, n, KH_II, KH_CYCLES, KH_TAKE_WAIT);
    std::printf("[cosim] measured latency %llu cycles, %llu poses in %llu cycles (II = %d)\n",
                (unsigned long long)r.first_latency, (unsigned long long)n, (unsigned long long)r.cycles, (int)KH_II);
}

TEST(KH_TEST_NAME, EveryResultOnceAndInOrderThroughResetsAndSeeds)
{
    // quiet: longer than the pipeline and its output FIFO, so a stale result would show
    kh::cosim::expect_every_result_once_in_order_through_resets<Adapter>(random_inputs(2000, 31), 4 * (uint64_t)KH_CYCLES + 16);
}

}  // namespace
