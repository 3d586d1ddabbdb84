// fk_kernel.hpp - the DH kernel configuration for `kinhls fk`: the one rtl_gen generated for a
// built-in robot and spec at build time, or, for any other robot file or spec, one generated on
// first use into a cache under build/ (python3 -m rtl_gen dh), keyed by the files' contents.
#pragma once

#include <cstdint>
#include <string>

#include "kh_dh_fk.h"

namespace kh::cli {

struct FkKernelRequest {
    std::string robot;      // --robot as given (a file or a built-in name)
    std::string robot_file; // the file it names
    bool builtin = false;   // robot names a built-in
    std::string spec_file;  // --config (an arithmetic spec, specs/dh/*.json); empty: d32
};

// s quoted for /bin/sh (the cache paths and user file names go into generator commands).
std::string shell_quote(const std::string& s);

// FNV-1a, 64 bits, of text after h: the kernel caches' keys (not a security boundary: the cache
// is the user's own build tree).
uint64_t fnv1a(const std::string& text, uint64_t h = 14695981039346656037ull);

// The whole of a file; false if it cannot be read.
bool slurp(const std::string& path, std::string& text);

// Runs `python3 -m rtl_gen ARGS` from the source tree with its output in log; false with the
// generator's own message (its "rtl_gen: " prefix dropped), or a plain one, in error.
bool run_rtl_gen(const std::string& args, const std::string& log, std::string& error);

// Fills cfg; false with a message for the user (the generator's own message included). With
// gen_dir, the kernel always comes from the cache (built-ins included) and *gen_dir receives the
// directory of its generated files (header, JSON, Verilog).
bool fk_kernel(const FkKernelRequest& req, kh_dh_cfg& cfg, std::string& error,
               std::string* gen_dir = nullptr);

}  // namespace kh::cli
