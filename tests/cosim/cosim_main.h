// cosim_main.h - main() for cosimulation tests: gtest plus the harness's own options.
//   --vectors N   random vectors per test (default 100000)
//   --seed S      seed of the vector and handshake generators (default 1)
//   --trace FILE  write a VCD of the simulation (models verilated with -DKH_TRACE=ON)
#pragma once

#include <gtest/gtest.h>
#include <verilated.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "cosim.h"

namespace kh::cosim {
inline uint64_t& vectors_option()
{
    static uint64_t n = 100000;
    return n;
}
inline uint64_t& seed_option()
{
    static uint64_t s = 1;
    return s;
}
}  // namespace kh::cosim

int main(int argc, char** argv)
{
    Verilated::commandArgs(argc, argv);
    int out = 1;
    for (int i = 1; i < argc; i++) {
        auto take = [&](const char* name) -> const char* {
            if (std::strcmp(argv[i], name) == 0 && i + 1 < argc) return argv[++i];
            return nullptr;
        };
        if (const char* v = take("--vectors")) {
            kh::cosim::vectors_option() = std::strtoull(v, nullptr, 10);
        } else if (const char* v = take("--seed")) {
            kh::cosim::seed_option() = std::strtoull(v, nullptr, 10);
        } else if (const char* v = take("--trace")) {
            if (!kh::cosim::trace_built) {
                std::fprintf(stderr, "--trace %s: %s\n", v, kh::cosim::trace_hint);
                return 2;
            }
            kh::cosim::trace_request() = v;
        } else {
            argv[out++] = argv[i];
        }
    }
    argc = out;
    testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
