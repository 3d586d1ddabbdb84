// ik_rtl.hpp - the RTL backend of `kinhls ik`: the bus wrapper of a compiled configuration's
// pipelined biped core (Verilator, built with kinhls), simulated in this process behind the
// driver's bus (host/driver/sim/kh_sim_axi.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "device.hpp"

namespace kh::cli {

// The simulated device of a compiled configuration (ik8, ik16), its ID in *id; nullptr (with a
// message) when this build has no RTL for it.
std::unique_ptr<SimBus> make_ik_bus(const std::string& config_name, uint32_t* id, std::string& error);

}  // namespace kh::cli
