// test_axi.cpp - one core's bus wrapper kh_axi_<x> (rtl_gen/verilog_axi.py), driven through its
// AXI4-Lite registers and AXI4-Stream ports with random stalls on every channel, returns what the
// bare core returns for the same items (kh_flat_<x>: the same core with its ports packed in the
// item layout; each core is checked against the C model in its own cosimulation), in order, one
// result per item, TLAST on each batch's last; and its registers do what kh_axi_regs.md says.
// Built per core with KH_VAXI / KH_VAXI_H, KH_VFLAT / KH_VFLAT_H, KH_AXI_H (the generated header),
// KH_SYM_PREFIX (its macro prefix), KH_ITEMS (the stream batch) and KH_TEST_NAME.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <random>
#include <vector>

#include KH_AXI_H
#include KH_VAXI_H
#include KH_VFLAT_H
#include "cosim_main.h"

#define KH_CAT2(a, b) a##b
#define KH_CAT(a, b) KH_CAT2(a, b)
#define KH_SYM(x) KH_CAT(KH_SYM_PREFIX, x)

namespace {

const unsigned IW = KH_SYM(IN_WORDS), OW = KH_SYM(OUT_WORDS);
using Words = std::vector<uint32_t>;

// Verilator's port types: up to 32 bits IData, up to 64 QData, wider VlWide (32-bit words)
void put(uint32_t& p, const Words& w) { p = w[0]; }
void put(uint64_t& p, const Words& w) { p = (uint64_t)w[0] | (uint64_t)w[1] << 32; }
template <std::size_t N> void put(VlWide<N>& p, const Words& w)
{
    for (std::size_t i = 0; i < N; i++) p[i] = w[i];
}
Words get(uint32_t p) { return {p}; }
Words get(uint64_t p) { return {(uint32_t)p, (uint32_t)(p >> 32)}; }
template <std::size_t N> Words get(const VlWide<N>& p)
{
    Words w(N);
    for (std::size_t i = 0; i < N; i++) w[i] = p[i];
    return w;
}

std::vector<Words> random_items(std::mt19937& rng, unsigned n)
{
    std::vector<Words> v(n, Words(IW));
    for (auto& it : v)
        for (auto& w : it) w = rng();
    return v;
}

// the bare core, no stalls: the reference results
std::vector<Words> flat_results(const std::vector<Words>& items)
{
    KH_VFLAT t;
    t.clk = 0;
    t.rst = 1;
    t.s_valid = 0;
    t.m_ready = 1;
    for (int i = 0; i < 4; i++) {
        t.clk = 1, t.eval(), t.clk = 0, t.eval();
    }
    t.rst = 0;
    std::vector<Words> out;
    std::size_t next = 0;
    for (uint64_t cyc = 0; out.size() < items.size(); cyc++) {
        if (cyc > 1000000u + 1000u * items.size()) break;
        t.s_valid = next < items.size();
        if (t.s_valid) put(t.s_data, items[next]);
        t.eval();
        const bool in_hs = t.s_valid && t.s_ready, out_hs = t.m_valid && t.m_ready;
        if (out_hs) out.push_back(get(t.m_data));
        t.clk = 1, t.eval(), t.clk = 0, t.eval();
        if (in_hs) next++;
    }
    return out;
}

// The wrapper and a bench around it: an AXI4-Lite master and the two streams, all advancing in
// cycle(); every handshake is sampled before the clock edge that completes it.
struct Bench {
    KH_VAXI t;
    std::mt19937 rng{0x5eed};
    double p_gap = 0, p_stall = 0, p_bus = 0;  // probabilities of a cycle without valid / ready
    std::deque<std::pair<Words, bool>> src;    // stream items still to send, with TLAST
    std::vector<Words> sunk;                   // stream results received
    std::vector<bool> sunk_last;
    uint64_t cycles = 0, seen_in_stalls = 0, seen_out_stalls = 0;
    bool src_on = false;

    bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng) < p; }

    Bench()
    {
        t.aclk = 0;
        t.aresetn = 0;
        t.s_axi_awvalid = t.s_axi_wvalid = t.s_axi_arvalid = 0;
        t.s_axi_bready = t.s_axi_rready = 0;
        t.s_axi_wstrb = 0xf;
        t.s_axis_tvalid = 0;
        t.m_axis_tready = 0;
        for (int i = 0; i < 4; i++) step();
        t.aresetn = 1;
    }
    void step() { t.aclk = 1, t.eval(), t.aclk = 0, t.eval(), cycles++; }
    // one cycle of both streams, then the edge
    void cycle()
    {
        if (!src_on && !src.empty() && !coin(p_gap)) {  // once valid, held until taken
            src_on = true;
            put(t.s_axis_tdata, src.front().first);
            t.s_axis_tlast = src.front().second;
        }
        t.s_axis_tvalid = src_on;
        t.m_axis_tready = !coin(p_stall);
        t.eval();
        const bool in_hs = t.s_axis_tvalid && t.s_axis_tready;
        if (t.s_axis_tvalid && !t.s_axis_tready) seen_in_stalls++;
        if (t.m_axis_tvalid && !t.m_axis_tready) seen_out_stalls++;
        if (t.m_axis_tvalid && t.m_axis_tready) {
            sunk.push_back(get(t.m_axis_tdata));
            sunk_last.push_back(t.m_axis_tlast);
        }
        step();
        if (in_hs) {
            src.pop_front();
            src_on = false;
        }
    }
    void wait_bus()
    {
        while (coin(p_bus)) cycle();
    }
    void write(uint32_t addr, uint32_t data)
    {
        wait_bus();
        t.s_axi_awaddr = addr;
        t.s_axi_wdata = data;
        t.s_axi_awvalid = t.s_axi_wvalid = 1;
        for (;;) {
            t.eval();
            const bool taken = t.s_axi_awready && t.s_axi_wready;
            cycle();
            if (taken) break;
        }
        t.s_axi_awvalid = t.s_axi_wvalid = 0;
        for (;;) {
            t.s_axi_bready = !coin(p_bus);
            t.eval();
            const bool done = t.s_axi_bvalid && t.s_axi_bready;
            cycle();
            if (done) break;
        }
        t.s_axi_bready = 0;
    }
    uint32_t read(uint32_t addr)
    {
        wait_bus();
        t.s_axi_araddr = addr;
        t.s_axi_arvalid = 1;
        for (;;) {
            t.eval();
            const bool taken = t.s_axi_arready;
            cycle();
            if (taken) break;
        }
        t.s_axi_arvalid = 0;
        uint32_t v = 0;
        for (;;) {
            t.s_axi_rready = !coin(p_bus);
            t.eval();
            const bool done = t.s_axi_rvalid && t.s_axi_rready;
            v = t.s_axi_rdata;
            cycle();
            if (done) break;
        }
        t.s_axi_rready = 0;
        return v;
    }
    // ap_done within limit cycles (reading CTRL clears it); false on timeout
    bool wait_done(uint64_t limit)
    {
        const uint64_t end = cycles + limit;
        while (cycles < end)
            if (read(KH_AXI_CTRL) & KH_AXI_CTRL_AP_DONE) return true;
        return false;
    }
    void send(const std::vector<Words>& items, std::size_t last_at)
    {
        for (std::size_t i = 0; i < items.size(); i++) src.push_back({items[i], i + 1 == last_at});
    }
};

uint64_t limit(std::size_t n) { return 200000u + (uint64_t)n * (KH_SYM(LATENCY) + 50u) * 4u; }

TEST(KH_TEST_NAME, IdentityAndItemSizeAsTheHeaderSays)
{
    Bench b;
    EXPECT_EQ(b.read(KH_AXI_ID), KH_SYM(ID_VALUE));
    const uint32_t info = b.read(KH_AXI_INFO);
    EXPECT_EQ(info & 0xff, IW);
    EXPECT_EQ((info >> 8) & 0xff, OW);
    EXPECT_EQ(info >> 16, KH_SYM(LATENCY) > 0xffffu ? 0xffffu : KH_SYM(LATENCY));
    EXPECT_EQ(b.read(KH_AXI_CTRL), KH_AXI_CTRL_AP_IDLE);
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE);
}

