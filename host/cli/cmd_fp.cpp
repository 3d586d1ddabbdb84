// cmd_fp.cpp - `kinhls fp`: one floating-point operation per row on bit patterns
// (docs/contracts.md).
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "batch.hpp"
#include "child.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "csv.hpp"
#include "device.hpp"
#include "fk_kernel.hpp"
#include "kh_fp.h"
#include "kh_fp_trig.h"
#include "kh_kernels.h"
#include "kh_ref_fp.hpp"
#include "manifest.hpp"
#include "options.hpp"
#include "variant.hpp"

namespace kh::cli {

namespace {

const char* const kCommand = "fp";
const char* const kHeader = "result";

void print_help()
{
    std::printf(
        "usage: kinhls fp --op add|sub|mul|sin|cos|atan --fmt E,M [--ftz]\n"
        "                 [--backend model|rtl|ref] [--in FILE]\n"
        "\n"
        "One floating-point operation per row, on bit patterns (docs/fp.md). Reads rows of one\n"
        "(sin, cos, atan) or two (add, sub, mul) hexadecimal operands, e.g. 0x3f800000, from\n"
        "stdin (or --in FILE); writes the result's bit pattern, in hexadecimal, under the header\n"
        "'%s'.\n"
        "\n"
        "The format has E exponent bits (2..11), M fraction bits (4..52) and a sign: E + M + 1\n"
        "bits, IEEE 754 style (subnormals, signed zeros, infinities, NaN; round to nearest,\n"
        "ties to even). Every NaN result is the canonical quiet NaN. fmt 8,23 is binary32,\n"
        "11,52 binary64. sin and cos take |x| < 2^10 (NaN outside); atan takes every value.\n"
        "\n"
        "options:\n"
        "  --op OP        add, sub, mul (correctly rounded); sin, cos, atan (faithful: within\n"
        "                 one unit in the last place)\n"
        "  --fmt E,M      the format\n"
        "  --ftz          flush subnormal operands and results to zero\n"
        "  --backend B    model (default): the HLS C model; rtl: the generated pipelined unit\n"
        "                 behind its AXI wrapper in Verilator (generated and built on first\n"
        "                 use into build/.../cache, bit for bit the model); both run through\n"
        "                 libkinhls (docs/driver.md); ref: MPFR set to the format, correctly\n"
        "                 rounded for every operation\n"
        "  --in FILE      read FILE instead of stdin\n"
        "  --help         this text\n"
        "\n"
        "exit status: 0 ok; 2 bad options, or a malformed line (an operand that is not\n"
        "hexadecimal or does not fit the format: reported on stderr with its line number, no\n"
        "row for it).\n",
        kHeader);
}

// in the order of kh_model_fp_ctx's op (kh_models.h): 0 add .. 5 atan
enum class Op { kAdd, kSub, kMul, kSin, kCos, kAtan };
static_assert(static_cast<unsigned>(Op::kAtan) == 5, "Op follows kh_model_fp_ctx's numbering");

struct FpRun {
    Op op = Op::kAdd;
    unsigned operands = 2;
    kh_fp_fmt fmt{8, 23, 0};
    Backend backend = Backend::kModel;
    std::unique_ptr<fpref::Mpfr> ref;
    kh_model_fp_ctx unit{};       // model and rtl: the unit through libkinhls
    std::unique_ptr<Device> dev;
};

// The generated (E,M) units in the cache, generated on first use (python3 -m rtl_gen fp): their
// manifest in *units and the cache directory in *dir. false with a message.
bool fp_units(const kh_fp_fmt& f, CoreManifest* units, std::string* dir, std::string& error)
{
    namespace fs = std::filesystem;
    // the format spec, as rtl_gen reads it; its name is its file's (rtl_gen requires that)
    const std::string name = "e" + std::to_string(f.e) + "m" + std::to_string(f.m) + (f.ftz ? "ftz" : "");
    const std::string spec = "{\"name\": \"" + name + "\", \"e\": " + std::to_string(f.e) + ", \"m\": " +
                             std::to_string(f.m) + ", \"ftz\": " + (f.ftz ? "true" : "false") + "}\n";
    char key[17];
    std::snprintf(key, sizeof key, "%016llx", static_cast<unsigned long long>(fnv1a(spec, fnv1a(KH_GEN_FINGERPRINT))));
    const fs::path d = fs::path(KH_CACHE_DIR) / "fp" / key, gen = d / "gen";
    *dir = d.string();
    std::error_code ec;
    const DirLock lock(d.string());  // another kinhls generating the same units: wait for it
    if (fs::exists(gen / "index.json"))
        return read_single_core(gen.string(), *units, error);
    fs::create_directories(d, ec);
    if (ec) {
        error = "cannot create the RTL cache " + d.string() + ": " + ec.message();
        return false;
    }
    std::ofstream(d / (name + ".json")) << spec;
    std::fprintf(stderr, "kinhls: fp: generating the (%u,%u) units with rtl_gen (once; cached in %s)\n", unsigned(f.e),
                 unsigned(f.m), d.c_str());
    return run_rtl_gen("fp " + shell_quote((d / (name + ".json")).string()) + " --out " + shell_quote(gen.string()),
                       (d / "rtl_gen.log").string(), error) &&
           read_single_core(gen.string(), *units, error);
}

bool configure(const Options& opts, FpRun& run, std::string& error)
{
    if (!parse_backend(opts, run.backend, error)) return false;
    if (!opts.has("op")) {
        error = "--op add|sub|mul|sin|cos|atan is required";
        return false;
    }
    const std::string op = opts.value("op");
    static const struct {
        const char* name;
        Op op;
        unsigned n;
    } ops[] = {{"add", Op::kAdd, 2}, {"sub", Op::kSub, 2}, {"mul", Op::kMul, 2},
               {"sin", Op::kSin, 1}, {"cos", Op::kCos, 1}, {"atan", Op::kAtan, 1}};
    bool found = false;
    for (const auto& o : ops)
        if (op == o.name) run.op = o.op, run.operands = o.n, found = true;
    if (!found) {
        error = "--op " + quote_token(op) + ": expected add, sub, mul, sin, cos or atan";
        return false;
    }
    if (!opts.has("fmt")) {
        error = "--fmt E,M is required (8,23 is binary32)";
        return false;
    }
    const std::string fmt = opts.value("fmt");
    unsigned e = 0, m = 0;
    if (!parse_em(fmt, e, m)) {
        error = "--fmt " + quote_token(fmt) + ": expected E,M, two integers such as 8,23";
        return false;
    }
    run.fmt = kh_fp_fmt{static_cast<uint8_t>(e), static_cast<uint8_t>(m), static_cast<uint8_t>(opts.has("ftz"))};
    if (e > 255 || m > 255 || !kh_fp_fmt_ok(run.fmt)) {
        error = "--fmt " + fmt + ": E must be within 2..11 and M within 4..52";
        return false;
    }
    if (run.backend == Backend::kRef) {
        run.ref = std::make_unique<fpref::Mpfr>(run.fmt);
        return true;
    }
    run.unit = kh_model_fp_ctx{run.fmt, static_cast<unsigned>(run.op)};  // Op is in the units' order
    kh_core core;
    kh_core_fp(&core, &run.unit);
    if (run.backend == Backend::kModel)
        return (run.dev = Device::model(core, error)) != nullptr;
    CoreManifest units;
    std::string dir;
    char what[64];
    std::snprintf(what, sizeof what, "the (%u,%u) %s unit", unsigned(run.fmt.e), unsigned(run.fmt.m), op.c_str());
    std::unique_ptr<SimBus> bus;
    const CoreVariant* unit = nullptr;
    if (!fp_units(run.fmt, &units, &dir, error) || !(unit = units.variant(op))) {
        error = "--backend rtl: " + (error.empty() ? units.dir + ": no " + op + " unit" : error);
        return false;
    }
    if (!(bus = child_bus(units.dir, unit->module, dir, what, &core.id, error)) ||
        !(run.dev = Device::on_bus(core, std::move(bus), batch_timeout_us(*unit), error))) {
        error = "--backend rtl: " + error;
        return false;
    }
    return true;
}

// A hexadecimal bit pattern (0x prefix optional) that fits the format.
bool parse_bits(const std::string& s, const kh_fp_fmt& f, uint64_t& v, std::string& why)
{
    std::size_t i = (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) ? 2 : 0;
    if (i == s.size() || s.size() - i > 16) {
        why = "is not a hexadecimal bit pattern of at most 64 bits";
        return false;
    }
    v = 0;
    for (; i < s.size(); i++) {
        const char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])));
        if (!std::isxdigit(static_cast<unsigned char>(ch))) {
            why = "is not a hexadecimal bit pattern";
            return false;
        }
        v = (v << 4) | static_cast<uint64_t>(ch <= '9' ? ch - '0' : ch - 'a' + 10);
    }
    if (v & ~kh_fp_mask(f)) {
        why = "does not fit the " + std::to_string(f.e + f.m + 1) + "-bit format";
        return false;
    }
    return true;
}

