// fk_rtl_driver.cpp - the program `kinhls fk --backend rtl` builds with Verilator around a
// robot's generated pipelined DH core, on first use (host/cli/fk_rtl.cpp). Not part of the CMake
// build: compiled in the kernel cache with -DKH_VTOP=<class> -DKH_VTOP_H="<header>" -DKH_NJ=<n>.
//
// Protocol on stdin/stdout, one line each: "q0 q1 ... q{n-1}" (input codes, decimal) in; out
// "px py pz r0 .. r8 oor mask" (output codes, decimal). The core is stepped until the pose of
// that input leaves it; a core that does not answer within 100000 cycles makes the program
// print "timeout" and exit 1.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include KH_VTOP_H
#include "verilated.h"

namespace {

KH_VTOP* top;

void tick()
{
    top->clk = 0;
    top->eval();
    top->clk = 1;
    top->eval();
}

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }

}  // namespace

int main(int argc, char** argv)
{
    Verilated::commandArgs(argc, argv);
    top = new KH_VTOP;
    top->rst = 1;
    top->s_valid = 0;
    top->m_ready = 1;
    for (int i = 0; i < 4; i++) tick();
    top->rst = 0;
    char line[4096];
    while (std::fgets(line, sizeof line, stdin)) {
        long long q[KH_NJ];
        char* p = line;
        for (int j = 0; j < KH_NJ; j++) {
            char* end;
            q[j] = std::strtoll(p, &end, 10);
            p = end;
        }
#define KH_Q(j) top->s_q##j = (uint64_t)q[j] & ((1ull << KH_WI) - 1);
        KH_DRIVE_JOINTS
#undef KH_Q
        top->s_valid = 1;
        bool sent = false, done = false;
        for (long cyc = 0; cyc < 100000 && !done; cyc++) {
            top->clk = 0;
            top->eval();
            const bool accept = top->s_valid && top->s_ready;
            const bool out = top->m_valid && top->m_ready;
            if (out) {
                const uint64_t v[12] = {top->m_px, top->m_py, top->m_pz, top->m_r0, top->m_r1, top->m_r2,
                                        top->m_r3, top->m_r4, top->m_r5, top->m_r6, top->m_r7, top->m_r8};
                for (int i = 0; i < 12; i++) std::printf("%lld ", (long long)sext(v[i], KH_WO));
                std::printf("%u %u\n", (unsigned)top->m_oor, (unsigned)top->m_oor_mask);
                std::fflush(stdout);
                done = true;
            }
            top->clk = 1;
            top->eval();
            if (accept) {
                sent = true;
                top->s_valid = 0;
            }
        }
        if (!done || !sent) {
            std::printf("timeout\n");
            return 1;
        }
    }
    top->final();
    delete top;
    return 0;
}
