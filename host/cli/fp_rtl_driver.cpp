// fp_rtl_driver.cpp - the program `kinhls fp --backend rtl` builds with Verilator around a
// generated floating-point unit, on first use (host/cli/fp_rtl.cpp). Not part of the CMake build:
// compiled in the cache with -DKH_VTOP=<class> -DKH_VTOP_H="<header>" -DKH_OPERANDS=<1|2>.
//
// Protocol on stdin/stdout, one line each: the operands' bit patterns in hexadecimal in; the
// result's bit pattern in hexadecimal out. A unit that does not answer within 100000 cycles makes
// the program print "timeout" and exit 1.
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
    char line[256];
    while (std::fgets(line, sizeof line, stdin)) {
        char* p = line;
        const unsigned long long a = std::strtoull(p, &p, 16);
        top->s_a = a;
#if KH_OPERANDS == 2
        top->s_b = std::strtoull(p, &p, 16);
#endif
        top->s_valid = 1;
        bool done = false;
        for (long cyc = 0; cyc < 100000 && !done; cyc++) {
            top->clk = 0;
            top->eval();
            const bool accept = top->s_valid && top->s_ready;
            if (top->m_valid && top->m_ready) {
                std::printf("%llx\n", (unsigned long long)top->m_y);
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
