// ik_rtl.cpp - see ik_rtl.hpp.
#include "ik_rtl.hpp"

#ifdef KH_CLI_WITH_RTL
#include <verilated.h>

#include <cstdint>

#include "Vkh_biped_ik16_pipe.h"
#include "Vkh_biped_ik8_pipe.h"
#include "kh_biped_ik16.h"
#include "kh_biped_ik8.h"

namespace kh::cli {

namespace {

// A core that does not answer within this many cycles is broken: report it, never hang. The
// pipelined cores answer after KH_BIPED_*_PIPE_LATENCY cycles.
constexpr uint64_t kTimeoutCycles = 100000;

int64_t sext(uint64_t v, unsigned w) { return (int64_t)(v << (64 - w)) >> (64 - w); }
uint64_t code(int64_t v, unsigned w) { return (uint64_t)v & ((1ull << w) - 1); }

template <class Top>
class Sim : public IkRtl {
public:
    explicit Sim(const kh_biped_cfg& c) : c_(c), ctx_(std::make_unique<VerilatedContext>()), top_(ctx_.get())
    {
        top_.rst = 1;
        top_.s_valid = 0;
        top_.m_ready = 0;
        for (int i = 0; i < 4; i++) tick();
        top_.rst = 0;
        tick();
    }
    ~Sim() override { top_.final(); }

    bool solve(const kh_ik_leg_in in[2], kh_ik_leg_out out[2], std::string& error) override
    {
        const unsigned wi = c_.in_width, wl = c_.len_width, ao = c_.angle_frac + 4u;
        top_.s_xr = code(in[0].x, wi), top_.s_yr = code(in[0].y, wi), top_.s_zr = code(in[0].z, wi);
        top_.s_l1r = code(in[0].l1, wl), top_.s_l2r = code(in[0].l2, wl);
        top_.s_xl = code(in[1].x, wi), top_.s_yl = code(in[1].y, wi), top_.s_zl = code(in[1].z, wi);
        top_.s_l1l = code(in[1].l1, wl), top_.s_l2l = code(in[1].l2, wl);
        top_.s_valid = 1;
        top_.m_ready = 1;
        bool sent = false;
        for (uint64_t n = 0; n < kTimeoutCycles; n++) {
            top_.clk = 0;
            top_.eval();
            const bool in_fire = !sent && top_.s_ready;
            const bool out_fire = sent && top_.m_valid;
            if (out_fire) {
                const uint64_t th[10] = {top_.m_th1, top_.m_th2, top_.m_th3, top_.m_th4, top_.m_th5,
                                         top_.m_th6, top_.m_th7, top_.m_th8, top_.m_th9, top_.m_th10};
                out[0] = {{sext(th[0], ao), sext(th[1], ao)}, {sext(th[4], ao), sext(th[5], ao), sext(th[6], ao)},
                          top_.m_flags_r};
                out[1] = {{sext(th[2], ao), sext(th[3], ao)}, {sext(th[7], ao), sext(th[8], ao), sext(th[9], ao)},
                          top_.m_flags_l};
            }
            tick();
            if (in_fire) {
                sent = true;
                top_.s_valid = 0;
            }
            if (out_fire) return true;
        }
        error = "the RTL core gave no result within " + std::to_string(kTimeoutCycles) + " cycles";
        return false;
    }

private:
    void tick()
    {
        top_.clk = 0;
        top_.eval();
        top_.clk = 1;
        top_.eval();
    }
    const kh_biped_cfg& c_;
    std::unique_ptr<VerilatedContext> ctx_;
    Top top_;
};

}  // namespace

std::unique_ptr<IkRtl> make_ik_rtl(const std::string& config_name, std::string& error)
{
    Verilated::randReset(0);  // registers start at 0; the reset clears every valid bit anyway
    if (config_name == "ik8") return std::make_unique<Sim<Vkh_biped_ik8_pipe>>(KH_BIPED_IK8);
    if (config_name == "ik16") return std::make_unique<Sim<Vkh_biped_ik16_pipe>>(KH_BIPED_IK16);
    error = "no RTL of configuration '" + config_name + "' in this build";
    return nullptr;
}

}  // namespace kh::cli

#else  // built without Verilator (KH_WITH_RTL=OFF)

namespace kh::cli {
std::unique_ptr<IkRtl> make_ik_rtl(const std::string&, std::string& error)
{
    error = "this build has no RTL backend (configured with KH_WITH_RTL=OFF)";
    return nullptr;
}
}  // namespace kh::cli

#endif
