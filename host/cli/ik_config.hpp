// ik_config.hpp - the biped IK configurations compiled into this build, and --config NAME|FILE.
#pragma once

#include <string>
#include <vector>

#include "kh_biped_ik.h"

namespace kh::cli {

struct IkConfig {
    std::string name;         // the spec's "name", e.g. "ik8"
    const kh_biped_cfg* cfg;  // the generated constants (build/.../gen/biped/<name>/)
};

// The compiled configurations, the default (the seed's ik8) first.
const std::vector<IkConfig>& ik_configs();

// "ik8, ik16": for messages.
std::string ik_config_names();

// arg is a compiled name, else a path to a JSON spec (specs/biped/*.json) whose "name" is
// compiled in and whose formats agree with the compiled constants. False with a message.
bool resolve_ik_config(const std::string& arg, IkConfig& out, std::string& error);

}  // namespace kh::cli
