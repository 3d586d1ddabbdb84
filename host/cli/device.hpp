// device.hpp - the `model` and `rtl` backends of kinhls as libkinhls devices (host/driver/kinhls.h):
// the C model behind kh_open_model, or a simulated bus wrapper behind kh_open_bus, so that the
// rows go through the driver's code path, the one it runs on hardware.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "kinhls.h"

namespace kh::cli {

// A bus to a simulated device: the Verilated wrapper in this process (the biped cores built
// with kinhls) or in a child process (the cores generated on first use).
class SimBus {
public:
    virtual ~SimBus() = default;
    virtual kh_bus bus() = 0;
    // what went wrong when an access failed (the child exited, ...), or empty
    virtual std::string failure() const { return {}; }
};

class Device {
public:
    // core: the layout (kh_kernels.h kh_core_*) with its model; for a bus, core.id is the wrapper's
    static std::unique_ptr<Device> model(const kh_core& core, std::string& error);
    // timeout_us: how long a batch may take on this device (batch_timeout_us of its variant)
    static std::unique_ptr<Device> on_bus(const kh_core& core, std::unique_ptr<SimBus> sim, uint32_t timeout_us,
                                          std::string& error);
    kh_dev* get() { return &dev_; }
    // what the batch calls pass as their timeout: the bus's, or 0 for the model (which never waits)
    uint32_t timeout_us() const { return timeout_us_; }
    // code (a kh_* error) and what the bus said, for a row's message
    std::string explain(int code) const;

private:
    Device() = default;
    kh_core core_{};
    kh_dev dev_{};
    uint32_t timeout_us_ = 0;
    std::unique_ptr<SimBus> sim_;
};

// The bus wrapper of a generated core (python3 -m rtl_gen axi CORE_DIR --out DIR/axi) verilated
// into DIR/rtl on first use around host/cli/rtl_bus_server.cpp, started as a child process.
// core_dir: the core's directory (its manifest); core: the variant's module, as the manifest
// names it; what names it in the progress message. *id receives the wrapper's ID register value.
// nullptr with a message.
std::unique_ptr<SimBus> child_bus(const std::string& core_dir, const std::string& core, const std::string& dir,
                                  const std::string& what, uint32_t* id, std::string& error);

}  // namespace kh::cli
