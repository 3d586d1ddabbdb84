// kh_fp_dh_config.cpp - see kh_fp_dh_config.hpp.
#include "kh_fp_dh_config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "json.hpp"

namespace kh {

namespace {

using cli::json::Value;

bool fail(std::string &error, const std::string &key, const std::string &what)
{
    error = "key '" + key + "': " + what;
    return false;
}

bool integer(const Value *v, const std::string &key, long lo, long hi, long &out, std::string &error)
{
    if (!v) return fail(error, key, "missing");
    if (v->type != Value::Type::kNumber || std::floor(v->number) != v->number || v->number < lo || v->number > hi)
        return fail(error, key, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    out = static_cast<long>(v->number);
    return true;
}

bool boolean(const Value *v, const std::string &key, bool &out, std::string &error)
{
    if (!v) return fail(error, key, "missing");
    if (v->type != Value::Type::kBool) return fail(error, key, "expected true or false");
    out = v->boolean;
    return true;
}

// a bit pattern "0x..." that fits the format's n bits
bool bits(const Value *v, const std::string &key, unsigned n, uint64_t &out, std::string &error)
{
    if (!v) return fail(error, key, "missing");
    if (v->type != Value::Type::kString || v->text.size() < 3 || v->text.size() > 18 || v->text.compare(0, 2, "0x") != 0)
        return fail(error, key, "expected a hexadecimal bit pattern \"0x...\"");
    out = 0;
    for (std::size_t i = 2; i < v->text.size(); i++) {
        const char ch = v->text[i];
        const int d = ch >= '0' && ch <= '9' ? ch - '0' : ch >= 'a' && ch <= 'f' ? ch - 'a' + 10 : -1;
        if (d < 0) return fail(error, key, "expected a hexadecimal bit pattern \"0x...\"");
        out = out << 4 | static_cast<uint64_t>(d);
    }
    if (n < 64 && (out >> n)) return fail(error, key, "does not fit the " + std::to_string(n) + "-bit format");
    return true;
}

const Value *array(const Value &doc, const std::string &key, std::size_t lo, std::size_t hi, std::string &error)
{
    const Value *v = doc.find(key);
    if (!v) {
        fail(error, key, "missing");
        return nullptr;
    }
    if (v->type != Value::Type::kArray || v->items.size() < lo || v->items.size() > hi) {
        fail(error, key, "expected a list of " + std::to_string(lo) + ".." + std::to_string(hi) + " entries");
        return nullptr;
    }
    return v;
}

}  // namespace

bool fp_dh_config_from_json(const std::string &text, FpDhConfig &out, std::string &error)
{
    Value doc;
    if (!cli::json::parse(text, doc, error)) return false;
    if (doc.type != Value::Type::kObject) return fail(error, "(top)", "expected an object");
    out = FpDhConfig{};
    kh_fp_dh_cfg &c = out.cfg;
    long e = 0, m = 0, nj = 0, tool = 0;
    bool ftz = false;
    if (!integer(doc.find("e"), "e", KH_FP_E_MIN, KH_FP_E_MAX, e, error) ||
        !integer(doc.find("m"), "m", KH_FP_M_MIN, KH_FP_M_MAX, m, error) || !boolean(doc.find("ftz"), "ftz", ftz, error) ||
        !integer(doc.find("n_joints"), "n_joints", 1, KH_FP_DH_MAX_JOINTS, nj, error) ||
        !integer(doc.find("has_tool"), "has_tool", 0, 1, tool, error))
        return false;
    c.f = kh_fp_fmt{static_cast<uint8_t>(e), static_cast<uint8_t>(m), static_cast<uint8_t>(ftz)};
    c.n_joints = static_cast<uint8_t>(nj);
    c.has_tool = static_cast<uint8_t>(tool);
    const unsigned n = static_cast<unsigned>(e + m + 1);
    const Value *ops = array(doc, "ops", 0, KH_FP_DH_MAX_OPS, error);
    if (!ops) return false;
    c.n_ops = static_cast<uint8_t>(ops->items.size());
    for (std::size_t i = 0; i < ops->items.size(); i++) {
        const Value &o = ops->items[i];
        const std::string at = "ops[" + std::to_string(i) + "].";
        long kind = 0, axis = 0, joint = 0, k = 0;
        if (o.type != Value::Type::kObject) return fail(error, "ops[" + std::to_string(i) + "]", "expected an object");
        if (!integer(o.find("kind"), at + "kind", 0, 4, kind, error) || !integer(o.find("axis"), at + "axis", 0, 2, axis, error) ||
            !integer(o.find("joint"), at + "joint", 0, nj - 1, joint, error) || !integer(o.find("k"), at + "k", 0, 3, k, error) ||
            !bits(o.find("c"), at + "c", n, c.op[i].c, error) || !bits(o.find("s"), at + "s", n, c.op[i].s, error))
            return false;
        if (axis == 1) return fail(error, at + "axis", "expected 0 (X) or 2 (Z)");
        c.op[i].kind = static_cast<uint8_t>(kind);
        c.op[i].axis = static_cast<uint8_t>(axis);
        c.op[i].joint = static_cast<uint8_t>(joint);
        c.op[i].k = static_cast<uint8_t>(k);
    }
    for (const char *key : {"base", "tool"}) {
        const Value *v = array(doc, key, 12, 12, error);
        if (!v) return false;
        for (int i = 0; i < 12; i++)
            if (!bits(&v->items[i], std::string(key) + "[" + std::to_string(i) + "]", n,
                      std::string(key) == "base" ? c.base[i] : c.tool[i], error))
                return false;
    }
    const Value *pr = array(doc, "prismatic", nj, nj, error), *lo = pr ? array(doc, "lo", nj, nj, error) : nullptr,
                *hi = lo ? array(doc, "hi", nj, nj, error) : nullptr;
    if (!hi) return false;
    for (long j = 0; j < nj; j++) {
        long p = 0;
        if (!integer(&pr->items[j], "prismatic", 0, 1, p, error)) return false;
        if (lo->items[j].type != Value::Type::kNumber || hi->items[j].type != Value::Type::kNumber)
            return fail(error, "lo/hi", "expected numbers");
        out.prismatic.push_back(static_cast<int>(p));
        out.lo.push_back(lo->items[j].number);
        out.hi.push_back(hi->items[j].number);
    }
    const Value *r = doc.find("reach");
    if (!r || r->type != Value::Type::kNumber) return fail(error, "reach", "expected a number");
    out.reach = r->number;
    return true;
}

bool fp_dh_config_from_file(const std::string &path, FpDhConfig &out, std::string &error)
{
    std::ifstream f(path);
    if (!f.is_open()) {
        error = path + ": cannot read the file";
        return false;
    }
    std::ostringstream s;
    s << f.rdbuf();
    if (!fp_dh_config_from_json(s.str(), out, error)) {
        error = path + ": " + error;
        return false;
    }
    return true;
}

}  // namespace kh
