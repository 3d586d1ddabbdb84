// cosim.h - drives a Verilated valid/ready core with random input gaps and output stalls and
// compares every result bit-exact with the C model. Reused by every streaming core.
//
// A core plugs in through an adapter:
//   struct Adapter {
//     using Top = V...;                       // the Verilated module
//     struct In { ... };  struct Out { ... bool operator==; };
//     static void drive(Top&, const In&);     // put In on the s_* ports
//     static Out read(const Top&);            // read the m_* ports
//     static Out model(const In&);            // the C model's answer
//     static std::string show(const In&), show(const Out&);
//   };
#pragma once

#include <gtest/gtest.h>
#include <verilated.h>
#if VM_TRACE
#include <verilated_vcd_c.h>
#endif

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace kh::cosim {

struct Options {
    uint64_t seed = 1;
    double gap_prob = 0.0;    // probability that the source holds s_valid low in a cycle
    double stall_prob = 0.0;  // probability that the sink holds m_ready low in a cycle
    // when > 0 the sink also holds m_ready low for stall_burst cycles out of every 2 * stall_burst
    // (longer than a core's output buffer, this drives its credits to zero)
    uint64_t stall_burst = 0;
    // no output for this many cycles with m_ready high while results are due: a hang
    uint64_t max_idle_cycles = 10000;
    std::string trace_file;   // VCD when not empty
};

struct Result {
    uint64_t sent = 0, received = 0, mismatches = 0, cycles = 0;
    uint64_t first_latency = 0;  // cycles from the first input handshake to its output handshake
    uint64_t source_blocked = 0;  // cycles in which s_valid was high and s_ready low
    // cycles after an unaccepted m_valid in which m_valid fell or the output changed (AXI-Stream
    // requires both to hold until the handshake)
    uint64_t hold_violations = 0;
    bool hung = false;
    std::string first_mismatch;
    double seconds = 0;
};

// Global trace request (set from the command line by cosim_main.h).
inline std::string& trace_request()
{
    static std::string f;
    return f;
}

// Whether the model was verilated with tracing (CMake option KH_TRACE, off by default: the
// trace code is a fifth of a model's C++ and only --trace uses it).
constexpr bool trace_built = VM_TRACE != 0;
constexpr const char* trace_hint = "this cosimulation was built without tracing; configure with "
                                   "-DKH_TRACE=ON (cmake -S . -B build/release -DKH_TRACE=ON) and rebuild";

template <class A>
class Harness {
public:
    using Top = typename A::Top;

    Harness() : ctx_(std::make_unique<VerilatedContext>()), top_(std::make_unique<Top>(ctx_.get()))
    {
    }

    ~Harness()
    {
#if VM_TRACE
        if (vcd_) vcd_->close();
#endif
        top_->final();
    }

    Top& top() { return *top_; }

    // A trace requested of a model built without tracing is refused before a cycle runs (by
    // cosim_main.h for --trace); a test that asks for one here fails with the same hint.
    void open_trace(const std::string& file)
    {
        if (file.empty()) return;
#if VM_TRACE
        if (vcd_) return;
        ctx_->traceEverOn(true);
        vcd_ = std::make_unique<VerilatedVcdC>();
        top_->trace(vcd_.get(), 99);
        vcd_->open(file.c_str());
#else
        ADD_FAILURE() << "cannot write " << file << ": " << trace_hint;
#endif
    }

    void reset()
    {
        top_->rst = 1;
        top_->s_valid = 0;
        top_->m_ready = 0;
        for (int i = 0; i < 4; i++) tick();
        top_->rst = 0;
        tick();
    }

    // One clock: inputs must be set before; evaluates the falling edge, then the rising edge.
    void tick()
    {
        top_->clk = 0;
        top_->eval();
        dump();
        top_->clk = 1;
        top_->eval();
        dump();
        cycles_++;
    }

    uint64_t cycles() const { return cycles_; }

    // Streams all inputs through the core under the given handshake randomness.
    Result run(const std::vector<typename A::In>& ins, const Options& opt)
    {
        Result r;
        std::mt19937_64 rng(opt.seed);
        std::bernoulli_distribution gap(opt.gap_prob), stall(opt.stall_prob);
        std::deque<std::pair<typename A::Out, size_t>> expected;
        std::vector<uint64_t> sent_at(ins.size(), 0);
        open_trace(opt.trace_file.empty() ? trace_request() : opt.trace_file);
        const auto t0 = std::chrono::steady_clock::now();
        const uint64_t c0 = cycles_;
        size_t next = 0;
        uint64_t idle = 0;
        bool src_valid = false;
        bool held = false;  // m_valid was high and m_ready low in the previous cycle
        typename A::Out held_out{};
        while (r.received < ins.size()) {
            // source: once valid is raised it stays up with stable data until accepted (AXIS rule)
            if (!src_valid && next < ins.size() && !gap(rng)) {
                A::drive(*top_, ins[next]);
                src_valid = true;
            }
            top_->s_valid = src_valid;
            const uint64_t k = cycles_ - c0;
            const bool burst = opt.stall_burst && (k / opt.stall_burst) % 2 == 1;
            top_->m_ready = !stall(rng) && !burst;
            top_->clk = 0;
            top_->eval();
            const bool in_fire = src_valid && top_->s_ready;
            const bool out_fire = top_->m_valid && top_->m_ready;
            if (src_valid && !top_->s_ready) r.source_blocked++;
            typename A::Out got{};
            if (top_->m_valid) got = A::read(*top_);
            if (held && (!top_->m_valid || !(got == held_out))) r.hold_violations++;
            held = top_->m_valid && !top_->m_ready;
            if (held) held_out = got;
            const bool sink_ready = top_->m_ready;
            tick();
            if (in_fire) {
                expected.emplace_back(A::model(ins[next]), next);
                sent_at[next] = cycles_;
                next++;
                r.sent++;
                src_valid = false;
            }
            if (out_fire) {
                idle = 0;
                if (expected.empty()) {
                    r.mismatches++;
                    if (r.first_mismatch.empty()) r.first_mismatch = "output without input";
                    break;
                }
                auto [want, idx] = expected.front();
                expected.pop_front();
                if (idx == 0) r.first_latency = cycles_ - sent_at[0];
                if (!(got == want)) {
                    if (r.mismatches == 0)
                        r.first_mismatch = "vector " + std::to_string(idx) + " in " +
                                           A::show(ins[idx]) + ": rtl " + A::show(got) +
                                           ", model " + A::show(want);
                    r.mismatches++;
                }
                r.received++;
            } else if (!expected.empty() && sink_ready && ++idle > opt.max_idle_cycles) {
                r.hung = true;
                break;
            }
        }
        top_->s_valid = 0;
        r.cycles = cycles_ - c0;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }

private:
    void dump()
    {
#if VM_TRACE
        if (vcd_) vcd_->dump(time_);
#endif
        time_++;
    }

    std::unique_ptr<VerilatedContext> ctx_;
    std::unique_ptr<Top> top_;
#if VM_TRACE
    std::unique_ptr<VerilatedVcdC> vcd_;
#endif
    uint64_t cycles_ = 0;
    uint64_t time_ = 0;
};

inline void print_rate(const char* what, const Result& r)
{
    std::printf("[cosim] %s: %llu vectors, %llu cycles, %llu mismatches, %.0f vectors/s\n", what,
                (unsigned long long)r.received, (unsigned long long)r.cycles,
                (unsigned long long)r.mismatches, r.seconds > 0 ? r.received / r.seconds : 0.0);
}

// Streams ins through a freshly reset core under o and asserts what every cosimulation test
// asserts: no hang, every result delivered, every result equal to the C model's.
template <class A>
Result expect_bit_exact(const std::vector<typename A::In>& ins, const Options& o, const char* what = nullptr)
{
    Harness<A> h;
    h.reset();
    Result r = h.run(ins, o);
    if (what) print_rate(what, r);
    EXPECT_FALSE(r.hung);
    EXPECT_EQ(r.received, ins.size());
    EXPECT_EQ(r.mismatches, 0u) << r.first_mismatch;
    EXPECT_EQ(r.hold_violations, 0u) << "m_valid or the output changed before the handshake";
    return r;
}

// Streams ins while the sink stalls in bursts of `burst` cycles, longer than the core's output
// buffer, and asserts what expect_bit_exact asserts and that the core held the source off: no
// result may be lost or dropped when the buffer is full.
template <class A>
Result expect_bit_exact_through_long_stalls(const std::vector<typename A::In>& ins, uint64_t burst,
                                            const char* what)
{
    Options o;
    o.seed = 3;
    o.gap_prob = 0.1;
    o.stall_burst = burst;
    Result r = expect_bit_exact<A>(ins, o, what);
    EXPECT_GT(r.source_blocked, burst) << "the stalls never filled the core: this run proves nothing";
    return r;
}

}  // namespace kh::cosim
