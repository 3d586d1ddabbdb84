// test_fp_dh_cosim.cpp - the generated floating-point DH chain of a robot (kh_fpdh_<robot>_<fmt>
// _pipe, python3 -m rtl_gen fpdh --rtl, and _ii<II> with --ii: on shared units) == the C model
// kh_fp_dh with the generator's configuration, bit for bit, pose and status. Built once per robot,
// format and variant, with KH_VTOP / KH_VTOP_H, KH_NJ (joints), KH_FPDH_JSON (the configuration
// the generator wrote beside the Verilog), KH_CYCLES (the top's latency), KH_II (cycles per pose)
// and KH_TEST_NAME.
#ifndef KH_TAKE_WAIT
#define KH_TAKE_WAIT 0  // the manifest's take_wait: a core that takes an offered item at once
#endif
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include KH_VTOP_H
#include "cosim_main.h"
#include "kh_fp.h"
#include "kh_fp_dh.h"
#include "fpdh_config.h"

namespace {

const kh::FpDhConfig& config() { return fpdh_config(); }

struct Adapter {
    using Top = KH_VTOP;
    struct In {
        std::array<uint64_t, KH_NJ> q{};
    };
    struct Out {
        std::array<uint64_t, 12> y{};  // p0..p2, r0..r8
        unsigned status = 0;
        bool operator==(const Out& o) const { return y == o.y && status == o.status; }
    };
    static uint64_t mask()
    {
        const unsigned n = 1u + config().cfg.f.e + config().cfg.f.m;
        return n == 64 ? ~0ull : (1ull << n) - 1;
    }
    static void drive(Top& t, const In& in)
    {
#define KH_Q(j) t.s_q##j = (decltype(t.s_q##j))in.q[j];
        KH_Q(0)
#if KH_NJ > 1
        KH_Q(1)
#endif
#if KH_NJ > 2
        KH_Q(2)
#endif
#if KH_NJ > 3
        KH_Q(3)
#endif
#if KH_NJ > 4
        KH_Q(4)
#endif
#if KH_NJ > 5
        KH_Q(5)
#endif
#if KH_NJ > 6
        KH_Q(6)
#endif
#if KH_NJ > 7
        KH_Q(7)
#endif
#undef KH_Q
    }
    static Out read(const Top& t)
    {
        const uint64_t m = mask();
        Out o;
        o.y = {(uint64_t)t.m_p0 & m, (uint64_t)t.m_p1 & m, (uint64_t)t.m_p2 & m, (uint64_t)t.m_r0 & m,
               (uint64_t)t.m_r1 & m, (uint64_t)t.m_r2 & m, (uint64_t)t.m_r3 & m, (uint64_t)t.m_r4 & m,
               (uint64_t)t.m_r5 & m, (uint64_t)t.m_r6 & m, (uint64_t)t.m_r7 & m, (uint64_t)t.m_r8 & m};
        o.status = t.m_status;
        return o;
    }
    static Out model(const In& in)
    {
        Out o;
        uint64_t p[3], r[9];
        o.status = kh_fp_dh(&config().cfg, in.q.data(), p, r) == KH_FP_DH_OK ? 0 : 1;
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

// Joint values: 8 in 10 within the robot's limits, 1 in 10 anywhere below 2^10 in magnitude,
// 1 in 10 with one joint a random bit pattern (NaN, infinity, subnormal, outside the sin/cos
// domain).
std::vector<Adapter::In> random_inputs(uint64_t n, uint64_t seed)
{
    std::mt19937_64 g(seed);
    auto uni = [&](double lo, double hi) { return lo + (hi - lo) * (double)(g() >> 11) * 0x1p-53; };
    const kh::FpDhConfig& c = config();
    const kh_fp_fmt f = c.cfg.f;
    std::vector<Adapter::In> v(n);
    for (auto& in : v) {
        const unsigned k = (unsigned)(g() % 10);
        for (unsigned j = 0; j < KH_NJ; j++)
            in.q[j] = kh_fp_from_double(f, k == 8 ? uni(-1023, 1023) : uni(c.lo[j], c.hi[j]));
        if (k == 9) in.q[g() % KH_NJ] = g() & Adapter::mask();
    }
    return v;
}

TEST(KH_TEST_NAME, BitExactOnRandomPosesWithRandomGapsAndStalls)
{
    ASSERT_EQ(config().cfg.n_joints, (unsigned)KH_NJ);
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
