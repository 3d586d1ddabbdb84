// kh_dh_config.hpp - a DH kernel configuration (kh_dh_cfg) read at run time from the JSON that
// rtl_gen writes beside each generated header (python3 -m rtl_gen dh ... writes both from the
// same numbers), so that a host can run the C model of a robot it was not compiled for.
#pragma once

#include <string>

#include "kh_dh_fk.h"

namespace kh {

// Parses the generator's JSON; false with a message naming the key on any error (a value out of
// its field's range included: the configuration is never truncated).
bool dh_config_from_json(const std::string &text, kh_dh_cfg &cfg, std::string &error);

// The same from a file.
bool dh_config_from_file(const std::string &path, kh_dh_cfg &cfg, std::string &error);

}  // namespace kh