RowResult fp_row(FpRun& run, const std::vector<std::string>& fields)
{
    if (fields.size() != run.operands)
        return RowResult::malformed("expected " + std::to_string(run.operands) + " operand" +
                                    (run.operands > 1 ? "s" : "") + ", got " + std::to_string(fields.size()));
    uint64_t a[2] = {0, 0};
    for (std::size_t i = 0; i < fields.size(); i++) {
        std::string why;
        if (!parse_bits(fields[i], run.fmt, a[i], why))
            return RowResult::malformed("operand " + std::to_string(i + 1) + " " + quote_token(fields[i]) + " " + why);
    }
    const kh_fp_fmt& f = run.fmt;
    uint64_t r = 0;
    if (run.backend == Backend::kRef) {
        fpref::Mpfr& m = *run.ref;
        switch (run.op) {
        case Op::kAdd: r = m.op(fpref::Mpfr::ADD, a[0], a[1]); break;
        case Op::kSub: r = m.op(fpref::Mpfr::SUB, a[0], a[1]); break;
        case Op::kMul: r = m.op(fpref::Mpfr::MUL, a[0], a[1]); break;
        case Op::kSin: r = m.fn(mpfr_sin, a[0], MPFR_RNDN); break;
        case Op::kCos: r = m.fn(mpfr_cos, a[0], MPFR_RNDN); break;
        case Op::kAtan: r = m.fn(mpfr_atan, a[0], MPFR_RNDN); break;
        }
        // the units' domain, so that both backends say the same for the same row
        if ((run.op == Op::kSin || run.op == Op::kCos) && !(std::fabs(m.value(a[0])) < 1024.0)) r = kh_fp_nan(f);
    } else {
        const uint64_t ab[1][2] = {{a[0], a[1]}};
        const int e = kh_fp_op_fx(run.dev->get(), &run.unit, ab, 1, &r, run.dev->timeout_us());
        if (e)
            return RowResult::internal("error", internal_failure(run.backend, "RTL unit", run.dev->explain(e)));
    }
    char buf[24];
    std::snprintf(buf, sizeof buf, "0x%0*llx", static_cast<int>((f.e + f.m + 4) / 4), static_cast<unsigned long long>(r));
    return RowResult::ok(buf);
}

}  // namespace

int cmd_fp(const std::vector<std::string>& args)
{
    FpRun run;
    return run_command(
        kCommand, args, {{"op", true}, {"fmt", true}, {"ftz", false}}, print_help,
        [&run](const Options& opts, std::string& error) { return configure(opts, run, error); }, kHeader,
        [&run](const std::vector<std::string>& fields) { return fp_row(run, fields); });
}

}  // namespace kh::cli
