// libFuzzer target: libkinhls (host/driver/kinhls.h) driven by any call sequence, on a core of any
// layout, against the C model or a device that answers anything.
//   - every call returns KH_OK or one of the driver's codes;
//   - an item field above its width is refused (KH_E_RANGE) before anything starts, and pack /
//     unpack of fields within their widths give the fields back;
//   - on the model, a batch's results are the model's, and a model result above its width is
//     KH_E_RANGE;
//   - on the device, a batch ends (kh_poll KH_E_IDLE) after any answer of kh_wait other than
//     KH_E_BUSY, the driver never writes more input words than the batch has nor reads more
//     result words (ASan checks the buffers, which are exactly the batch's size), and kh_wait
//     returns within its poll budget (no clock: the timeout counts polls).
// The fuzz input is read as a stream of bytes; when it runs out, every further byte is 0.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "kh_axi_regs.h"
#include "kinhls.h"

namespace {

struct Bytes {
    const uint8_t* p;
    size_t n;
    uint8_t u8()
    {
        if (!n) return 0;
        n--;
        return *p++;
    }
    uint32_t u32()
    {
        uint32_t v = 0;
        for (int i = 0; i < 4; i++) v |= (uint32_t)u8() << (8 * i);
        return v;
    }
    uint64_t u64() { return (uint64_t)u32() | (uint64_t)u32() << 32; }
};

uint64_t mask(unsigned bits) { return bits >= 64 ? ~0ull : (1ull << bits) - 1; }

void check(bool ok)
{
    if (!ok) std::abort();
}

void check_code(int e) { check(e >= KH_OK && e <= KH_E_IDLE); }

// the model: each output field a function of all inputs, within its width unless asked not to be
struct Model {
    const kh_core* core;
    bool overflow;  // the last output field's result has a bit above its width
};

void model(const void* ctx, const uint64_t* in, uint64_t* out)
{
    const Model* m = static_cast<const Model*>(ctx);
    uint64_t h = 0x9e3779b97f4a7c15ull;
    for (unsigned i = 0; i < m->core->n_in; i++) h = (h ^ in[i]) * 0x100000001b3ull;
    for (unsigned j = 0; j < m->core->n_out; j++) {
        h = (h ^ (h >> 29)) * 0xbf58476d1ce4e5b9ull;
        out[j] = h & mask(m->core->out_bits[j]);
    }
    const unsigned last = m->core->n_out - 1u;
    if (m->overflow) out[last] |= 1ull << m->core->out_bits[last];
}

// a device whose registers answer what the fuzz input says, and which counts the data words
struct Device {
    Bytes* b;
    uint32_t id;
    uint64_t tx_words = 0, rx_words = 0;
    static int rd(void* c, uint32_t off, uint32_t* v)
    {
        Device* d = static_cast<Device*>(c);
        const uint8_t sel = d->b->u8();
        if (sel == 0xff) return KH_E_BUS;
        if (sel == 0xfe) return KH_E_TIMEOUT;
        if (off == KH_AXI_ID) {
            *v = sel & 1 ? d->b->u32() : d->id;
        } else if (off == KH_AXI_STATUS) {
            // mostly space and results, sometimes an error bit
            *v = (sel & 3) | (sel >= 0xf0 ? 1u << (8 + (sel & 3)) : 0u);
        } else if (off == KH_AXI_RXDATA) {
            d->rx_words++;
            *v = d->b->u32();
        } else {
            *v = sel & 0x80 ? d->b->u32() : KH_AXI_CTRL_AP_DONE | KH_AXI_CTRL_AP_IDLE;
        }
        return KH_OK;
    }
    static int wr(void* c, uint32_t off, uint32_t)
    {
        Device* d = static_cast<Device*>(c);
        if (off == KH_AXI_TXDATA) d->tx_words++;
        return d->b->u8() == 0xff ? KH_E_BUS : KH_OK;
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    Bytes b{data, size};
    kh_core core{};
    core.name = "fuzz";
    core.id = 0x4b480000u | b.u8();
    core.n_in = (uint8_t)(1 + b.u8() % 6);
    core.n_out = (uint8_t)(1 + b.u8() % 6);
    for (unsigned i = 0; i < core.n_in; i++) core.in_bits[i] = (uint8_t)(1 + b.u8() % 64);
    for (unsigned j = 0; j < core.n_out; j++) core.out_bits[j] = (uint8_t)(1 + b.u8() % 64);
    // an output above its width needs a field narrower than 64 bits to be above
    Model m{&core, b.u8() == 0x5a && core.out_bits[core.n_out - 1] < 64};
    core.model = model;
    core.model_ctx = &m;
    const unsigned iw = kh_in_words(&core), ow = kh_out_words(&core);

    // pack and unpack: within the widths a round trip, above them KH_E_RANGE
    {
        uint64_t f[KH_MAX_FIELDS], g[KH_MAX_FIELDS];
        uint32_t w[KH_MAX_WORDS];
        bool above = false;
        for (unsigned i = 0; i < core.n_in; i++) {
            f[i] = b.u64();
            if (b.u8() % 4) f[i] &= mask(core.in_bits[i]);
            above |= (f[i] & ~mask(core.in_bits[i])) != 0;
        }
        const int e = kh_pack(core.in_bits, core.n_in, f, w);
        check(e == (above ? KH_E_RANGE : KH_OK));
        if (!above) {
            check(kh_unpack(core.in_bits, core.n_in, w, g) == KH_OK);
            for (unsigned i = 0; i < core.n_in; i++) check(g[i] == f[i]);
        }
    }

    // a batch of n items, some fields perhaps above their widths
    const uint32_t n = b.u8() % 9;
    std::vector<uint32_t> in((size_t)n * iw), out((size_t)n * ow, 0xa5a5a5a5u);
    bool above = false;
    for (uint32_t k = 0; k < n; k++) {
        uint64_t f[KH_MAX_FIELDS];
        for (unsigned i = 0; i < core.n_in; i++) f[i] = b.u64() & mask(core.in_bits[i]);
        check(kh_pack(core.in_bits, core.n_in, f, in.data() + (size_t)k * iw) == KH_OK);
        if (b.u8() == 0x33) {  // a bit above some field: the word holds it only if there is room
            const unsigned w = b.u8() % iw;
            const uint32_t bit = 1u << (b.u8() % 32);
            in[(size_t)k * iw + w] |= bit;
            uint64_t g[KH_MAX_FIELDS];
            above |= kh_unpack(core.in_bits, core.n_in, in.data() + (size_t)k * iw, g) == KH_E_RANGE;
        }
    }

    kh_dev d;
    Device dev{&b, core.id};
    const bool on_bus = b.u8() & 1;
    if (!on_bus) {
        check(kh_open_model(&d, &core) == KH_OK);
        const int e = kh_submit(&d, in.data(), n, out.data());
        check_code(e);
        if (above) {
            check(e == KH_E_RANGE);
            for (uint32_t v : out) check(v == 0xa5a5a5a5u);  // nothing started
            return 0;
        }
        check(e == (m.overflow && n ? KH_E_RANGE : KH_OK));
        if (e) return 0;
        check(kh_wait(&d, 10) == KH_OK);
        for (uint32_t k = 0; k < n; k++) {
            uint64_t fi[KH_MAX_FIELDS], fo[KH_MAX_FIELDS], got[KH_MAX_FIELDS];
            check(kh_unpack(core.in_bits, core.n_in, in.data() + (size_t)k * iw, fi) == KH_OK);
            model(&m, fi, fo);
            check(kh_unpack(core.out_bits, core.n_out, out.data() + (size_t)k * ow, got) == KH_OK);
            for (unsigned j = 0; j < core.n_out; j++) check(got[j] == fo[j]);
        }
        check(kh_poll(&d) == KH_E_IDLE);
        return 0;
    }

    kh_bus bus{&dev, &Device::rd, &Device::wr, nullptr};
    const int eo = kh_open_bus(&d, &core, &bus);
    check_code(eo);
    if (eo) {  // not open: every call refused, and none reaches the device
        const uint64_t tx = dev.tx_words, rx = dev.rx_words;
        check(kh_submit(&d, in.data(), n, out.data()) == KH_E_ARG);
        check(kh_poll(&d) == KH_E_ARG);
        check(dev.tx_words == tx && dev.rx_words == rx);
        return 0;
    }
    // a few batches, each ended by kh_wait (or refused), with resets between some of them
    for (int round = 0; round < 3; round++) {
        dev.tx_words = dev.rx_words = 0;
        const int e = kh_submit(&d, in.data(), n, out.data());
        check_code(e);
        if (above) check(e == KH_E_RANGE);
        if (e == KH_OK) {
            const uint32_t budget = 1 + b.u8();
            const int w = kh_wait(&d, budget);
            check_code(w);
            check(w != KH_E_BUSY);
            check(kh_poll(&d) == KH_E_IDLE);  // whatever the answer, the batch is over
        }
        check(dev.tx_words <= (uint64_t)n * iw);
        check(dev.rx_words <= (uint64_t)n * ow);
        if (b.u8() & 1) check_code(kh_reset(&d));
        kh_counters c;
        check_code(kh_read_counters(&d, &c));
    }
    return 0;
}
