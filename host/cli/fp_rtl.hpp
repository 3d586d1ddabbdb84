// fp_rtl.hpp - the RTL backend of `kinhls fp`: the generated pipelined unit of the format and
// operator, generated (python3 -m rtl_gen fp) and verilated on first use into the kernel cache
// (progress on stderr), run as a child process that steps the unit one operation at a time
// (host/cli/fp_rtl_driver.cpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "kh_fp.h"

namespace kh::cli {

class FpRtl {
public:
    virtual ~FpRtl() = default;
    // One result from one or two operands; false (with a message) if the unit fails or hangs.
    virtual bool run(const uint64_t* a, unsigned n, uint64_t& r, std::string& error) = 0;
};

// op: add, sub, mul, sin, cos or atan. nullptr with a message when generating or building fails.
std::unique_ptr<FpRtl> make_fp_rtl(const kh_fp_fmt& f, const std::string& op, std::string& error);

}  // namespace kh::cli
