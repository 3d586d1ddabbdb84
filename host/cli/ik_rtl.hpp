// ik_rtl.hpp - the RTL backend of `kinhls ik`: the generated pipelined biped core (Verilator),
// driven through its valid/ready ports one two-leg solution at a time.
#pragma once

#include <memory>
#include <string>

#include "kh_biped_ik.h"

namespace kh::cli {

class IkRtl {
public:
    virtual ~IkRtl() = default;
    // Runs both legs' codes through the core; false (with a message) if the core never answers.
    virtual bool solve(const kh_ik_leg_in in[2], kh_ik_leg_out out[2], std::string& error) = 0;
};

// The simulated core of a compiled configuration (ik8, ik16), or nullptr (with a message) when
// this build has no RTL for it.
std::unique_ptr<IkRtl> make_ik_rtl(const std::string& config_name, std::string& error);

}  // namespace kh::cli
