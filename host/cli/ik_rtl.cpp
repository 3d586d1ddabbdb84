// ik_rtl.cpp - see ik_rtl.hpp.
#include "ik_rtl.hpp"

#ifdef KH_CLI_WITH_RTL
#include <verilated.h>

#include "Vkh_axi_biped_ik16_pipe.h"
#include "Vkh_axi_biped_ik8_pipe.h"
#include "kh_axi_biped_ik16_pipe.h"
#include "kh_axi_biped_ik8_pipe.h"
#include "kh_sim_axi.hpp"

namespace kh::cli {

namespace {

template <class V> class InProcess : public SimBus {
public:
    kh_bus bus() override { return dev_.bus(); }

private:
    kh::sim::AxiDevice<V> dev_;  // no stalls: the wrapper's own tests (tests/cosim/test_axi.cpp) inject them
};

}  // namespace

std::unique_ptr<SimBus> make_ik_bus(const std::string& config_name, uint32_t* id, std::string& error)
{
    Verilated::randReset(0);  // registers start at 0; the reset clears every valid bit anyway
    if (config_name == "ik8") {
        *id = KH_AXI_BIPED_IK8_PIPE_ID_VALUE;
        return std::make_unique<InProcess<Vkh_axi_biped_ik8_pipe>>();
    }
    if (config_name == "ik16") {
        *id = KH_AXI_BIPED_IK16_PIPE_ID_VALUE;
        return std::make_unique<InProcess<Vkh_axi_biped_ik16_pipe>>();
    }
    error = "no RTL of configuration '" + config_name + "' in this build";
    return nullptr;
}

}  // namespace kh::cli

#else  // built without Verilator (KH_WITH_RTL=OFF)

namespace kh::cli {
std::unique_ptr<SimBus> make_ik_bus(const std::string&, uint32_t*, std::string& error)
{
    error = "this build has no RTL backend (configured with KH_WITH_RTL=OFF)";
    return nullptr;
}
}  // namespace kh::cli

#endif
