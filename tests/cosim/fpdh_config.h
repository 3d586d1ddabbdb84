// fpdh_config.h - the floating-point DH chain's configuration for a cosimulation, read once from
// KH_FPDH_JSON (the generated kh_fpdh_<robot>_<fmt>.json, as the CLI reads it); a file that does
// not read is fatal, with its error.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "kh_fp_dh_config.hpp"

inline const kh::FpDhConfig& fpdh_config()
{
    static const kh::FpDhConfig c = [] {
        kh::FpDhConfig out;
        std::string error;
        if (!kh::fp_dh_config_from_file(KH_FPDH_JSON, out, error)) {
            std::fprintf(stderr, "%s: %s\n", KH_FPDH_JSON, error.c_str());
            std::abort();
        }
        return out;
    }();
    return c;
}
