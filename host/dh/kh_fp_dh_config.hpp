// kh_fp_dh_config.hpp - a floating-point DH chain configuration (kh_fp_dh_cfg) read at run time
// from the JSON that rtl_gen writes beside each generated header (python3 -m rtl_gen fpdh), so
// that a host runs the C model of a robot it was not compiled for, with the generator's
// constants bit for bit.
#pragma once

#include <string>
#include <vector>

#include "kh_fp_dh.h"

namespace kh {

struct FpDhConfig {
    kh_fp_dh_cfg cfg{};
    std::vector<int> prismatic;
    std::vector<double> lo, hi;  // limits of q (radians or the robot's length unit)
    double reach = 0;
};

// Parses the generator's JSON; false with a message naming the key on any error.
bool fp_dh_config_from_json(const std::string &text, FpDhConfig &out, std::string &error);
bool fp_dh_config_from_file(const std::string &path, FpDhConfig &out, std::string &error);

}  // namespace kh
