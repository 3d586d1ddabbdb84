// common.cpp - see common.hpp.
#include "common.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

namespace kh::cli {

std::vector<OptionSpec> common_option_specs()
{
    return {{"in", true}, {"backend", true}, {"help", false}};
}

bool parse_backend(const Options& opts, Backend& backend, std::string& error)
{
    const std::string b = opts.value_or("backend", "model");
    if (b == "model")
        backend = Backend::kModel;
    else if (b == "rtl")
        backend = Backend::kRtl;
    else if (b == "ref")
        backend = Backend::kRef;
    else {
        error = "unknown backend '" + b + "' (model, rtl or ref)";
        return false;
    }
    return true;
}

std::string internal_failure(Backend backend, const char* rtl_name, const std::string& why)
{
    return std::string("internal failure of the ") + (backend == Backend::kRtl ? rtl_name : "C model") + ": " + why;
}

bool open_input(const Options& opts, std::ifstream& file, std::istream*& in, std::string& error)
{
    if (!opts.has("in") || opts.value("in") == "-") {
        in = &std::cin;
        return true;
    }
    const std::string& path = opts.value("in");
    std::error_code ec;
    // a directory opens as a stream on Linux and only fails at the first read
    if (std::filesystem::is_directory(path, ec)) {
        error = "cannot read '" + path + "': it is a directory";
        return false;
    }
    errno = 0;
    file.open(path, std::ios::in | std::ios::binary);
    if (!file.is_open()) {
        error = "cannot read '" + path + "': " + (errno ? std::strerror(errno) : "cannot open");
        return false;
    }
    in = &file;
    return true;
}

std::string format_real(double v)
{
    if (std::isnan(v))
        return "nan";
    char b[40];
    std::snprintf(b, sizeof b, "%.15g", v);
    return b;
}

std::string format_int(int64_t v)
{
    return std::to_string(v);
}

int run_command(const std::string& command, const std::vector<std::string>& args,
                const std::vector<OptionSpec>& own_options, void (*print_help)(),
                const std::function<bool(const Options&, std::string&)>& configure,
                const std::string& header, const RowHandler& handle)
{
    std::vector<OptionSpec> specs = common_option_specs();
    specs.insert(specs.end(), own_options.begin(), own_options.end());
    Options opts;
    std::string error;
    if (!parse_options(args, specs, opts, error)) {
        report(command, error + " (see kinhls " + command + " --help)");
        return kExitUsage;
    }
    if (opts.has("help")) {
        print_help();
        return kExitOk;
    }
    if (!configure(opts, error)) {
        report(command, error);
        return kExitUsage;
    }
    std::ifstream file;
    std::istream* in = nullptr;
    if (!open_input(opts, file, in, error)) {
        report(command, error);
        return kExitUsage;
    }
    return run_batch(*in, command, header, handle);
}

}  // namespace kh::cli
