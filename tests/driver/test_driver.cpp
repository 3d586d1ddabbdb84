// test_driver.cpp - libkinhls (host/driver/kinhls.h) without RTL: the item layout and its range
// checks, the model backend against the C models called directly, the Linux memory-mapped bus on
// a file, and every error path of the bus backend through a scripted device (a register file in
// C++ whose answers each test sets). The simulated device (the real wrapper) is in
// tests/cosim/test_axi.cpp; this file runs where no Verilator model can: the sanitizer build
// and the cross builds under qemu.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include "kh_axi_regs.h"
#include "kh_bus_uio.h"
#include "kh_cordic_cv16.h"
#include "kh_dh_ur5_d12.h"
#include "kh_models.h"
#include "kinhls.h"

namespace {

TEST(Driver, PackPutsEachFieldInItsWordsAndRefusesBitsAboveItsWidth)
{
    const uint8_t bits[] = {12, 64, 1, 33};
    const uint64_t f[] = {0xabc, 0x0123456789abcdefull, 1, 0x1ffffffffull};
    uint32_t w[6] = {0};
    ASSERT_EQ(kh_pack(bits, 4, f, w), KH_OK);
    const uint32_t want[6] = {0xabc, 0x89abcdef, 0x01234567, 1, 0xffffffff, 1};
    for (int i = 0; i < 6; i++) EXPECT_EQ(w[i], want[i]) << i;
    uint64_t back[4];
    ASSERT_EQ(kh_unpack(bits, 4, w, back), KH_OK);
    for (int i = 0; i < 4; i++) EXPECT_EQ(back[i], f[i]) << i;
    const uint64_t wide[] = {0x1000, 0, 0, 0};  // bit 12 of a 12-bit field
    EXPECT_EQ(kh_pack(bits, 4, wide, w), KH_E_RANGE);
    const uint64_t two[] = {0, 0, 2, 0};  // a 1-bit field holding 2
    EXPECT_EQ(kh_pack(bits, 4, two, w), KH_E_RANGE);
    w[5] = 2;  // bit 33 of a 33-bit field
    EXPECT_EQ(kh_unpack(bits, 4, w, back), KH_E_RANGE);
}

TEST(Driver, PackAndUnpackRefuseLayoutsTheWordsCannotHoldAndWriteNothing)
{
    uint8_t bits[KH_MAX_FIELDS + 1];
    uint64_t f[KH_MAX_FIELDS + 1] = {0}, back[KH_MAX_FIELDS + 1];
    uint32_t w[2 * KH_MAX_FIELDS + 2];
    const auto refused = [&](unsigned n, const char* what) {
        for (uint32_t& x : w) x = 0xa5a5a5a5u;
        EXPECT_EQ(kh_pack(bits, n, f, w), KH_E_ARG) << what;
        for (uint32_t x : w) EXPECT_EQ(x, 0xa5a5a5a5u) << what << ": kh_pack wrote a word";
        for (uint64_t& x : back) x = 7;
        EXPECT_EQ(kh_unpack(bits, n, w, back), KH_E_ARG) << what;
        for (uint64_t x : back) EXPECT_EQ(x, 7u) << what << ": kh_unpack wrote a field";
    };
    for (uint8_t& b : bits) b = 8;
    refused(KH_MAX_FIELDS + 1, "25 fields");
    for (uint8_t& b : bits) b = 64;
    refused(KH_MAX_FIELDS, "24 fields of 64 bits: 48 words");
    refused(KH_MAX_WORDS / 2 + 1, "17 fields of 64 bits: 34 words");
    EXPECT_EQ(kh_pack(bits, KH_MAX_WORDS / 2, f, w), KH_OK) << "16 fields of 64 bits: 32 words";
    bits[0] = 0;
    refused(1, "a 0-bit field");
    bits[0] = 65;
    refused(1, "a 65-bit field");
    bits[0] = 8;
    EXPECT_EQ(kh_pack(nullptr, 1, f, w), KH_E_ARG);
    EXPECT_EQ(kh_pack(bits, 1, nullptr, w), KH_E_ARG);
    EXPECT_EQ(kh_pack(bits, 1, f, nullptr), KH_E_ARG);
    EXPECT_EQ(kh_unpack(bits, 1, nullptr, back), KH_E_ARG);
    EXPECT_EQ(kh_unpack(bits, 1, w, nullptr), KH_E_ARG);
}

TEST(Driver, SignedFieldsRoundTripAtTheirEdgesAndSayWhenTheyDoNotFit)
{
    int fits = 0;
    for (unsigned bits : {1u, 2u, 12u, 32u, 63u, 64u}) {
        const int64_t lo = bits == 64 ? INT64_MIN : -((int64_t)1 << (bits - 1));
        const int64_t hi = bits == 64 ? INT64_MAX : ((int64_t)1 << (bits - 1)) - 1;
        for (int64_t v : {lo, hi, (int64_t)0, (int64_t)-1}) {
            if (v < lo || v > hi) continue;
            const uint64_t f = kh_field_of(v, bits, &fits);
            EXPECT_TRUE(fits) << v << " in " << bits;
            EXPECT_EQ(kh_signed_of(f, bits), v) << bits;
        }
        if (bits < 64) {
            kh_field_of(hi + 1, bits, &fits);
            EXPECT_FALSE(fits) << bits;
            kh_field_of(lo - 1, bits, &fits);
            EXPECT_FALSE(fits) << bits;
        }
    }
}

// the model backend gives, in the item layout, what the C model gives called directly
TEST(Driver, ModelBackendEqualsTheDhModelCalledDirectly)
{
    const kh_dh_cfg& C = KH_DH_UR5_D12;
    kh_core core = {"kh_dh_ur5_d12_pipe", 0, C.n_joints, 14, {}, {}, kh_model_dh, &C};
    for (unsigned j = 0; j < C.n_joints; j++) core.in_bits[j] = C.in_width;
    for (unsigned i = 0; i < 12; i++) core.out_bits[i] = C.out_width;
    core.out_bits[12] = 1;
    core.out_bits[13] = C.n_joints;
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    uint32_t seed = 1;
    for (int n = 0; n < 2000; n++) {
        int64_t q[KH_DH_MAX_JOINTS] = {0};
        uint64_t f[KH_MAX_FIELDS];
        for (unsigned j = 0; j < C.n_joints; j++) {
            seed = seed * 1664525u + 1013904223u;
            q[j] = (int64_t)(seed >> 8) % (1 << (C.in_width - 1));  // both signs, the whole width
            if (seed & 1) q[j] = -q[j];
            int fits = 0;
            f[j] = kh_field_of(q[j], C.in_width, &fits);
            ASSERT_TRUE(fits);
        }
        uint32_t in[KH_MAX_WORDS], out[KH_MAX_WORDS];
        ASSERT_EQ(kh_pack(core.in_bits, core.n_in, f, in), KH_OK);
        ASSERT_EQ(kh_run(&d, in, 1, out, 0), KH_OK);
        int64_t p[3], r[9];
        uint32_t oor = 0;
        const unsigned st = kh_dh_fk(&C, q, p, r, &oor);
        uint64_t o[KH_MAX_FIELDS];
        ASSERT_EQ(kh_unpack(core.out_bits, core.n_out, out, o), KH_OK);
        for (int i = 0; i < 3; i++) EXPECT_EQ(kh_signed_of(o[i], C.out_width), p[i]);
        for (int i = 0; i < 9; i++) EXPECT_EQ(kh_signed_of(o[3 + i], C.out_width), r[i]);
        EXPECT_EQ(o[12], (st & KH_DH_OUT_OF_RANGE) ? 1u : 0u);
        EXPECT_EQ(o[13], oor);
    }
}

TEST(Driver, ModelBackendEqualsTheCordicModelCalledDirectly)
{
    const kh_cordic_cfg& C = KH_CORDIC_CV16;
    const unsigned aw = C.angle_frac + 3u;
    const kh_core core = {"kh_cordic_cv16_pipe", 0, 2, 2, {C.width, C.width}, {C.width, (uint8_t)aw},
                          kh_model_cordic, &C};
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &core), KH_OK);
    std::vector<uint32_t> in, out(2 * 4);
    const int64_t xs[4][2] = {{1000, 0}, {-1000, 1}, {0, -2000}, {12345, -12345}};
    for (const auto& xy : xs)
        for (int64_t v : xy) in.push_back((uint32_t)kh_field_of(v, C.width, nullptr));
    ASSERT_EQ(kh_run(&d, in.data(), 4, out.data(), 0), KH_OK);
    for (int k = 0; k < 4; k++) {
        uint64_t mag = 0;
        int64_t ang = 0;
        (void)kh_cordic_cv(&C, xs[k][0], xs[k][1], &mag, &ang);
        EXPECT_EQ(out[2 * k], mag) << k;
        EXPECT_EQ(kh_signed_of(out[2 * k + 1], aw), ang) << k;
    }
}

