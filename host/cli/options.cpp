// options.cpp - see options.hpp.
#include "options.hpp"

namespace kh::cli {

namespace {

const OptionSpec* find_spec(const std::vector<OptionSpec>& specs, const std::string& name)
{
    for (const OptionSpec& s : specs)
        if (s.name == name)
            return &s;
    return nullptr;
}

}  // namespace

bool parse_options(const std::vector<std::string>& args, const std::vector<OptionSpec>& specs,
                   Options& out, std::string& error)
{
    out.values_.clear();
    for (std::size_t i = 0; i < args.size(); i++) {
        std::string arg = args[i] == "-h" ? "--help" : args[i];
        if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
            error = "unexpected argument '" + args[i] + "'";
            return false;
        }
        std::string name = arg.substr(2), value;
        const std::size_t eq = name.find('=');
        const bool inline_value = eq != std::string::npos;
        if (inline_value) {
            value = name.substr(eq + 1);
            name.resize(eq);
        }
        const OptionSpec* spec = find_spec(specs, name);
        if (!spec) {
            error = "unknown option '--" + name + "'";
            return false;
        }
        if (out.has(name)) {
            error = "option '--" + name + "' given twice";
            return false;
        }
        if (!spec->takes_value) {
            if (inline_value) {
                error = "option '--" + name + "' takes no value";
                return false;
            }
        } else if (!inline_value) {
            // the next argument is the value, unless it is another option ("--l1 --l2 60" is a
            // forgotten value); a single '-' still allows negative numbers
            if (i + 1 >= args.size() || args[i + 1].compare(0, 2, "--") == 0) {
                error = "option '--" + name + "' needs a value";
                return false;
            }
            value = args[++i];
        }
        if (spec->takes_value && value.empty()) {
            error = "option '--" + name + "' needs a value";
            return false;
        }
        out.values_[name] = value;
    }
    return true;
}

}  // namespace kh::cli
