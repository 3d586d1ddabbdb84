// cmd_fk.cpp - `kinhls fk`: forward kinematics of a robot file, batch (SPEC 3.2, 3.3).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "batch.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "csv.hpp"
#include "fk_fp_kernel.hpp"
#include "fk_kernel.hpp"
#include "fk_rtl.hpp"
#include "fpdh_rtl.hpp"
#include "kh_dh_fk.h"
#include "kh_fp_dh.h"
#include "kh_ref_dh.hpp"
#include "kh_robot.hpp"
#include "options.hpp"

namespace kh::cli {

namespace {

const char* const kCommand = "fk";
const char* const kHeader = "px,py,pz,r11,r12,r13,r21,r22,r23,r31,r32,r33,status";

void print_help()
{
    std::printf(
        "usage: kinhls fk --robot FILE|NAME [--arith cordic|fp32|fp64|fp:E,M] [--config FILE]\n"
        "                 [--backend model|rtl|ref] [--in FILE]\n"
        "\n"
        "Forward kinematics (SPEC 1.2, 3.3): the pose of the robot's last frame (tool included)\n"
        "in its base frame. Reads CSV rows of joint values q1,...,qn from stdin (or --in FILE):\n"
        "radians for revolute joints, the robot's length unit for prismatic ones, whatever the\n"
        "file's angle_unit. Writes one row per input row:\n"
        "  %s\n"
        "(position in the robot's length unit, R row-major). A joint value outside its limits\n"
        "gives status out_of_range and nan everywhere else.\n"
        "\n"
        "Joint values are rounded to the kernel's input format: for cordic, q * 2^frac to\n"
        "nearest, ties to even (the fraction bits follow from the robot's limits, see\n"
        "docs/dh_fk.md); for a floating-point format, to nearest even in that format\n"
        "(docs/fp.md), and the pose is printed as the exact value of the format's result.\n"
        "\n"
        "options:\n"
        "  --robot FILE|NAME  a robot file (docs/robot_files.md) or a built-in robot:\n"
        "                     panda, puma560, sanchez5, ur5\n"
        "  --arith A          cordic (default): the CORDIC fixed-point kernel; fp32, fp64 or\n"
        "                     fp:E,M (2 <= E <= 11, 4 <= M <= 52): the floating-point DH chain\n"
        "                     in that format, its program and RTL generated on first use\n"
        "                     by rtl_gen into build/cache/\n"
        "  --config FILE      cordic's arithmetic spec: specs/dh/d32.json (default: 32-bit) or\n"
        "                     specs/dh/d12.json (seed 001's 12-bit inputs, 16-bit outputs); a\n"
        "                     robot or spec that was not built in is generated on first use by\n"
        "                     rtl_gen into build/cache/ (a message on stderr says so)\n"
        "  --backend B        model (default): the bit-accurate C model; rtl: the generated\n"
        "                     pipelined core in Verilator, built on first use into the cache\n"
        "                     (a message on stderr; a few minutes for a 6-joint robot); ref:\n"
        "                     the Eigen double chain on the unrounded joint values\n"
        "  --in FILE          read FILE instead of stdin\n"
        "  --help             this text\n"
        "\n"
        "exit status: 0 ok; 2 bad options, robot files or specs, or a malformed line (reported\n"
        "on stderr with its line number, no row for it); 1 an internal failure of the kernel.\n",
        kHeader);
}

struct FkRun {
    Robot robot;
    Backend backend = Backend::kModel;
    kh_dh_cfg cfg{};
    std::unique_ptr<FkRtl> rtl;  // --backend rtl
    bool fp = false;             // --arith fp32|fp64|fp:E,M
    FpDhConfig fpcfg;
    std::unique_ptr<FpDhRtl> fprtl;  // --arith fp... --backend rtl
};

bool is_builtin_name(const std::string& s)
{
    if (s.empty() || std::filesystem::exists(s))
        return false;
    for (char ch : s)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
            return false;
    return true;
}

bool configure(const Options& opts, FkRun& run, std::string& error)
{
    if (!parse_backend(opts, run.backend, error))
        return false;
    const std::string arith = opts.value_or("arith", "cordic");
    kh_fp_fmt fmt{};
    run.fp = parse_fp_arith(arith, fmt, error);
    if (!error.empty())
        return false;
    if (arith != "cordic" && !run.fp) {
        error = "--arith " + quote_token(arith) + ": expected cordic, fp32, fp64 or fp:E,M";
        return false;
    }
    if (run.fp && opts.has("config")) {
        error = "--config is the CORDIC kernel's spec; a floating-point --arith names its format itself";
        return false;
    }

    if (!opts.has("robot")) {
        error = "--robot FILE|NAME is required";
        return false;
    }
    FkKernelRequest req;
    req.robot = opts.value("robot");
    try {
        run.robot = load_robot(req.robot);
    } catch (const RobotError& e) {
        error = e.what();
        return false;
    }
    req.builtin = is_builtin_name(req.robot);
    req.robot_file = req.builtin ? std::string(KH_SOURCE_DIR) + "/specs/robots/" + req.robot + ".yaml"
                                 : req.robot;
    req.spec_file = opts.value_or("config", "");
    if (run.fp) {
        if (run.backend == Backend::kRef)
            return true;
        std::string gen_dir;
        if (!fk_fp_kernel(req.robot_file, fmt, run.fpcfg, error, &gen_dir))
            return false;
        if (run.backend == Backend::kRtl && !(run.fprtl = make_fpdh_rtl(gen_dir, run.fpcfg.cfg.n_joints, error)))
            return false;
        if (run.fpcfg.cfg.n_joints != run.robot.links.size()) {
            error = "the generated program has " + std::to_string(run.fpcfg.cfg.n_joints) + " joints, the robot " +
                    std::to_string(run.robot.links.size());
            return false;
        }
        return true;
    }
    // the rtl backend takes its kernel from the cache, where the generated Verilog is
    std::string gen_dir;
    const bool rtl = run.backend == Backend::kRtl;
    if (run.backend != Backend::kRef && !fk_kernel(req, run.cfg, error, rtl ? &gen_dir : nullptr))
        return false;
    if (rtl && !(run.rtl = make_fk_rtl(req, run.cfg, gen_dir, error)))
        return false;
    if (run.backend != Backend::kRef && run.cfg.n_joints != run.robot.links.size()) {
        error = "the generated kernel has " + std::to_string(run.cfg.n_joints) + " joints, the robot " +
                std::to_string(run.robot.links.size());
        return false;
    }
    return true;
}

std::string nan_row(const char* status)
{
    std::string row;
    for (int i = 0; i < 12; i++) row += "nan,";
    return row + status;
}

RowResult fk_row(FkRun& run, const std::vector<std::string>& fields)
{
    const std::size_t n = run.robot.links.size();
    if (fields.size() != n)
        return RowResult::malformed("expected " + std::to_string(n) + " joint values, got " +
                                    std::to_string(fields.size()));
    double q[KH_DH_MAX_JOINTS] = {0};
    for (std::size_t i = 0; i < n; i++)
        if (!parse_real(fields[i], q[i]))
            return RowResult::malformed("field " + std::to_string(i + 1) + " " + quote_token(fields[i]) +
                                        " is not a finite decimal number");
    if (!within_limits(run.robot, q))
        return RowResult::ok(nan_row("out_of_range"));
    double p[3], r[9];
    if (run.fp && run.backend != Backend::kRef) {
        const kh_fp_dh_cfg& c = run.fpcfg.cfg;
        uint64_t qf[KH_FP_DH_MAX_JOINTS] = {0}, y[12];
        for (std::size_t j = 0; j < n; j++) qf[j] = kh_fp_from_double(c.f, q[j]);
        unsigned dom = 0;
        if (run.backend == Backend::kRtl) {
            std::string error;
            if (!run.fprtl->pose(qf, c.n_joints, y, dom, error))
                return RowResult::internal(nan_row("error"), "internal failure of the RTL core: " + error);
        } else {
            dom = kh_fp_dh(&c, qf, y, y + 3) & KH_FP_DH_DOMAIN;
        }
        // an angle within the limits but beyond the sin/cos units' domain (|q| >= 2^10)
        if (dom)
            return RowResult::ok(nan_row("out_of_range"));
        for (int k = 0; k < 12; k++) (k < 3 ? p[k] : r[k - 3]) = kh_fp_to_double(c.f, y[k]);
    } else if (run.backend == Backend::kRef) {
        const Eigen::Isometry3d T = ref_fk(run.robot, q);
        for (int k = 0; k < 3; k++) {
            p[k] = T.translation()(k);
            for (int i = 0; i < 3; i++) r[3 * k + i] = T.linear()(k, i);
        }
    } else {
        const kh_dh_cfg& c = run.cfg;
        int64_t qi[KH_DH_MAX_JOINTS] = {0}, pi[3], ri[9];
        for (std::size_t j = 0; j < n; j++)
            qi[j] = static_cast<int64_t>(std::nearbyint(std::ldexp(q[j], c.prismatic[j] ? c.len_frac : c.angle_frac)));
        uint32_t oor = 0;
        unsigned st;
        if (run.backend == Backend::kRtl) {
            FkRtlPose o;
            std::string error;
            if (!run.rtl->pose(qi, c.n_joints, o, error))
                return RowResult::internal(nan_row("error"), "internal failure of the RTL core: " + error);
            for (int k = 0; k < 3; k++) pi[k] = o.v[k];
            for (int k = 0; k < 9; k++) ri[k] = o.v[3 + k];
            st = o.oor ? KH_DH_OUT_OF_RANGE : KH_DH_OK;
        } else {
            st = kh_dh_fk(&c, qi, pi, ri, &oor);
        }
        if (st & KH_DH_OUT_OF_RANGE)  // inside the limits, so never expected; said plainly if so
            return RowResult::internal(nan_row("error"), "the kernel rejected joint values within the limits");
        for (int k = 0; k < 3; k++) p[k] = std::ldexp(static_cast<double>(pi[k]), -c.pos_out_frac);
        for (int k = 0; k < 9; k++) r[k] = std::ldexp(static_cast<double>(ri[k]), -c.axis_out_frac);
        if (st & KH_DH_EINTERNAL)
            return RowResult::internal(nan_row("error"), "internal failure of the C model (KH_DH_EINTERNAL); "
                                                         "this is a bug, please report the row");
    }
    std::string row;
    for (int k = 0; k < 3; k++) row += format_real(p[k]) + ",";
    for (int k = 0; k < 9; k++) row += format_real(r[k]) + ",";
    return RowResult::ok(row + "ok");
}

}  // namespace

int cmd_fk(const std::vector<std::string>& args)
{
    FkRun run;
    return run_command(
        kCommand, args, {{"robot", true}, {"arith", true}, {"config", true}}, print_help,
        [&run](const Options& opts, std::string& error) { return configure(opts, run, error); }, kHeader,
        [&run](const std::vector<std::string>& fields) { return fk_row(run, fields); });
}

}  // namespace kh::cli
