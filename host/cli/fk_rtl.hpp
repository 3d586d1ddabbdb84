// fk_rtl.hpp - the RTL backend of `kinhls fk`: the robot's generated pipelined DH core,
// verilated on first use into the kernel cache (progress on stderr), run as a child process
// that steps the core one pose at a time (host/cli/fk_rtl_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "fk_kernel.hpp"

namespace kh::cli {

struct FkRtlPose {
    int64_t v[12];  // px, py, pz, r11 .. r33: output codes
    unsigned oor = 0, oor_mask = 0;
};

class FkRtl {
public:
    virtual ~FkRtl() = default;
    // One pose from input codes; false (with a message) if the simulated core fails or hangs.
    virtual bool pose(const int64_t* q, unsigned n, FkRtlPose& out, std::string& error) = 0;
};

// Verilates (if needed) the core whose generated files fk_kernel put in gen_dir; nullptr with a
// message when that fails (no Verilator on this machine).
std::unique_ptr<FkRtl> make_fk_rtl(const FkKernelRequest& req, const kh_dh_cfg& cfg,
                                   const std::string& gen_dir, std::string& error);

}  // namespace kh::cli
