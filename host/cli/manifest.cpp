// manifest.cpp - see manifest.hpp.
#include "manifest.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kh::cli {

namespace fs = std::filesystem;
using json::Value;

namespace {

bool read_json(const std::string& path, Value& v, std::string& error)
{
    std::ifstream f(path, std::ios::in | std::ios::binary);
    if (!f.is_open()) {
        error = path + ": cannot read the file";
        return false;
    }
    std::ostringstream s;
    s << f.rdbuf();
    std::string why;
    if (!json::parse(s.str(), v, why)) {
        error = path + ": " + why;
        return false;
    }
    if (v.type != Value::Type::kObject) {
        error = path + ": expected an object";
        return false;
    }
    return true;
}

bool text_field(const Value& obj, const char* key, std::string& out)
{
    const Value* v = obj.find(key);
    if (!v || v->type != Value::Type::kString)
        return false;
    out = v->text;
    return true;
}

bool count_field(const Value& obj, const char* key, unsigned& out)
{
    const Value* v = obj.find(key);
    if (!v || v->type != Value::Type::kNumber || v->number < 0 || v->number > 4294967295.0 ||
        v->number != std::floor(v->number))
        return false;
    out = static_cast<unsigned>(v->number);
    return true;
}

}  // namespace

const CoreVariant* CoreManifest::variant(const std::string& v) const
{
    for (const auto& p : variants)
        if (p.first == v)
            return &p.second;
    return nullptr;
}

std::string CoreManifest::param(const std::string& key) const
{
    const Value* v = params.find(key);
    if (!v)
        return "";
    if (v->type == Value::Type::kString)
        return v->text;
    if (v->type == Value::Type::kNumber) {
        std::ostringstream s;
        s << v->number;
        return s.str();
    }
    return "";
}

bool read_manifest(const std::string& path, CoreManifest& out, std::string& error)
{
    const fs::path p = fs::is_directory(path) ? fs::path(path) / "manifest.json" : fs::path(path);
    Value doc;
    if (!read_json(p.string(), doc, error))
        return false;
    out = CoreManifest{};
    out.dir = p.parent_path().string();
    std::string schema;
    const Value* vs = doc.find("variants");
    const Value* params = doc.find("params");
    if (!text_field(doc, "schema", schema) || schema != "kinhls-core/1" || !text_field(doc, "kind", out.kind) ||
        !text_field(doc, "name", out.name) || !text_field(doc, "header", out.header) ||
        !text_field(doc, "symbol", out.symbol) || !text_field(doc, "config", out.config) || !vs ||
        vs->type != Value::Type::kObject || !params || params->type != Value::Type::kObject) {
        error = p.string() + ": not a kinhls-core/1 manifest";
        return false;
    }
    out.params = *params;
    for (const auto& m : vs->members) {
        CoreVariant cv;
        const Value* srcs = m.second.find("sources");
        if (m.second.type != Value::Type::kObject || !text_field(m.second, "module", cv.module) ||
            !count_field(m.second, "latency", cv.latency) || !count_field(m.second, "ii", cv.ii) || !srcs ||
            srcs->type != Value::Type::kArray) {
            error = p.string() + ": variant '" + m.first + "' lacks its module, sources, latency or ii";
            return false;
        }
        for (const auto& s : srcs->items) {
            if (s.type != Value::Type::kString) {
                error = p.string() + ": variant '" + m.first + "': a source that is not a file name";
                return false;
            }
            cv.sources.push_back(s.text);
        }
        text_field(m.second, "layout", cv.layout);  // optional: "" when the family names none
        out.variants.emplace_back(m.first, std::move(cv));
    }
    return true;
}

namespace {

// An index (name -> {kind, dir}) in out_dir, as index.json and cores.json are.
bool read_listed(const std::string& out_dir, const char* file, std::vector<CoreManifest>& out, std::string& error)
{
    Value doc;
    if (!read_json((fs::path(out_dir) / file).string(), doc, error))
        return false;
    out.clear();
    for (const auto& m : doc.members) {
        std::string dir;
        if (m.second.type != Value::Type::kObject || !text_field(m.second, "dir", dir)) {
            error = out_dir + "/" + file + ": entry '" + m.first + "' has no directory";
            return false;
        }
        CoreManifest c;
        if (!read_manifest((fs::path(out_dir) / dir).string(), c, error))
            return false;
        out.push_back(std::move(c));
    }
    return true;
}

}  // namespace

bool read_index(const std::string& out_dir, std::vector<CoreManifest>& out, std::string& error)
{
    return read_listed(out_dir, "index.json", out, error);
}

bool read_cores(const std::string& gen_dir, std::vector<CoreManifest>& out, std::string& error)
{
    return read_listed(gen_dir, "cores.json", out, error);
}

bool read_single_core(const std::string& out_dir, CoreManifest& out, std::string& error)
{
    std::vector<CoreManifest> cores;
    if (!read_index(out_dir, cores, error))
        return false;
    if (cores.size() != 1) {
        error = out_dir + "/index.json: expected one generated core, found " + std::to_string(cores.size());
        return false;
    }
    out = std::move(cores[0]);
    return true;
}

bool read_wrapper(const std::string& axi_dir, const std::string& module, std::string& name, std::string& dir,
                  uint32_t& id, std::string& error)
{
    Value doc;
    if (!read_json((fs::path(axi_dir) / "wrappers.json").string(), doc, error))
        return false;
    const Value* w = doc.find(module);
    std::string rel;
    unsigned idv = 0;
    if (!w || w->type != Value::Type::kObject || !text_field(*w, "name", name) || !text_field(*w, "dir", rel) ||
        !count_field(*w, "id", idv)) {
        error = axi_dir + "/wrappers.json: no bus wrapper of " + module;
        return false;
    }
    dir = (fs::path(axi_dir) / rel).string();
    id = idv;
    return true;
}

}  // namespace kh::cli
