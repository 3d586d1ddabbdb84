// variant.cpp - see variant.hpp.
#include "variant.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "csv.hpp"
#include "fk_kernel.hpp"
#include "kh_kernels.h"

namespace kh::cli {

namespace fs = std::filesystem;

bool parse_ii(const Options& opts, unsigned& ii, std::string& error)
{
    ii = 0;
    if (!opts.has("ii"))
        return true;
    const std::string& s = opts.value("ii");
    unsigned long v = 0;
    bool ok = !s.empty() && s.size() <= 7;
    for (char ch : s) {
        if (ch < '0' || ch > '9')
            ok = false;
        else
            v = v * 10 + static_cast<unsigned long>(ch - '0');
    }
    if (!ok || v < 1 || v > kMaxIi) {
        error = "--ii " + quote_token(s) + ": expected an initiation interval, an integer from 1 to " +
                std::to_string(kMaxIi);
        return false;
    }
    ii = static_cast<unsigned>(v);
    return true;
}

namespace {

// the IIs of the variants of def's layout, ascending, each once
std::vector<unsigned> iis_of(const CoreManifest& m, const CoreVariant& def)
{
    std::vector<unsigned> v;
    for (const auto& p : m.variants)
        if (p.second.layout == def.layout)
            v.push_back(p.second.ii);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

}  // namespace

std::string ii_list(const CoreManifest& m, const std::string& def)
{
    const CoreVariant* d = m.variant(def);
    std::string s;
    if (d)
        for (unsigned ii : iis_of(m, *d)) s += (s.empty() ? "" : ", ") + std::to_string(ii);
    return s;
}

std::string pick_variant(const CoreManifest& m, const std::string& def, unsigned ii, std::string& error)
{
    const CoreVariant* d = m.variant(def);
    if (!d) {
        error = m.dir + ": the core has no variant '" + def + "'";
        return "";
    }
    if (ii == 0 || ii == d->ii)
        return def;
    std::vector<std::string> found;
    for (const auto& p : m.variants)
        if (p.second.layout == d->layout && p.second.ii == ii)
            found.push_back(p.first);
    if (found.size() == 1)
        return found[0];
    if (found.empty()) {
        error = "no variant at II " + std::to_string(ii) + " (its IIs: " + ii_list(m, def) + ")";
    } else {
        error = "several variants at II " + std::to_string(ii) + ":";
        for (const auto& f : found) error += " " + f;
    }
    return "";
}

std::string built_core_cache(const CoreManifest& core)
{
    std::string text;
    slurp((fs::path(core.dir) / "manifest.json").string(), text);
    char key[17];
    std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(fnv1a(text, fnv1a(KH_GEN_FINGERPRINT))));
    return (fs::path(KH_CACHE_DIR) / core.kind / (core.name + "-" + key)).string();
}

uint32_t batch_timeout_us(const CoreVariant& v)
{
    const uint64_t core = static_cast<uint64_t>(v.latency) + static_cast<uint64_t>(KH_CHUNK) * v.ii;
    const uint64_t cycles = std::max<uint64_t>(1000000, 100 * core);
    return static_cast<uint32_t>(std::min<uint64_t>(cycles / 100, UINT32_MAX));  // 100 cycles per us
}

}  // namespace kh::cli