// A register file with scripted answers: the ID, what STATUS and CTRL read, a bus error on one
// offset; every access is logged.
struct Scripted {
    uint32_t id = 0x1234u, status = KH_AXI_STATUS_TX_SPACE, ctrl = KH_AXI_CTRL_AP_IDLE, results = 0;
    int fail_at = -1;  // this offset's accesses give KH_E_BUS
    int rx_avail_for = -1;  // if >= 0: STATUS shows RX_AVAIL for that many more reads, then not
    std::map<uint32_t, int> reads, writes;
    std::vector<std::pair<uint32_t, uint32_t>> written;
    static int rd(void* c, uint32_t off, uint32_t* v)
    {
        auto* s = static_cast<Scripted*>(c);
        s->reads[off]++;
        if ((int)off == s->fail_at) return KH_E_BUS;
        *v = off == KH_AXI_ID ? s->id : off == KH_AXI_STATUS ? s->status : off == KH_AXI_CTRL ? s->ctrl
             : off == KH_AXI_RESULTS                     ? s->results
                                                         : 0u;
        if (off == KH_AXI_STATUS && s->rx_avail_for >= 0)
            *v = s->rx_avail_for-- > 0 ? *v | KH_AXI_STATUS_RX_AVAIL : *v & ~(uint32_t)KH_AXI_STATUS_RX_AVAIL;
        return KH_OK;
    }
    static int wr(void* c, uint32_t off, uint32_t v)
    {
        auto* s = static_cast<Scripted*>(c);
        s->writes[off]++;
        if ((int)off == s->fail_at) return KH_E_BUS;
        s->written.push_back({off, v});
        return KH_OK;
    }
    kh_bus bus() { return kh_bus{this, &rd, &wr, nullptr}; }
};

