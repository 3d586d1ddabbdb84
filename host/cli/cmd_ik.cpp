// cmd_ik.cpp - `kinhls ik`: biped leg inverse kinematics, batch (docs/contracts.md; formulas in
// docs/seeds.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "batch.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "csv.hpp"
#include "ik_config.hpp"
#include "ik_leg.hpp"
#include "ik_rtl.hpp"
#include "kh_kernels.h"
#include "manifest.hpp"
#include "options.hpp"
#include "variant.hpp"

namespace kh::cli {

namespace {

const char* const kCommand = "ik";

const char* const kHeader =
    "theta1,theta2,theta3,theta4,theta5,theta6,theta7,theta8,theta9,theta10,status_r,status_l";

void print_help()
{
    std::printf(
        "usage: kinhls ik [--l1 L1 --l2 L2] [--config NAME|FILE] [--units rad|1e-7]\n"
        "                 [--ii N] [--backend model|rtl|ref] [--in FILE]\n"
        "\n"
        "Biped leg inverse kinematics (docs/biped.md): the ten leg angles from the foot\n"
        "positions. Reads CSV rows from stdin (or --in FILE), numbers separated by commas and/or\n"
        "spaces; blank lines and lines starting with '#' are skipped. Each row is either\n"
        "  xR,yR,zR,xL,yL,zL                      (leg lengths from --l1 and --l2), or\n"
        "  xR,yR,zR,lR1,lR2,xL,yL,zL,lL1,lL2      (foot and leg lengths per leg)\n"
        "in the robot's length unit. Writes one row per input row:\n"
        "  %s\n"
        "Right leg: theta1, theta2 (front view), theta5..7 (side view); left leg: theta3, theta4,\n"
        "theta8..10. Status per leg: ok, unreachable (side angles nan), singular (y = z = 0: front\n"
        "angles nan; l1 or l2 = 0: side angles nan), out_of_range (all five nan).\n"
        "\n"
        "Inputs are rounded to the core's input format (value * 2^in_frac, to nearest, ties to\n"
        "even); a value whose rounded code does not fit (x, y, z signed in_width bits; l1, l2\n"
        "unsigned len_width bits) makes its leg out_of_range: never wrapped, never clamped.\n"
        "\n"
        "options:\n"
        "  --l1 L1, --l2 L2   thigh and calf lengths for 6-number rows (give both)\n"
        "  --config NAME|FILE compiled configuration: ik8 (default; 8-bit, integer inputs) or\n"
        "                     ik16 (16-bit, 4 fraction bits); or a spec such as\n"
        "                     specs/biped/ik16.json naming one of them\n"
        "  --units rad|1e-7   angles in radians (default) or integers in units of 1e-7 rad\n"
        "  --ii N             the configuration's generated variant at initiation interval N\n"
        "                     (a new input every N cycles; its IIs are listed if N is not one):\n"
        "                     default the pipeline, II 1, compiled into this tool; another is\n"
        "                     verilated on first use into the build tree's cache/. The model is\n"
        "                     bit-exact with every variant: with --backend model or ref the\n"
        "                     rows are the same at every N, which is checked as for rtl\n"
        "  --backend B        model (default): the bit-accurate C model; rtl: the generated\n"
        "                     pipelined core behind its AXI wrapper in Verilator (compiled\n"
        "                     into this tool); both run through libkinhls (docs/driver.md); ref: the\n"
        "                     long-double reference on the unrounded inputs (same out_of_range\n"
        "                     rule)\n"
        "  --in FILE          read FILE instead of stdin\n"
        "  --help             this text\n"
        "\n"
        "exit status: 0 ok; 2 bad options or files, or a malformed line (reported on stderr with\n"
        "its line number, no row for it); 1 an internal failure of a core (status 'error').\n",
        kHeader);
}

struct IkRun {
    IkConfig config;
    Backend backend = Backend::kModel;
    bool seed_units = false;  // --units 1e-7
    bool have_lengths = false;
    double l1 = 0, l2 = 0;  // --l1, --l2
    std::unique_ptr<Device> dev;  // model and rtl: the kernel through libkinhls
};

bool parse_length(const Options& opts, const char* name, double& v, std::string& error)
{
    const std::string& s = opts.value(name);
    if (!parse_real(s, v)) {
        error = std::string("--") + name + " " + quote_token(s) + " is not a finite decimal number";
        return false;
    }
    return true;
}

// Options to settings; everything that can be refused is refused here, before any input is read.
bool configure(const Options& opts, IkRun& run, std::string& error)
{
    if (!parse_backend(opts, run.backend, error))
        return false;
    const std::string units = opts.value_or("units", "rad");
    if (units != "rad" && units != "1e-7") {
        error = "--units " + quote_token(units) + ": expected rad or 1e-7";
        return false;
    }
    run.seed_units = units == "1e-7";
    if (opts.has("l1") != opts.has("l2")) {
        error = "--l1 and --l2 go together: give both, or give the lengths in 10-number rows";
        return false;
    }
    run.have_lengths = opts.has("l1");
    if (run.have_lengths &&
        (!parse_length(opts, "l1", run.l1, error) || !parse_length(opts, "l2", run.l2, error)))
        return false;
    run.config = ik_configs().front();
    if (opts.has("config") && !resolve_ik_config(opts.value("config"), run.config, error))
        return false;
    unsigned ii = 0;
    if (!parse_ii(opts, ii, error))
        return false;
    // the configuration's core as rtl_gen built it: its variants and their IIs, checked on every
    // backend so that an II is refused or taken alike
    CoreChoice c;
    if (ii || run.backend == Backend::kRtl) {
        std::vector<CoreManifest> cores;
        if (!read_cores(KH_GEN_DIR, cores, error))
            return false;
        for (const CoreManifest& m : cores)
            if (m.kind == "biped" && m.name == run.config.name)
                c.core = m;
        if (c.core.name.empty()) {
            error = std::string(KH_GEN_DIR) + "/cores.json: no biped core " + run.config.name;
            return false;
        }
        c.variant = pick_variant(c.core, "pipe", ii, error);
        if (c.variant.empty()) {
            error = "--ii " + std::to_string(ii) + ": the biped core " + run.config.name + " has " + error;
            return false;
        }
    }
    if (run.backend == Backend::kRef)
        return true;
    kh_core core;
    kh_core_biped(&core, run.config.cfg);
    if (run.backend == Backend::kModel)
        return (run.dev = Device::model(core, error)) != nullptr;
    const CoreVariant& v = c.chosen();
    // the pipeline is compiled in; another variant is verilated on first use, as fk's cores are
    auto bus = c.variant == "pipe"
                   ? make_ik_bus(run.config.name, &core.id, error)
                   : child_bus(c.core.dir, v.module, built_core_cache(c.core),
                               "the biped core " + c.core.name + ", variant " + c.variant + " (II " +
                                   std::to_string(v.ii) + ")",
                               &core.id, error);
    return bus && (run.dev = Device::on_bus(core, std::move(bus), batch_timeout_us(v), error)) != nullptr;
}

// Both legs through the kernel (the C model or the simulated core, both through the driver). A
// leg whose inputs do not fit the format is never sent: it is out_of_range, and the core gets
// zeros in its place.
bool kernel_legs(IkRun& run, const LegInput legs[2], LegResult r[2], std::string& error)
{
    const kh_biped_cfg& c = *run.config.cfg;
    kh_ik_leg_in codes[2] = {};
    bool fits[2];
    for (int k = 0; k < 2; k++) {
        fits[k] = quantize_leg(c, legs[k], codes[k]);
        if (!fits[k])
            codes[k] = kh_ik_leg_in{};
    }
    kh_ik_leg_out out[1][2];
    const int e = kh_biped_fx(run.dev->get(), &c, &codes, 1, out, run.dev->timeout_us());
    if (e) {
        error = run.dev->explain(e);
        return false;
    }
    for (int k = 0; k < 2; k++)
        r[k] = fits[k] ? from_kernel(c, out[0][k]) : out_of_range_leg();
    return true;
}

void append(std::string& row, const std::string& field)
{
    if (!row.empty())
        row += ',';
    row += field;
}

std::string angle_text(const IkRun& run, const LegResult& leg, int i)
{
    if (!leg.defined[i])
        return "nan";
    return run.seed_units ? format_int(leg.seed_unit[i]) : format_real(leg.rad[i]);
}

// the row of a failed call: no angle, both legs 'error'
std::string error_row()
{
    std::string row;
    for (int i = 0; i < 10; i++) row += "nan,";
    return row + "error,error";
}

RowResult ik_row(IkRun& run, const std::vector<std::string>& fields)
{
    const std::size_t n = fields.size();
    if (n != 6 && n != 10)
        return RowResult::malformed("expected 6 or 10 numbers, got " + std::to_string(n));
    if (n == 6 && !run.have_lengths)
        return RowResult::malformed("6 numbers need --l1 and --l2 (or give 10 numbers per row)");
    double v[10];
    for (std::size_t i = 0; i < n; i++)
        if (!parse_real(fields[i], v[i]))
            return RowResult::malformed("field " + std::to_string(i + 1) + " " +
                                        quote_token(fields[i]) + " is not a finite decimal number");
    LegInput legs[2];
    if (n == 6) {
        legs[0] = {v[0], v[1], v[2], run.l1, run.l2};
        legs[1] = {v[3], v[4], v[5], run.l1, run.l2};
    } else {
        legs[0] = {v[0], v[1], v[2], v[3], v[4]};
        legs[1] = {v[5], v[6], v[7], v[8], v[9]};
    }
    LegResult r[2];
    if (run.backend == Backend::kRef) {
        for (int k = 0; k < 2; k++) r[k] = ref_leg(*run.config.cfg, legs[k]);
    } else {
        std::string error;
        if (!kernel_legs(run, legs, r, error))
            return RowResult::internal(error_row(), internal_failure(run.backend, "RTL core", error));
    }
    // columns: theta1, theta2 (right front), theta3, theta4 (left front), theta5..7 (right side),
    // theta8..10 (left side)
    std::string row;
    for (int k = 0; k < 2; k++)
        for (int i = 0; i < 2; i++)
            append(row, angle_text(run, r[k], i));
    for (int k = 0; k < 2; k++)
        for (int i = 2; i < 5; i++)
            append(row, angle_text(run, r[k], i));
    append(row, status_word(r[0].status));
    append(row, status_word(r[1].status));
    // a leg's 'error' is a core's internal failure: exit 1, as the help says, not a good row
    for (int k = 0; k < 2; k++)
        if (r[k].status == LegStatus::kError)
            return RowResult::internal(row, std::string(k == 0 ? "right" : "left") + " leg: internal failure of the core");
    return RowResult::ok(row);
}

}  // namespace

int cmd_ik(const std::vector<std::string>& args)
{
    IkRun run;
    return run_command(
        kCommand, args, {{"l1", true}, {"l2", true}, {"config", true}, {"units", true}, {"ii", true}}, print_help,
        [&run](const Options& opts, std::string& error) { return configure(opts, run, error); }, kHeader,
        [&run](const std::vector<std::string>& fields) { return ik_row(run, fields); });
}

}  // namespace kh::cli
