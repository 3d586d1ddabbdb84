// manifest.hpp - the reader of a generated core's manifest (rtl_gen/manifest.py writes it as
// <core dir>/manifest.json) and of a generator run's indexes (<out>/index.json: the cores it
// wrote; <axi out>/wrappers.json: the bus wrappers). The CLI finds every generated name here.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "json.hpp"

namespace kh::cli {

struct CoreVariant {
    std::string module;                // the top module
    std::vector<std::string> sources;  // file names in the core's directory
    unsigned latency = 0;              // cycles from the accepting handshake to m_valid
    unsigned ii = 0;                   // cycles between accepted inputs
    std::string layout;                // the item layout its ports follow (rtl_gen/layout.py)
};

struct CoreManifest {
    std::string dir;  // the core's directory (the manifest's)
    std::string kind, name, header, symbol, config;
    std::vector<std::pair<std::string, CoreVariant>> variants;
    json::Value params;  // the family's own facts

    const CoreVariant* variant(const std::string& v) const;
    // A string or number parameter as text ("" when there is none).
    std::string param(const std::string& key) const;
};

// path: a manifest.json or the directory that holds one. false with a message naming the file.
bool read_manifest(const std::string& path, CoreManifest& out, std::string& error);

// The cores a generator run listed in out_dir/index.json, their manifests read.
bool read_index(const std::string& out_dir, std::vector<CoreManifest>& out, std::string& error);

// Every core `rtl_gen all` wrote into gen_dir (gen_dir/cores.json), their manifests read.
bool read_cores(const std::string& gen_dir, std::vector<CoreManifest>& out, std::string& error);

// The one core of a generator run that writes one (a robot with one spec): false unless the
// index lists exactly one.
bool read_single_core(const std::string& out_dir, CoreManifest& out, std::string& error);

// The bus wrapper of a core's module from axi_dir/wrappers.json: its module name, its directory
// and the value of its ID register.
bool read_wrapper(const std::string& axi_dir, const std::string& module, std::string& name, std::string& dir,
                  uint32_t& id, std::string& error);

}  // namespace kh::cli
