// cmd_fk.cpp - `kinhls fk`: forward kinematics of a robot file, batch (docs/contracts.md).
#include <algorithm>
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
#include "device.hpp"
#include "fk_closed.hpp"
#include "fk_fp_kernel.hpp"
#include "fk_kernel.hpp"
#include "kh_dh_fk.h"
#include "kh_fp_dh.h"
#include "kh_kernels.h"
#include "kh_ref_dh.hpp"
#include "kh_robot.hpp"
#include "manifest.hpp"
#include "options.hpp"
#include "variant.hpp"

namespace kh::cli {

namespace {

const char* const kCommand = "fk";
const char* const kHeader = "px,py,pz,r11,r12,r13,r21,r22,r23,r31,r32,r33,status";

void print_help()
{
    std::printf(
        "usage: kinhls fk --robot FILE|NAME [--arith cordic|fp32|fp64|fp:E,M] [--config FILE]\n"
        "                 [--kernel chain|closed] [--ii N] [--backend model|rtl|ref] [--in FILE]\n"
        "\n"
        "Forward kinematics (docs/dh_fk.md): the pose of the robot's last frame (tool included)\n"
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
        "(docs/fp.md), and the pose is the format's result, printed with 15 significant digits.\n"
        "\n"
        "options:\n"
        "  --robot FILE|NAME  a robot file (docs/robot_files.md) or a built-in robot:\n"
        "                     panda, puma560, sanchez5, ur5\n"
        "  --arith A          cordic (default): the CORDIC fixed-point kernel; fp32, fp64 or\n"
        "                     fp:E,M (2 <= E <= 11, 4 <= M <= 52): the floating-point DH chain\n"
        "                     in that format, its program and RTL generated on first use\n"
        "                     by rtl_gen into the build tree's cache/\n"
        "  --config FILE      cordic's arithmetic spec: specs/dh/d32.json (default: 32-bit) or\n"
        "                     specs/dh/d12.json (seed 001's 12-bit inputs, 16-bit outputs); a\n"
        "                     robot or spec that was not built in is generated on first use by\n"
        "                     rtl_gen into the build tree's cache/ (a message on stderr says so)\n"
        "  --kernel K         with a floating-point --arith: chain (default), the DH chain of\n"
        "                     any robot; closed, seed 002's closed form, only for its robot\n"
        "                     sanchez5 and in the formats whose spec (specs/fp/) has it\n"
        "  --ii N             the kernel's generated variant at initiation interval N (a new\n"
        "                     input every N cycles); default the pipeline, II 1. The chain is\n"
        "                     generated at any N on first use; another kernel's IIs are listed\n"
        "                     if N is not one of them. The model is bit-exact with every\n"
        "                     variant: with --backend model or ref the rows are the same at\n"
        "                     every N, which is checked as for rtl\n"
        "  --backend B        model (default): the bit-accurate C model; rtl: the generated\n"
        "                     pipelined core behind its AXI wrapper in Verilator, built on\n"
        "                     first use into the cache (a message on stderr; a few minutes for\n"
        "                     a 6-joint robot); both run through libkinhls (docs/driver.md); ref:\n"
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
    bool fp = false;      // --arith fp32|fp64|fp:E,M
    bool closed = false;  // --kernel closed
    FpDhConfig fpcfg;
    kh_fp_fk5_cfg fk5{};
    std::unique_ptr<Device> dev;  // model and rtl: the kernel through libkinhls
};

// The model, or the chosen variant's bus wrapper in Verilator: core is the kernel's layout, what
// names the core in the progress message.
bool open_device(FkRun& run, kh_core core, const CoreChoice& c, const std::string& what, std::string& error)
{
    if (run.backend == Backend::kModel)
        return (run.dev = Device::model(core, error)) != nullptr;
    const CoreVariant& v = c.chosen();
    auto bus = child_bus(c.core.dir, v.module, c.cache_dir,
                         what + ", variant " + c.variant + " (II " + std::to_string(v.ii) + ")", &core.id, error);
    return bus && (run.dev = Device::on_bus(core, std::move(bus), batch_timeout_us(v), error)) != nullptr;
}

// --ii on a core that cannot be generated at another II: its variant, or the IIs it has.
bool choose(CoreChoice& c, const std::string& def, unsigned ii, const std::string& what, std::string& error)
{
    c.variant = pick_variant(c.core, def, ii, error);
    if (c.variant.empty())
        error = "--ii " + std::to_string(ii) + ": " + what + " has " + error;
    return !c.variant.empty();
}

// --kernel closed: seed 002's closed form (fk_closed.hpp), its variants in the format's core
bool configure_closed(const Options& opts, FkRun& run, const kh_fp_fmt& fmt, unsigned ii, std::string& error)
{
    CoreChoice c;
    if (!fk_closed_kernel(fmt, run.robot, opts.value("robot"), run.fk5, c.core, error))
        return false;
    const std::string what = "the closed form in " + c.core.name;
    if (!choose(c, "fk5_pipe", ii, what, error))
        return false;
    if (run.backend == Backend::kRef)
        return true;
    c.cache_dir = built_core_cache(c.core);
    kh_core core;
    kh_core_fk5(&core, &run.fk5);
    return open_device(run, core, c, what, error);
}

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
    const std::string kernel = opts.value_or("kernel", "chain");
    if (kernel != "chain" && kernel != "closed") {
        error = "--kernel " + quote_token(kernel) + ": expected chain or closed";
        return false;
    }
    run.closed = kernel == "closed";
    if (run.closed && !run.fp) {
        error = "--kernel closed is seed 002's floating-point closed form: give --arith fp32, fp64 or fp:E,M";
        return false;
    }
    unsigned ii = 0;
    if (!parse_ii(opts, ii, error))
        return false;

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
    if (run.closed)
        return configure_closed(opts, run, fmt, ii, error);
    if (run.fp) {
        // ref computes in double; an --ii given to it is still checked, as for the other backends
        if (run.backend == Backend::kRef && !ii)
            return true;
        CoreChoice c;
        if (!fk_fp_kernel(req.robot_file, fmt, run.fpcfg, error, &c, ii))
            return false;
        if (run.backend == Backend::kRef)
            return true;
        kh_core core;
        kh_core_fpdh(&core, &run.fpcfg.cfg);
        if (!open_device(run, core, c, "the floating-point DH core " + c.core.name, error))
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
    // ref computes in double and needs no kernel, but a --config or --ii given to it is still
    // checked against the robot (by the generator, as for the other backends): a bad spec or II
    // exits 2 on every backend
    if (run.backend == Backend::kRef && !opts.has("config") && !ii)
        return true;
    if (!fk_kernel(req, run.cfg, error, rtl || ii ? &gen_dir : nullptr))
        return false;
    CoreChoice c;
    if (!gen_dir.empty()) {
        // the cache's <key>/gen/<core>: its bus wrapper and Verilator build go into <key>
        c.cache_dir = std::filesystem::path(gen_dir).parent_path().parent_path().string();
        if (!read_manifest(gen_dir, c.core, error) ||
            !choose(c, "pipe", ii, "the DH core " + c.core.name, error))
            return false;
    }
    if (run.backend == Backend::kRef)
        return true;
    kh_core core;
    kh_core_dh(&core, &run.cfg);
    if (!open_device(run, core, c, "the RTL core of " + req.robot_file, error))
        return false;
    if (run.cfg.n_joints != run.robot.links.size()) {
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
    if (run.backend == Backend::kRef) {
        const Eigen::Isometry3d T = ref_fk(run.robot, q);
        for (int k = 0; k < 3; k++) {
            p[k] = T.translation()(k);
            for (int i = 0; i < 3; i++) r[3 * k + i] = T.linear()(k, i);
        }
    } else {
        // q is within the limits, which lie inside the input words: every code fits
        kh_pose pose;
        const uint32_t t = run.dev->timeout_us();
        double q5[1][5];
        std::copy(q, q + 5, q5[0]);  // the closed form's five joints (n = 5: its robot's)
        const int e = run.closed ? kh_fk5_double(run.dev->get(), &run.fk5, q5, 1, &pose, t)
                      : run.fp   ? kh_fpdh_double(run.dev->get(), &run.fpcfg.cfg, &q, 1, &pose, t)
                                 : kh_dh_double(run.dev->get(), &run.cfg, &q, 1, &pose, t);
        if (e)
            return RowResult::internal(nan_row("error"), internal_failure(run.backend, "RTL core", run.dev->explain(e)));
        // an angle within the limits but beyond the sin/cos units' domain (|q| >= 2^10)
        if (pose.status == KH_POSE_DOMAIN)
            return RowResult::ok(nan_row("out_of_range"));
        if (pose.status != KH_POSE_OK)  // inside the limits, so never expected; said plainly if so
            return RowResult::internal(nan_row("error"), "the kernel rejected joint values within the limits");
        for (int k = 0; k < 3; k++) p[k] = pose.p[k];
        for (int k = 0; k < 9; k++) r[k] = pose.r[k];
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
        kCommand, args, {{"robot", true}, {"arith", true}, {"config", true}, {"kernel", true}, {"ii", true}},
        print_help,
        [&run](const Options& opts, std::string& error) { return configure(opts, run, error); }, kHeader,
        [&run](const std::vector<std::string>& fields) { return fk_row(run, fields); });
}

}  // namespace kh::cli
