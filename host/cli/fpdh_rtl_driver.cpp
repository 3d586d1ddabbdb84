// fpdh_rtl_driver.cpp - the program `kinhls fk --arith fp... --backend rtl` builds with Verilator
// around a robot's generated floating-point DH pipeline, on first use (host/cli/fpdh_rtl.cpp).
// Not part of the CMake build: compiled in the cache with -DKH_VTOP=<class> -DKH_VTOP_H="<header>"
// and KH_DRIVE_JOINTS, a list KH_Q(0) KH_Q(1) ... of the joints.
//
// Protocol on stdin/stdout, one line each: the joints' bit patterns in hexadecimal in; the pose's
// twelve bit patterns (p0..p2, r0..r8) in hexadecimal and the status (0, or 1: an angle outside
// the sin/cos domain) out. A core that does not answer within 100000 cycles makes the program
// print "timeout" and exit 1.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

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
    char line[1024];
    while (std::fgets(line, sizeof line, stdin)) {
        char* p = line;
#define KH_Q(j) top->s_q##j = std::strtoull(p, &p, 16);
        KH_DRIVE_JOINTS
#undef KH_Q
        top->s_valid = 1;
        bool done = false;
        for (long cyc = 0; cyc < 100000 && !done; cyc++) {
            top->clk = 0;
            top->eval();
            const bool accept = top->s_valid && top->s_ready;
            if (top->m_valid && top->m_ready) {
                const unsigned long long y[12] = {top->m_p0, top->m_p1, top->m_p2, top->m_r0, top->m_r1, top->m_r2,
                                                  top->m_r3, top->m_r4, top->m_r5, top->m_r6, top->m_r7, top->m_r8};
                for (unsigned long long v : y) std::printf("%llx ", v);
                std::printf("%u\n", (unsigned)top->m_status);
                std::fflush(stdout);
                done = true;
            }
            top->clk = 1;
            top->eval();
            if (accept) top->s_valid = 0;
        }
        if (!done) {
            std::printf("timeout\n");
            return 1;
        }
    }
    top->final();
    delete top;
    return 0;
}
