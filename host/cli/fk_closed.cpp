// fk_closed.cpp - see fk_closed.hpp.
#include "fk_closed.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "fk_kernel.hpp"

namespace kh::cli {

namespace fs = std::filesystem;

namespace {

bool param_number(const json::Value& params, const char* key, double& v)
{
    const json::Value* x = params.find(key);
    if (!x || x->type != json::Value::Type::kNumber)
        return false;
    v = x->number;
    return true;
}

// a 64-bit pattern written as "0x..." (JSON numbers are doubles and cannot hold one)
bool param_bits(const json::Value& obj, const char* key, uint64_t& v)
{
    const json::Value* x = obj.find(key);
    if (!x || x->type != json::Value::Type::kString || x->text.size() < 3 || x->text.compare(0, 2, "0x") != 0)
        return false;
    char* end = nullptr;
    v = std::strtoull(x->text.c_str() + 2, &end, 16);
    return *end == '\0';
}

// The closed form holds for one set of DH parameters: every one of them must be the same (the
// limits may differ, since the CLI applies the robot's own before the kernel runs).
bool same_kinematics(const Robot& a, const Robot& b)
{
    if (a.modified != b.modified || a.length_unit != b.length_unit || a.links.size() != b.links.size() ||
        a.base != b.base || a.tool != b.tool)
        return false;
    for (std::size_t i = 0; i < a.links.size(); i++) {
        const RobotLink &x = a.links[i], &y = b.links[i];
        if (x.prismatic != y.prismatic || x.a != y.a || x.alpha != y.alpha || x.d != y.d || x.theta != y.theta ||
            x.offset != y.offset)
            return false;
    }
    return true;
}

}  // namespace

bool fk_closed_kernel(const kh_fp_fmt& f, const Robot& robot, const std::string& robot_arg, kh_fp_fk5_cfg& cfg,
                      CoreManifest& core, std::string& error)
{
    std::vector<CoreManifest> cores;
    if (!read_cores(KH_GEN_DIR, cores, error))
        return false;
    std::string built;
    for (const CoreManifest& c : cores) {
        const json::Value* fk5 = c.params.find("fk5");
        const json::Value* ftz = c.params.find("ftz");
        double e = 0, m = 0;
        if (c.kind != "fp" || !fk5 || fk5->type != json::Value::Type::kObject || !ftz ||
            ftz->type != json::Value::Type::kBool || ftz->boolean || !param_number(c.params, "e", e) ||
            !param_number(c.params, "m", m))
            continue;
        built += (built.empty() ? "" : ", ") + c.name + " (" + c.param("e") + "," + c.param("m") + ")";
        if (e != f.e || m != f.m)
            continue;
        const json::Value* file = fk5->find("robot_file");
        const json::Value* name = fk5->find("robot");
        cfg = kh_fp_fk5_cfg{f, f, 0, 0, 0};  // w = f: the seed's architecture, the generated RTL's
        if (!file || file->type != json::Value::Type::kString || !name || name->type != json::Value::Type::kString ||
            !param_bits(*fk5, "d1", cfg.d1) || !param_bits(*fk5, "d2", cfg.d2) || !param_bits(*fk5, "l2", cfg.l2)) {
            error = c.dir + "/manifest.json: params.fk5 lacks the robot or its constants";
            return false;
        }
        Robot own;
        try {
            own = load_robot_file(file->text);
        } catch (const RobotError& x) {
            error = std::string("the closed form's robot: ") + x.what();
            return false;
        }
        if (!same_kinematics(robot, own)) {
            error = "--kernel closed is seed 002's closed form of " + name->text + " (" + file->text +
                    "); --robot " + robot_arg + " has other DH parameters (--kernel chain runs any robot)";
            return false;
        }
        core = c;
        return true;
    }
    error = "--kernel closed: this build has no closed form in (" + std::to_string(f.e) + "," +
            std::to_string(f.m) + "); it has " + (built.empty() ? "none" : built);
    return false;
}

}  // namespace kh::cli
