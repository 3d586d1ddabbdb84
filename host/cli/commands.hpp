// commands.hpp - the kinhls subcommands; each takes the arguments after its name and returns the
// exit status (batch.hpp).
#pragma once

#include <string>
#include <vector>

namespace kh::cli {

int cmd_ik(const std::vector<std::string>& args);
int cmd_fk(const std::vector<std::string>& args);
int cmd_fp(const std::vector<std::string>& args);

}  // namespace kh::cli