TEST(KH_TEST_NAME, StreamBatchWithStallsOnEveryChannelEqualsTheBareCore)
{
    Bench b;
    const auto items = random_items(b.rng, KH_ITEMS);
    const auto ref = flat_results(items);
    ASSERT_EQ(ref.size(), items.size());
    b.p_gap = b.p_stall = b.p_bus = 0.3;
    b.write(KH_AXI_BATCH, (uint32_t)items.size());
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    const uint64_t in0 = b.seen_in_stalls, out0 = b.seen_out_stalls, c0 = b.cycles;
    b.send(items, items.size());
    ASSERT_TRUE(b.wait_done(limit(items.size())));
    for (int i = 0; i < 50; i++) b.cycle();  // nothing more may come
    ASSERT_EQ(b.sunk.size(), items.size());
    std::size_t bad = 0;
    for (std::size_t i = 0; i < ref.size(); i++) bad += b.sunk[i] != ref[i];
    EXPECT_EQ(bad, 0u) << "results differing from the bare core's";
    for (std::size_t i = 0; i < b.sunk_last.size(); i++) EXPECT_EQ(b.sunk_last[i], i + 1 == items.size()) << i;
    EXPECT_EQ(b.read(KH_AXI_RESULTS), items.size());
    EXPECT_EQ(b.read(KH_AXI_IN_STALLS), b.seen_in_stalls - in0);
    EXPECT_EQ(b.read(KH_AXI_OUT_STALLS), b.seen_out_stalls - out0);
    EXPECT_GT(b.seen_out_stalls - out0, 0u);  // 30% of ready cycles dropped: some result waited
    const uint32_t cyc = b.read(KH_AXI_CYCLES);
    EXPECT_GE(cyc, items.size());
    EXPECT_LE(cyc, b.cycles - c0);
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE);  // no error
    EXPECT_EQ(b.read(KH_AXI_CTRL), KH_AXI_CTRL_AP_IDLE);       // ap_done was cleared by its read
    std::printf("[axi] stream batch of %zu items: %zu results equal the bare core's, %llu cycles, "
                "%u input and %u output stall cycles\n",
                items.size(), ref.size() - bad, (unsigned long long)cyc, b.read(KH_AXI_IN_STALLS),
                b.read(KH_AXI_OUT_STALLS));
}

TEST(KH_TEST_NAME, RegisterOnlyBatchEqualsTheBareCore)
{
    Bench b;
    const unsigned n = 200;
    const auto items = random_items(b.rng, n);
    const auto ref = flat_results(items);
    b.p_bus = 0.3;
    b.write(KH_AXI_MODE, KH_AXI_MODE_MM_IN | KH_AXI_MODE_MM_OUT);
    b.write(KH_AXI_BATCH, n);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    std::vector<Words> got;
    std::size_t sent = 0;
    const uint64_t end = b.cycles + limit(n) * 10;
    while (got.size() < n && b.cycles < end) {
        const uint32_t st = b.read(KH_AXI_STATUS);
        if (sent < n && (st & KH_AXI_STATUS_TX_SPACE)) {
            for (unsigned w = 0; w < IW; w++) b.write(KH_AXI_TXDATA, items[sent][w]);
            sent++;
        }
        if (st & KH_AXI_STATUS_RX_AVAIL) {
            Words r(OW);
            for (unsigned w = 0; w < OW; w++) r[w] = b.read(KH_AXI_RXDATA);
            got.push_back(r);
        }
    }
    ASSERT_EQ(got.size(), n);
    EXPECT_TRUE(b.wait_done(1000));
    EXPECT_TRUE(got == ref) << "results differing from the bare core's";
    EXPECT_TRUE(b.sunk.empty()) << "the output stream must stay silent with MODE.mm_out";
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE);
    EXPECT_EQ(b.read(KH_AXI_RESULTS), n);
}

TEST(KH_TEST_NAME, EmptyBatchEndsAtOnceWithoutResults)
{
    Bench b;
    b.write(KH_AXI_BATCH, 0);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    EXPECT_TRUE(b.wait_done(100));
    EXPECT_EQ(b.read(KH_AXI_RESULTS), 0u);
    EXPECT_TRUE(b.sunk.empty());
}

