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
    // when > 0, run() returns once this many inputs were accepted, results still in flight
    uint64_t stop_after_sent = 0;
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

    // Every register and every X the model was verilated to randomize (--x-initial unique,
    // --x-assign unique) drawn from this seed: a core must not depend on values before reset.
    explicit Harness(int x_seed) : ctx_(std::make_unique<VerilatedContext>())
    {
        ctx_->randReset(2);
        ctx_->randSeed(x_seed);
        top_ = std::make_unique<Top>(ctx_.get());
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
            if (opt.stop_after_sent && r.sent >= opt.stop_after_sent) break;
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

// n items offered back to back to a core of interval ii and latency lat take (n - 1) ii + lat + 1
// cycles, plus the wait before the first is taken: none, or up to take_wait cycles (the
// manifest's take_wait: a core whose phase counters run free takes an item in phase 0).
inline void expect_stream_cycles(const Result& r, uint64_t n, uint64_t ii, uint64_t lat, uint64_t take_wait)
{
    const uint64_t least = (n - 1) * ii + lat + 1;
    EXPECT_GE(r.cycles, least) << "n items in (n - 1) II + latency + 1 cycles at the fastest";
    EXPECT_LE(r.cycles, least + take_wait) << "and the first item taken at most take_wait cycles late";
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

// expect_bit_exact on the same inputs (corners, typically) with no gaps or stalls, then half and
// nine tenths of the cycles gaps and stalls: a corner must not depend on the handshake's timing.
template <class A>
void expect_bit_exact_at_every_handshake_rate(const std::vector<typename A::In>& ins, uint64_t seed)
{
    for (double p : {0.0, 0.5, 0.9}) {
        Options o;
        o.seed = seed;
        o.gap_prob = p;
        o.stall_prob = p;
        expect_bit_exact<A>(ins, o);
    }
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

// Protocol stress, for each of four seeds (each its own gap and stall rates, handshake sequence
// and initial register values): stream the inputs and stop after some of them were taken, with
// results in flight; reset; with the sink ready and no input, no result may appear for `quiet`
// cycles (one would be a stale result of the abandoned stream); then stream the inputs twice,
// back to back, bit-exact. The inputs are first cut to those whose results are pairwise
// distinct, so that the in-order comparison proves each result came exactly once and in its
// place: a lost, repeated or swapped result meets a different expected value.
template <class A>
void expect_every_result_once_in_order_through_resets(const std::vector<typename A::In>& all, uint64_t quiet)
{
    std::vector<typename A::In> ins;
    std::vector<typename A::Out> outs;
    for (const auto& in : all) {
        const typename A::Out o = A::model(in);
        bool seen = false;
        for (const auto& p : outs) seen = seen || p == o;
        if (!seen) {
            ins.push_back(in);
            outs.push_back(o);
        }
    }
    ASSERT_GE(ins.size(), 100u) << "too few distinct results for an order check";
    std::vector<typename A::In> twice(ins);
    twice.insert(twice.end(), ins.begin(), ins.end());
    for (int seed = 1; seed <= 4; seed++) {
        Harness<A> h(seed);
        h.reset();
        Options o;
        o.seed = 100 + (uint64_t)seed;
        o.gap_prob = 0.1 * seed;
        o.stall_prob = 0.5 - 0.1 * seed;
        o.stop_after_sent = (uint64_t)seed * ins.size() / 5;
        h.run(ins, o);
        h.reset();
        auto& t = h.top();
        t.s_valid = 0;
        t.m_ready = 1;
        uint64_t stale = 0;
        for (uint64_t c = 0; c < quiet; c++) {
            t.clk = 0;
            t.eval();
            stale += t.m_valid ? 1 : 0;
            h.tick();
        }
        EXPECT_EQ(stale, 0u) << "seed " << seed << ": a result came out after the reset";
        o.stop_after_sent = 0;
        const Result r = h.run(twice, o);
        EXPECT_FALSE(r.hung) << "seed " << seed;
        EXPECT_EQ(r.received, twice.size()) << "seed " << seed;
        EXPECT_EQ(r.mismatches, 0u) << "seed " << seed << ": " << r.first_mismatch;
        EXPECT_EQ(r.hold_violations, 0u) << "seed " << seed;
    }
    std::printf("[cosim] protocol stress: %zu distinct results, 4 seeds, reset mid-stream, then twice back to back\n",
                ins.size());
}

}  // namespace kh::cosim