const kh_core kOne = {"one", 0x1234u, 1, 1, {8}, {8}, nullptr, nullptr};

TEST(Driver, OpenChecksTheIdentityResetsTheDeviceAndSelectsRegisterData)
{
    Scripted s;
    kh_bus bus = s.bus();
    kh_dev d;
    ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
    ASSERT_EQ(s.written.size(), 2u);
    EXPECT_EQ(s.written[0], std::make_pair(KH_AXI_CTRL, (uint32_t)KH_AXI_CTRL_SOFT_RESET));
    EXPECT_EQ(s.written[1], std::make_pair(KH_AXI_MODE, (uint32_t)(KH_AXI_MODE_MM_IN | KH_AXI_MODE_MM_OUT)));
    s.id = 0x4321u;
    EXPECT_EQ(kh_open_bus(&d, &kOne, &bus), KH_E_NODEV);
    s.id = 0x1234u;
    s.fail_at = KH_AXI_ID;
    EXPECT_EQ(kh_open_bus(&d, &kOne, &bus), KH_E_BUS);
    EXPECT_EQ(kh_open_bus(&d, nullptr, &bus), KH_E_ARG);
    EXPECT_EQ(kh_open_model(&d, &kOne), KH_E_ARG);  // no model
}

TEST(Driver, OpenRefusesACoreWhoseFieldsTheWordsCannotHold)
{
    Scripted s;
    kh_bus bus = s.bus();
    kh_dev d;
    for (uint8_t width : {0, 65}) {
        for (int out : {0, 1}) {
            kh_core c = kOne;
            (out ? c.out_bits : c.in_bits)[0] = width;
            s.written.clear();
            EXPECT_EQ(kh_open_bus(&d, &c, &bus), KH_E_ARG) << int(width) << (out ? " out" : " in");
            EXPECT_TRUE(s.written.empty()) << "a refused open wrote to the device";
        }
    }
    kh_core wide = kOne;  // 17 fields of 64 bits: 34 words
    wide.n_in = KH_MAX_WORDS / 2 + 1;
    for (unsigned i = 0; i < wide.n_in; i++) wide.in_bits[i] = 64;
    EXPECT_EQ(kh_open_bus(&d, &wide, &bus), KH_E_ARG);
    wide.n_in = KH_MAX_WORDS / 2;  // 32 words: the most there is room for
    EXPECT_EQ(kh_open_bus(&d, &wide, &bus), KH_OK);
}

