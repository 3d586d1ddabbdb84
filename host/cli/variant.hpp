// variant.hpp - `--ii N`: which variant of a generated core a command runs, chosen by the II its
// manifest states (docs/manifest.md), never by a variant's name; and how long the driver waits for
// a batch on it, from the same manifest's latency and II.
#pragma once

#include <cstdint>
#include <string>

#include "manifest.hpp"
#include "options.hpp"

namespace kh::cli {

// The largest --ii taken: a batch's timeout (batch_timeout_us) must fit the driver's 32-bit count
// of microseconds with KH_CHUNK items of that II in it.
constexpr unsigned kMaxIi = 1000000;

// --ii N: a decimal integer 1..kMaxIi in *ii, or 0 when the option is absent. false with a message.
bool parse_ii(const Options& opts, unsigned& ii, std::string& error);

// The variant of core m a command runs: def (the command's own, today's pipelined core) when ii
// is 0 or def's II; else the one variant of def's item layout whose II is ii. The layout is what
// makes it the same kernel: a variant of another layout (an fp core's operators beside its
// closed form) computes something else. "" with a message when m has no such variant, naming the
// IIs it has, or when several share ii.
std::string pick_variant(const CoreManifest& m, const std::string& def, unsigned ii, std::string& error);

// A variant of a generated core to run: the core's manifest, the variant's name in it, and the
// cache directory that its bus wrapper and Verilator build go into (child_bus, device.hpp).
struct CoreChoice {
    CoreManifest core;
    std::string variant;
    std::string cache_dir;
    const CoreVariant& chosen() const { return *core.variant(variant); }
};

// The cache directory for the bus wrapper and Verilator build of a core built with kinhls
// (build/gen, not generated on use): keyed by its manifest and the generator, so that a core
// built again is verilated again.
std::string built_core_cache(const CoreManifest& core);

// "1, 2, 5, 36": the IIs of m's variants of def's layout, ascending, for messages.
std::string ii_list(const CoreManifest& m, const std::string& def);

// Simulated time (the simulated device's 100 MHz clock) the driver waits for a batch on v before
// it reports a timeout. A batch holds at most KH_CHUNK items (kh_kernels.h), which the core has
// done within latency + KH_CHUNK * ii cycles of their arrival: 100 times that, and never less
// than 10^6 cycles, which cover the register traffic around the items (a few cycles per word).
uint32_t batch_timeout_us(const CoreVariant& v);

}  // namespace kh::cli
