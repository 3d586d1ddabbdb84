// bench_rtl.cpp - how fast the Verilated pipelined cores simulate on this CPU (make bench): each
// core streams at II = 1 (s_valid and m_ready held high, a new random input every cycle), and
// items_per_second counts the results leaving it per second of host time, which at II = 1 is
// also the simulated clock cycles per second. Verilator 5.006, the models' C++ at -O3.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "Vkh_biped_ik8_pipe.h"
#include "Vkh_cordic_cv16_pipe.h"
#include "Vkh_dh_ur5_d12_pipe.h"
#include "Vkh_fp_fp32_fk5_pipe.h"
#include "verilated.h"

namespace {

// drive(top, word): a random input word, spread over the core's input ports
template <class V, class Drive> void stream(benchmark::State& st, Drive drive)
{
    VerilatedContext ctx;
    V top(&ctx);
    std::mt19937_64 g(1);
    std::vector<uint64_t> words(4096);
    for (auto& w : words) w = g();
    top.rst = 1;
    top.s_valid = 0;
    top.m_ready = 1;
    for (int i = 0; i < 4; i++) top.clk = 0, top.eval(), top.clk = 1, top.eval();
    top.rst = 0;
    top.s_valid = 1;
    uint64_t results = 0;
    std::size_t k = 0;
    for (auto _ : st) {
        drive(top, words[k]);
        k = (k + 1) % words.size();
        top.clk = 0;
        top.eval();
        results += top.m_valid;
        top.clk = 1;
        top.eval();
    }
    st.SetItemsProcessed(static_cast<int64_t>(results));
    st.counters["cycles_per_second"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
    top.final();
}

void cordic_cv16(benchmark::State& st)
{
    stream<Vkh_cordic_cv16_pipe>(st, [](Vkh_cordic_cv16_pipe& t, uint64_t w) {
        t.s_x = w & 0xffff, t.s_y = (w >> 16) & 0xffff;
    });
}
void biped_ik8(benchmark::State& st)
{
    stream<Vkh_biped_ik8_pipe>(st, [](Vkh_biped_ik8_pipe& t, uint64_t w) {
        t.s_xr = w & 0xff, t.s_yr = (w >> 8) & 0xff, t.s_zr = (w >> 16) & 0xff, t.s_l1r = 60, t.s_l2r = 60;
        t.s_xl = (w >> 24) & 0xff, t.s_yl = (w >> 32) & 0xff, t.s_zl = (w >> 40) & 0xff, t.s_l1l = 60, t.s_l2l = 60;
    });
}
void dh_ur5_d12(benchmark::State& st)
{
    stream<Vkh_dh_ur5_d12_pipe>(st, [](Vkh_dh_ur5_d12_pipe& t, uint64_t w) {
        t.s_q0 = w & 0x3ff, t.s_q1 = (w >> 10) & 0x3ff, t.s_q2 = (w >> 20) & 0x3ff;  // small angles: in range
        t.s_q3 = (w >> 30) & 0x3ff, t.s_q4 = (w >> 40) & 0x3ff, t.s_q5 = (w >> 50) & 0x3ff;
    });
}
void fp32_fk5(benchmark::State& st)
{
    stream<Vkh_fp_fp32_fk5_pipe>(st, [](Vkh_fp_fp32_fk5_pipe& t, uint64_t w) {
        const uint32_t a = 0x3f000000u | (uint32_t)(w & 0x7fffff);  // angles in [0.5, 1)
        t.s_q0 = a, t.s_q1 = a ^ 0x1234u, t.s_q2 = 0x42c80000u, t.s_q3 = a ^ 0x4321u, t.s_q4 = a ^ 0x777u;
    });
}

}  // namespace

BENCHMARK(cordic_cv16)->Name("rtl/cordic_cv16_pipe");
BENCHMARK(biped_ik8)->Name("rtl/biped_ik8_pipe");
BENCHMARK(dh_ur5_d12)->Name("rtl/dh_ur5_d12_pipe");
BENCHMARK(fp32_fk5)->Name("rtl/fp32_fk5_pipe");
BENCHMARK_MAIN();
