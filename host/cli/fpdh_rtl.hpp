// fpdh_rtl.hpp - the RTL backend of `kinhls fk --arith fp32|fp64|fp:E,M`: the robot's generated
// floating-point DH pipeline (rtl_gen fpdh --rtl, in the cache fk_fp_kernel fills), verilated on
// first use (progress on stderr), run as a child process one pose at a time
// (host/cli/fpdh_rtl_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace kh::cli {

class FpDhRtl {
public:
    virtual ~FpDhRtl() = default;
    // One pose from the joints' bit patterns: y = p0..p2, r0..r8, status 0 or 1 (domain);
    // false (with a message) if the simulated core fails or hangs.
    virtual bool pose(const uint64_t* q, unsigned n, uint64_t y[12], unsigned& status, std::string& error) = 0;
};

// gen_dir: the directory of the generated files (kh_fpdh_<tag>_pipe.v and its cores).
std::unique_ptr<FpDhRtl> make_fpdh_rtl(const std::string& gen_dir, unsigned n_joints, std::string& error);

}  // namespace kh::cli