TEST(Driver, ADeviceThatFailedToOpenRefusesEveryCall)
{
    uint32_t in = 5, out = 0;
    for (int why = 0; why < 3; why++) {
        Scripted s;
        kh_bus bus = s.bus();
        kh_dev d;
        ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);  // open once, so that a failure must close it
        if (why == 0) s.id = 0x4321u;
        if (why == 1) s.fail_at = KH_AXI_ID;
        const int e = why == 2 ? kh_open_model(&d, &kOne) : kh_open_bus(&d, &kOne, &bus);
        EXPECT_EQ(e, why == 0 ? KH_E_NODEV : why == 1 ? KH_E_BUS : KH_E_ARG) << why;
        s.written.clear();
        s.reads.clear();
        s.fail_at = -1;
        EXPECT_EQ(kh_submit(&d, &in, 1, &out), KH_E_ARG) << why;
        EXPECT_EQ(kh_poll(&d), KH_E_ARG) << why;
        EXPECT_EQ(kh_reset(&d), KH_E_ARG) << why;
        EXPECT_TRUE(s.written.empty() && s.reads.empty()) << why;  // nothing reached the bus
    }
}

TEST(Driver, WithoutAClockTheTimeoutCountsPollsAndThenGivesUp)
{
    Scripted s;
    s.status = 0;  // never space, never a result: a core that does not answer
    kh_bus bus = s.bus();
    kh_dev d;
    ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
    uint32_t in = 5, out = 0;
    ASSERT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
    EXPECT_EQ(kh_submit(&d, &in, 1, &out), KH_E_BUSY);  // one batch at a time
    s.reads.clear();
    EXPECT_EQ(kh_wait(&d, 250), KH_E_TIMEOUT);
    EXPECT_EQ(s.reads[KH_AXI_STATUS], 251);  // the polls allowed, and the one that found it late
    EXPECT_EQ(kh_poll(&d), KH_E_IDLE);
}

TEST(Driver, FlaggedProtocolErrorsAndAWrongResultCountEndTheBatchWithProtocolError)
{
    for (uint32_t bit : {KH_AXI_STATUS_TLAST_ERR, KH_AXI_STATUS_TX_OVERFLOW, KH_AXI_STATUS_RX_UNDERFLOW,
                         KH_AXI_STATUS_START_BUSY}) {
        Scripted s;
        kh_bus bus = s.bus();
        kh_dev d;
        ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
        uint32_t in = 5, out = 0;
        ASSERT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
        s.status |= bit;
        EXPECT_EQ(kh_wait(&d, 100), KH_E_PROTOCOL) << bit;
    }
    // the item went in and its result came out, but the wrapper counts 2 results
    Scripted s;
    kh_bus bus = s.bus();
    kh_dev d;
    ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
    uint32_t in = 5, out = 0;
    ASSERT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
    s.status = KH_AXI_STATUS_TX_SPACE | KH_AXI_STATUS_RX_AVAIL;
    EXPECT_EQ(kh_poll(&d), KH_E_BUSY);  // sent the item and read the result; not done yet
    s.status = KH_AXI_STATUS_TX_SPACE;
    s.ctrl = KH_AXI_CTRL_AP_DONE | KH_AXI_CTRL_AP_IDLE;
    s.results = 2;
    EXPECT_EQ(kh_wait(&d, 100), KH_E_PROTOCOL);
}

TEST(Driver, ABusErrorInTheMiddleOfABatchIsReturned)
{
    Scripted s;
    kh_bus bus = s.bus();
    kh_dev d;
    ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
    uint32_t in = 5, out = 0;
    s.fail_at = KH_AXI_BATCH;
    EXPECT_EQ(kh_submit(&d, &in, 1, &out), KH_E_BUS);
    s.fail_at = KH_AXI_TXDATA;
    ASSERT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
    EXPECT_EQ(kh_wait(&d, 100), KH_E_BUS);
    // the error ended the batch, as a timeout does: no batch left to poll, and a new one starts
    EXPECT_EQ(kh_poll(&d), KH_E_IDLE);
    s.fail_at = -1;
    EXPECT_EQ(kh_reset(&d), KH_OK);
    EXPECT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
}

TEST(Driver, AFailedResetOrModeWriteIsABusErrorAndAFailedOpenLeavesTheDeviceClosed)
{
    for (int off : {KH_AXI_CTRL, KH_AXI_MODE}) {
        Scripted s;
        kh_bus bus = s.bus();
        kh_dev d;
        s.fail_at = off;
        EXPECT_EQ(kh_open_bus(&d, &kOne, &bus), KH_E_BUS) << off;
        s.fail_at = -1;
        uint32_t in = 5, out = 0;
        EXPECT_EQ(kh_submit(&d, &in, 1, &out), KH_E_ARG) << off;  // not open
        ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
        s.fail_at = off;
        EXPECT_EQ(kh_reset(&d), KH_E_BUS) << off;
    }
}

