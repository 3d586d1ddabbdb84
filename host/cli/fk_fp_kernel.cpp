// fk_fp_kernel.cpp - see fk_fp_kernel.hpp.
#include "fk_fp_kernel.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "csv.hpp"
#include "child.hpp"
#include "fk_kernel.hpp"
#include "manifest.hpp"

namespace kh::cli {

namespace fs = std::filesystem;

bool parse_fp_arith(const std::string& arith, kh_fp_fmt& f, std::string& error)
{
    error.clear();
    unsigned e = 0, m = 0;
    if (arith == "fp32") {
        e = 8, m = 23;
    } else if (arith == "fp64") {
        e = 11, m = 52;
    } else if (arith.compare(0, 3, "fp:") == 0) {
        if (!parse_em(arith.substr(3), e, m)) {
            error = "--arith " + quote_token(arith) + ": expected fp:E,M with two integers, such as fp:8,23";
            return false;
        }
    } else {
        return false;
    }
    f = kh_fp_fmt{static_cast<uint8_t>(e), static_cast<uint8_t>(m), 0};
    if (e > 255 || m > 255 || !kh_fp_fmt_ok(f)) {
        error = "--arith " + arith + ": E must be within 2..11 and M within 4..52";
        return false;
    }
    return true;
}

bool fk_fp_kernel(const std::string& robot_file, const kh_fp_fmt& f, FpDhConfig& cfg, std::string& error,
                  CoreChoice* core, unsigned ii)
{
    std::string robot_text;
    if (!slurp(robot_file, robot_text)) {
        error = "--robot " + robot_file + ": cannot read the file";
        return false;
    }
    // the format spec, as rtl_gen reads it (its name is its file's)
    const std::string name = "e" + std::to_string(f.e) + "m" + std::to_string(f.m);
    const std::string spec = "{\"name\": \"" + name + "\", \"e\": " + std::to_string(f.e) + ", \"m\": " +
                             std::to_string(f.m) + ", \"ftz\": false}\n";
    char key[17];
    std::snprintf(key, sizeof key, "%016llx",
                  static_cast<unsigned long long>(fnv1a(robot_text, fnv1a(spec, fnv1a(KH_GEN_FINGERPRINT)))));
    const fs::path dir = fs::path(KH_CACHE_DIR) / "fpdh" / key;
    const fs::path done = dir / "config.json";
    const DirLock lock(dir.string());  // another kinhls generating the same kernel: wait for it
    std::error_code ec;
    if (!fs::exists(done)) {
        fs::create_directories(dir / "gen", ec);
        if (ec) {
            error = "cannot create the kernel cache " + dir.string() + ": " + ec.message();
            return false;
        }
        std::ofstream(dir / (name + ".json")) << spec;
        std::fprintf(stderr, "kinhls: fk: generating the (%u,%u) floating-point DH program and RTL for %s (rtl_gen, cached in %s)\n",
                     unsigned(f.e), unsigned(f.m), robot_file.c_str(), dir.c_str());
        if (!run_rtl_gen("fpdh --rtl --fmt " + shell_quote((dir / (name + ".json")).string()) + " --robot " +
                             shell_quote(robot_file) + " --out " + shell_quote((dir / "gen").string()),
                         (dir / "rtl_gen.log").string(), error))
            return false;
        CoreManifest core;
        if (!read_single_core((dir / "gen").string(), core, error))
            return false;
        fs::copy_file(fs::path(core.dir) / core.config, done, fs::copy_options::overwrite_existing, ec);
        if (ec) {
            error = "cannot write " + done.string() + ": " + ec.message();
            return false;
        }
    }
    if (core) {
        const auto incomplete = [&](const fs::path& d) {
            error = "the kernel cache " + d.string() + " is incomplete (" + error + "); delete it and try again";
            return false;
        };
        core->cache_dir = dir.string();
        if (!read_single_core((dir / "gen").string(), core->core, error))
            return incomplete(dir);
        std::string why;
        core->variant = pick_variant(core->core, "pipe", ii, why);
        if (core->variant.empty()) {
            // the generator builds the chain at any II: at one the cache lacks, into a directory
            // of its own beside the pipeline's, so that no file a running kinhls uses is rewritten
            const fs::path sub = dir / ("ii" + std::to_string(ii));
            const DirLock lock(sub.string());
            if (!fs::exists(sub / "gen" / "index.json")) {
                std::fprintf(stderr,
                             "kinhls: fk: generating the (%u,%u) floating-point DH chain of %s at II %u (rtl_gen, cached in %s)\n",
                             unsigned(f.e), unsigned(f.m), robot_file.c_str(), ii, sub.c_str());
                if (!run_rtl_gen("fpdh --rtl --fmt " + shell_quote((dir / (name + ".json")).string()) + " --robot " +
                                     shell_quote(robot_file) + " --ii " + std::to_string(ii) + " --out " +
                                     shell_quote((sub / "gen").string()),
                                 (sub / "rtl_gen.log").string(), error))
                    return false;
            }
            core->cache_dir = sub.string();
            if (!read_single_core((sub / "gen").string(), core->core, error))
                return incomplete(sub);
            core->variant = pick_variant(core->core, "pipe", ii, error);
            if (core->variant.empty()) {
                error = "--ii " + std::to_string(ii) + ": the generator made " + error;
                return false;
            }
        }
    }
    return fp_dh_config_from_file(done.string(), cfg, error);
}

}  // namespace kh::cli
