// fk_fp_kernel.hpp - the floating-point DH chain for `kinhls fk --arith fp32|fp64|fp:E,M`: the
// operation program and constants that rtl_gen fpdh writes for a robot file and a format,
// generated on first use into a cache under build/ keyed by the robot file, the format and the
// generator (the same cache rules as the CORDIC kernel's, fk_kernel.hpp).
#pragma once

#include <string>

#include "kh_fp.h"
#include "kh_fp_dh_config.hpp"
#include "variant.hpp"

namespace kh::cli {

// true and f set when arith names a floating-point format (fp32, fp64, fp:E,M); false with
// error empty when it does not look like one, with error set when it does but is not valid.
bool parse_fp_arith(const std::string& arith, kh_fp_fmt& f, std::string& error);

// The configuration of robot_file in f; false with a message for the user. The cache holds the
// chain's RTL too (rtl_gen fpdh --rtl); with core, *core receives the variant at II ii (0: the
// pipeline), which a II the cache does not hold yet is generated for (rtl_gen fpdh --rtl --ii).
bool fk_fp_kernel(const std::string& robot_file, const kh_fp_fmt& f, FpDhConfig& cfg, std::string& error,
                  CoreChoice* core = nullptr, unsigned ii = 0);

}  // namespace kh::cli
