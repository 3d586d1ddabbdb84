// kh_dh_config.cpp - see kh_dh_config.hpp.
#include "kh_dh_config.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "json.hpp"

namespace kh {

namespace {

using cli::json::Value;

struct Reader {
    std::string error;

    const Value *member(const Value &obj, const std::string &key)
    {
        const Value *v = obj.type == Value::Type::kObject ? obj.find(key) : nullptr;
        if (!v && error.empty())
            error = "key '" + key + "' missing";
        return v;
    }

    // an integer in [lo, hi]; JSON numbers are doubles, exact below 2^53
    bool integer(const Value &v, const std::string &key, double lo, double hi, long long &out)
    {
        if (v.type != Value::Type::kNumber || std::floor(v.number) != v.number ||
            std::fabs(v.number) >= 9007199254740992.0 || v.number < lo || v.number > hi) {
            if (error.empty())
                error = "key '" + key + "': expected an integer in its field's range";
            return false;
        }
        out = static_cast<long long>(v.number);
        return true;
    }

    template <typename T>
    bool field(const Value &obj, const std::string &key, double lo, double hi, T &out)
    {
        const Value *v = member(obj, key);
        long long x = 0;
        if (!v || !integer(*v, key, lo, hi, x))
            return false;
        out = static_cast<T>(x);
        return true;
    }