TEST(KH_TEST_NAME, BackToBackBatchesWithAutoRestartKeepOrderAndTlast)
{
    Bench b;
    const unsigned n = 40;
    const auto items = random_items(b.rng, 2 * n);
    const auto ref = flat_results(items);
    b.p_gap = b.p_stall = 0.3;
    b.write(KH_AXI_BATCH, n);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START | KH_AXI_CTRL_AUTO_RESTART);
    for (unsigned i = 0; i < 2 * n; i++) b.src.push_back({items[i], i + 1 == n || i + 1 == 2 * n});
    ASSERT_TRUE(b.wait_done(limit(n)));
    b.write(KH_AXI_CTRL, 0);  // no restart after the second batch
    const uint64_t end = b.cycles + limit(n);
    while (b.sunk.size() < 2 * n && b.cycles < end) b.cycle();
    for (int i = 0; i < 200; i++) b.cycle();
    ASSERT_EQ(b.sunk.size(), 2 * n);
    EXPECT_TRUE(b.sunk == ref);
    for (unsigned i = 0; i < 2 * n; i++) EXPECT_EQ(b.sunk_last[i], i + 1 == n || i + 1 == 2 * n) << i;
    EXPECT_EQ(b.read(KH_AXI_CTRL) & (KH_AXI_CTRL_AP_IDLE | KH_AXI_CTRL_AP_START), KH_AXI_CTRL_AP_IDLE);
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE);
}

TEST(KH_TEST_NAME, ProtocolErrorsAreFlaggedAndLoseNothing)
{
    Bench b;
    const auto items = random_items(b.rng, 4);
    const auto ref = flat_results(items);
    // an early TLAST: flagged, and all 3 items still computed
    b.write(KH_AXI_BATCH, 3);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    b.src.push_back({items[0], true});
    b.src.push_back({items[1], false});
    b.src.push_back({items[2], false});  // TLAST missing here too
    // ap_start again while it runs: ignored and flagged, the batch keeps its length
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    ASSERT_TRUE(b.wait_done(limit(3)));
    ASSERT_EQ(b.sunk.size(), 3u);
    for (unsigned i = 0; i < 3; i++) EXPECT_TRUE(b.sunk[i] == ref[i]) << i;
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE | KH_AXI_STATUS_TLAST_ERR | KH_AXI_STATUS_START_BUSY);
    b.write(KH_AXI_STATUS, KH_AXI_STATUS_TLAST_ERR | KH_AXI_STATUS_START_BUSY);  // write 1 to clear
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_SPACE);
    // TXDATA without space: the extra word is dropped and flagged, the buffered item is intact
    b.write(KH_AXI_MODE, KH_AXI_MODE_MM_IN | KH_AXI_MODE_MM_OUT);
    for (unsigned w = 0; w < IW; w++) b.write(KH_AXI_TXDATA, items[3][w]);
    EXPECT_EQ(b.read(KH_AXI_STATUS), 0u);  // full, nothing to read
    b.write(KH_AXI_TXDATA, 0xdeadbeefu);
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_OVERFLOW);
    // RXDATA when empty: 0, flagged
    EXPECT_EQ(b.read(KH_AXI_RXDATA), 0u);
    EXPECT_EQ(b.read(KH_AXI_STATUS), KH_AXI_STATUS_TX_OVERFLOW | KH_AXI_STATUS_RX_UNDERFLOW);
    b.write(KH_AXI_BATCH, 1);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    ASSERT_TRUE(b.wait_done(limit(1)));
    Words r(OW);
    for (unsigned w = 0; w < OW; w++) r[w] = b.read(KH_AXI_RXDATA);
    EXPECT_TRUE(r == ref[3]);
}

TEST(KH_TEST_NAME, InterruptFollowsDoneAndEnablesAndIsrClearsIt)
{
    Bench b;
    const auto items = random_items(b.rng, 2);
    b.write(KH_AXI_GIE, 1);
    b.write(KH_AXI_IER, KH_AXI_IRQ_DONE);
    b.write(KH_AXI_BATCH, 2);
    b.write(KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    EXPECT_FALSE(b.t.irq);
    b.send(items, 2);
    const uint64_t end = b.cycles + limit(2);
    while (!b.t.irq && b.cycles < end) b.cycle();
    ASSERT_TRUE(b.t.irq);
    EXPECT_EQ(b.sunk.size(), 2u);
    EXPECT_EQ(b.read(KH_AXI_ISR), KH_AXI_IRQ_DONE | KH_AXI_IRQ_READY);
    b.write(KH_AXI_ISR, KH_AXI_IRQ_DONE);  // toggle: clears
    b.cycle();
    EXPECT_FALSE(b.t.irq);
    EXPECT_EQ(b.read(KH_AXI_ISR), KH_AXI_IRQ_READY);  // not enabled, so no interrupt
    b.write(KH_AXI_GIE, 0);
    b.write(KH_AXI_ISR, KH_AXI_IRQ_DONE);  // set it again: no interrupt with GIE off
    b.cycle();
    EXPECT_FALSE(b.t.irq);
}

}  // namespace
