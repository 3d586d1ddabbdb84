// options.hpp - the argument parser every kinhls subcommand uses: long options only, "--opt value"
// or "--opt=value", each at most once; "-h" is "--help". No positional arguments.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace kh::cli {

struct OptionSpec {
    std::string name;  // without the leading "--"
    bool takes_value;
};

class Options {
public:
    bool has(const std::string& name) const { return values_.count(name) != 0; }
    // The option's value ("" for a flag); call only when has(name).
    const std::string& value(const std::string& name) const { return values_.at(name); }
    // The value, or fallback when the option was not given.
    std::string value_or(const std::string& name, const std::string& fallback) const
    {
        return has(name) ? value(name) : fallback;
    }

private:
    friend bool parse_options(const std::vector<std::string>&, const std::vector<OptionSpec>&,
                              Options&, std::string&);
    std::map<std::string, std::string> values_;
};

// Parses args against specs. On an unknown option, a missing or unexpected value, a repeated
// option or a positional argument: false, with a message for the user in error.
bool parse_options(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                   Options& out, std::string& error);

}  // namespace kh::cli