    template <typename T>
    bool array(const Value &obj, const std::string &key, std::size_t max, double lo, double hi,
               T *out, std::size_t &count)
    {
        const Value *v = member(obj, key);
        if (!v)
            return false;
        if (v->type != Value::Type::kArray || v->items.size() > max) {
            if (error.empty())
                error = "key '" + key + "': expected a list of at most " + std::to_string(max);
            return false;
        }
        count = v->items.size();
        for (std::size_t i = 0; i < count; i++) {
            long long x = 0;
            if (!integer(v->items[i], key + "[" + std::to_string(i) + "]", lo, hi, x))
                return false;
            out[i] = static_cast<T>(x);
        }
        return true;
    }
};

constexpr double kI64 = 9007199254740991.0;  // every int64 field: |v| < 2^53 (checked)

bool hex_u64(const Value &v, uint64_t &out)
{
    if (v.type != Value::Type::kString || v.text.size() < 3 || v.text.size() > 18 ||
        v.text.compare(0, 2, "0x") != 0)
        return false;
    out = 0;
    for (std::size_t i = 2; i < v.text.size(); i++) {
        const char ch = v.text[i];
        int d;
        if (ch >= '0' && ch <= '9')
            d = ch - '0';
        else if (ch >= 'a' && ch <= 'f')
            d = ch - 'a' + 10;
        else
            return false;
        out = out << 4 | static_cast<uint64_t>(d);
    }
    return true;
}

}  // namespace

bool dh_config_from_json(const std::string &text, kh_dh_cfg &c, std::string &error)
{
    Value doc;
    if (!cli::json::parse(text, doc, error))
        return false;
    std::memset(&c, 0, sizeof c);
    Reader r;
    bool ok = r.field(doc, "n_joints", 1, KH_DH_MAX_JOINTS, c.n_joints) &&
              r.field(doc, "iters", 1, KH_ROT_MAX_ITERS, c.iters) &&
              r.field(doc, "in_width", 2, 62, c.in_width) &&
              r.field(doc, "out_width", 2, 62, c.out_width) && r.field(doc, "iw", 2, 62, c.iw) &&
              r.field(doc, "zw", 2, 62, c.zw) && r.field(doc, "out_shift", 1, 62, c.out_shift) &&
              r.field(doc, "angle_frac", 0, 62, c.angle_frac) &&
              r.field(doc, "angle_guard", 0, 30, c.angle_guard) &&
              r.field(doc, "len_frac", 0, 62, c.len_frac) &&
              r.field(doc, "pos_frac", 0, 62, c.pos_frac) &&
              r.field(doc, "axis_frac", 0, 62, c.axis_frac) &&
              r.field(doc, "pos_out_frac", 0, 100, c.pos_out_frac) &&
              r.field(doc, "axis_out_frac", 0, 62, c.axis_out_frac) &&
              r.field(doc, "len_shift", -62, 62, c.len_shift) &&
              r.field(doc, "pi_half_z", 0, kI64, c.pi_half_z) &&
              r.field(doc, "pi_z", 0, kI64, c.pi_z) && r.field(doc, "two_pi_z", 0, kI64, c.two_pi_z);
    std::size_t n = 0;
    ok = ok && r.array(doc, "atan", KH_ROT_MAX_ITERS, 0, kI64, c.atan, n);
    if (ok && n != c.iters) {
        error = "key 'atan': expected one entry per iteration";
        return false;
    }
    const Value *csd = ok ? r.member(doc, "csd") : nullptr;
    if (csd) {
        if (csd->type != Value::Type::kArray || csd->items.size() > KH_ROT_MAX_CSD) {
            error = "key 'csd': expected at most 32 digits";
            return false;
        }
        c.n_csd = static_cast<uint8_t>(csd->items.size());
        for (std::size_t i = 0; i < csd->items.size() && ok; i++) {
            const Value &d = csd->items[i];
            long long sh = 0, sg = 0;
            ok = d.type == Value::Type::kArray && d.items.size() == 2 &&
                 r.integer(d.items[0], "csd", 0, 63, sh) && r.integer(d.items[1], "csd", -1, 1, sg) &&
                 sg != 0;
            c.csd_shift[i] = static_cast<uint8_t>(sh);
            c.csd_sign[i] = static_cast<int8_t>(sg);
            if (!ok && r.error.empty())
                r.error = "key 'csd': expected [shift, +-1] digits";
        }
    }
    const Value *joints = ok ? r.member(doc, "joints") : nullptr;
    if (joints) {
        if (joints->type != Value::Type::kArray || joints->items.size() != c.n_joints) {
            error = "key 'joints': expected one entry per joint";
            return false;
        }
        for (std::size_t i = 0; i < c.n_joints && ok; i++) {
            const Value &j = joints->items[i];
            const Value *pr = r.member(j, "prismatic");
            ok = pr && pr->type == Value::Type::kBool;
            if (!ok) {
                error = "key 'joints[" + std::to_string(i) + "].prismatic': expected true or false";
                return false;
            }
            c.prismatic[i] = pr->boolean ? 1 : 0;
            ok = r.field(j, "n_red", 0, 4, c.n_red[i]) && r.field(j, "offset", -kI64, kI64, c.offset[i]) &&
                 r.field(j, "lo", -kI64, kI64, c.lo[i]) && r.field(j, "hi", -kI64, kI64, c.hi[i]);
        }
    }
    const Value *init = ok ? r.member(doc, "init") : nullptr;
    if (init) {
        ok = init->type == Value::Type::kArray && init->items.size() == 4;
        for (std::size_t i = 0; ok && i < 4; i++) {
            std::size_t m = 0;
            Value wrap;
            wrap.type = Value::Type::kObject;
            wrap.members.emplace_back("init", init->items[i]);
            ok = r.array(wrap, "init", 3, -kI64, kI64, c.init[i], m) && m == 3;
        }
        if (!ok && r.error.empty())
            r.error = "key 'init': expected 4 vectors of 3 integers";
    }
    const Value *ops = ok ? r.member(doc, "ops") : nullptr;
    if (ops) {
        if (ops->type != Value::Type::kArray || ops->items.size() > KH_DH_MAX_OPS) {
            error = "key 'ops': expected at most " + std::to_string(KH_DH_MAX_OPS) + " operations";
            return false;
        }
        c.n_ops = static_cast<uint8_t>(ops->items.size());
        for (std::size_t i = 0; i < ops->items.size() && ok; i++) {
            const Value &o = ops->items[i];
            kh_dh_op &op = c.ops[i];
            ok = r.field(o, "kind", 0, KH_DH_ADD_JOINT, op.kind) && r.field(o, "axis", 0, 2, op.axis) &&
                 r.field(o, "joint", 0, c.n_joints - 1, op.joint) && r.field(o, "pre", 0, 3, op.pre) &&
                 r.field(o, "live", 0, 15, op.live) &&
                 r.field(o, "value", -kI64, kI64, op.value);
            const Value *sg = ok ? r.member(o, "sigma") : nullptr;
            if (ok && (!sg || !hex_u64(*sg, op.sigma))) {
                error = "key 'ops[" + std::to_string(i) + "].sigma': expected a hexadecimal string";
                return false;
            }
        }
    }
    if (!ok) {
        error = r.error.empty() ? "invalid configuration" : r.error;
        return false;
    }
    return true;
}

bool dh_config_from_file(const std::string &path, kh_dh_cfg &cfg, std::string &error)
{
    std::ifstream f(path, std::ios::in | std::ios::binary);
    if (!f.is_open()) {
        error = path + ": cannot open it";
        return false;
    }
    std::ostringstream s;
    s << f.rdbuf();
    if (!dh_config_from_json(s.str(), cfg, error)) {
        error = path + ": " + error;
        return false;
    }
    return true;
}

}  // namespace kh