TEST(Driver, AResultStillWaitingWhenTheWrapperSaysDoneIsAProtocolError)
{
    for (int waiting : {0, 1}) {
        Scripted s;
        kh_bus bus = s.bus();
        kh_dev d;
        ASSERT_EQ(kh_open_bus(&d, &kOne, &bus), KH_OK);
        uint32_t in = 5, out = 0;
        ASSERT_EQ(kh_submit(&d, &in, 1, &out), KH_OK);
        s.ctrl = KH_AXI_CTRL_AP_DONE | KH_AXI_CTRL_AP_IDLE;
        s.results = 1;
        // the first STATUS read lets the one item in and its result out; the second, after done,
        // shows whether another result is waiting
        s.rx_avail_for = 1 + waiting;
        EXPECT_EQ(kh_poll(&d), waiting ? KH_E_PROTOCOL : KH_OK) << waiting;
        EXPECT_EQ(s.reads[KH_AXI_RXDATA], 1) << waiting;
    }
}

TEST(Driver, ModelBackendRefusesAResultWiderThanItsField)
{
    kh_core c = kOne;
    c.model = [](const void*, const uint64_t* in, uint64_t* out) { out[0] = in[0] << 1; };  // 8 bits in, 9 out
    kh_dev d;
    ASSERT_EQ(kh_open_model(&d, &c), KH_OK);
    uint32_t in[2] = {0x7f, 0x80}, out[2] = {0, 0};
    EXPECT_EQ(kh_run(&d, in, 1, out, 0), KH_OK);  // 0xfe fits
    EXPECT_EQ(out[0], 0xfeu);
    EXPECT_EQ(kh_run(&d, in, 2, out, 0), KH_E_RANGE);  // 0x100 does not
}

TEST(Driver, ErrorCodesHaveNames)
{
    for (int e = KH_OK; e <= KH_E_IDLE; e++) EXPECT_STRNE(kh_strerror(e), "unknown error") << e;
    EXPECT_STREQ(kh_strerror(999), "unknown error");
}

// /dev/uioN and /dev/mem are files whose pages are registers; a plain file maps the same way
TEST(Driver, MemoryMappedBusReadsAndWritesTheMappedWordsAndRefusesOthers)
{
    char path[] = "/tmp/kh_uio_XXXXXX";
    const int fd = mkstemp(path);
    ASSERT_GE(fd, 0);
    const long page = sysconf(_SC_PAGESIZE);
    ASSERT_EQ(ftruncate(fd, page), 0);
    close(fd);
    kh_uio u;
    kh_bus bus;
    ASSERT_EQ(kh_uio_open(&u, path, 0, 256, &bus), KH_OK);
    EXPECT_EQ(bus.write32(bus.ctx, KH_AXI_BATCH, 0xcafe0001u), KH_OK);
    uint32_t v = 0;
    EXPECT_EQ(bus.read32(bus.ctx, KH_AXI_BATCH, &v), KH_OK);
    EXPECT_EQ(v, 0xcafe0001u);
    EXPECT_EQ(bus.read32(bus.ctx, 256, &v), KH_E_BUS);  // past the mapping
    EXPECT_EQ(bus.read32(bus.ctx, 2, &v), KH_E_BUS);    // not word aligned
    EXPECT_EQ(bus.write32(bus.ctx, 0x1000, 1), KH_E_BUS);
    const uint64_t t0 = bus.now_us(bus.ctx);
    EXPECT_GE(bus.now_us(bus.ctx), t0);
    kh_uio_close(&u);
    // what was written is in the file, at the register's offset
    FILE* f = std::fopen(path, "rb");
    ASSERT_NE(f, nullptr);
    uint32_t w[16] = {0};
    ASSERT_EQ(std::fread(w, 4, 16, f), 16u);
    std::fclose(f);
    EXPECT_EQ(w[KH_AXI_BATCH / 4], 0xcafe0001u);
    EXPECT_EQ(kh_uio_open(&u, path, 1, 256, &bus), KH_E_ARG);  // offset not page aligned
    std::remove(path);
    EXPECT_EQ(kh_uio_open(&u, path, 0, 256, &bus), KH_E_NODEV);
}

}  // namespace
