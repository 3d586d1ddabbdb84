/*
 * kinhls.c - the device layer of libkinhls (kinhls.h): a batch through the wrapper's registers
 * (MODE = register-only data: TXDATA in, RXDATA out), or through the core's C model.
 */
#include "kinhls.h"

#include "kh_axi_regs.h"
#include "kh_items.h"

const char *kh_strerror(int code)
{
    switch (code) {
    case KH_OK: return "ok";
    case KH_E_ARG: return "bad argument";
    case KH_E_NODEV: return "the device is not the expected core (ID register)";
    case KH_E_BUS: return "bus error";
    case KH_E_TIMEOUT: return "timeout: the core did not finish the batch in time";
    case KH_E_BUSY: return "a batch is running";
    case KH_E_PROTOCOL: return "protocol error flagged by the core's wrapper";
    case KH_E_RANGE: return "a value does not fit its field";
    case KH_E_IDLE: return "no batch was submitted";
    default: return "unknown error";
    }
}

static unsigned words_of(const uint8_t *bits, unsigned n)
{
    unsigned w = 0, i;
    for (i = 0; i < n; i++) w += (bits[i] + 31u) / 32u;
    return w;
}

unsigned kh_in_words(const kh_core *c) { return words_of(c->in_bits, c->n_in); }
unsigned kh_out_words(const kh_core *c) { return words_of(c->out_bits, c->n_out); }

static uint64_t mask_of(unsigned bits) { return bits >= 64 ? ~(uint64_t)0 : ((uint64_t)1 << bits) - 1u; }

/* A layout the item words can hold: at most KH_MAX_FIELDS fields of 1 to 64 bits in at most
   KH_MAX_WORDS words. Outside 1..64 a field's words (words_of) and the item layout's (one word,
   or two above 32 bits) would disagree, and more words than that overrun a KH_MAX_WORDS buffer. */
static int layout_ok(const uint8_t *bits, unsigned n)
{
    unsigned i;
    if (!bits || n > KH_MAX_FIELDS) return 0;
    for (i = 0; i < n; i++)
        if (bits[i] < 1u || bits[i] > 64u) return 0;
    return words_of(bits, n) <= KH_MAX_WORDS;
}

typedef char kh_limits_are_kh_abi_s[KH_MAX_FIELDS == KH_ITEM_MAX_FIELDS && KH_MAX_WORDS == KH_ITEM_MAX_WORDS ? 1 : -1];

int kh_pack(const uint8_t *bits, unsigned n, const uint64_t *fields, uint32_t *words)
{
    unsigned i;
    if (!layout_ok(bits, n) || !fields || !words) return KH_E_ARG;
    for (i = 0; i < n; i++)
        if (fields[i] & ~mask_of(bits[i])) return KH_E_RANGE;
    kh_item_to_words(bits, n, fields, words);
    return KH_OK;
}

int kh_unpack(const uint8_t *bits, unsigned n, const uint32_t *words, uint64_t *fields)
{
    uint32_t back[KH_MAX_WORDS];
    unsigned i;
    if (!layout_ok(bits, n) || !words || !fields) return KH_E_ARG;
    /* the fields keep each one's low bits; packed again, they give the words back only if no
       word had bits above its field */
    kh_item_from_words(bits, n, words, fields);
    kh_item_to_words(bits, n, fields, back);
    for (i = 0; i < words_of(bits, n); i++)
        if (back[i] != words[i]) return KH_E_RANGE;
    return KH_OK;
}

uint64_t kh_field_of(int64_t v, unsigned bits, int *fits)
{
    const int64_t lo = bits >= 64 ? INT64_MIN : -((int64_t)1 << (bits - 1));
    const int64_t hi = bits >= 64 ? INT64_MAX : ((int64_t)1 << (bits - 1)) - 1;
    if (fits) *fits = v >= lo && v <= hi;
    return kh_item_field(v, bits);
}

int64_t kh_signed_of(uint64_t field, unsigned bits) { return kh_item_signed(field, bits); }

static int core_ok(const kh_core *c)
{
    return c && c->n_in && c->n_out && layout_ok(c->in_bits, c->n_in) && layout_ok(c->out_bits, c->n_out);
}

static void clear(kh_dev *d, const kh_core *c)
{
    d->core = c;
    d->in = 0;
    d->out = 0;
    d->n = d->sent = d->got = d->word = 0;
    d->active = 0;
    d->in_words = kh_in_words(c);
    d->out_words = kh_out_words(c);
}

int kh_open_model(kh_dev *d, const kh_core *c)
{
    if (!d) return KH_E_ARG;
    if (!core_ok(c) || !c->model) {
        d->core = 0; /* not open (see kh_open_bus) */
        return KH_E_ARG;
    }
    clear(d, c);
    d->on_bus = 0;
    return KH_OK;
}

static int rd(kh_dev *d, uint32_t off, uint32_t *v) { return d->bus.read32(d->bus.ctx, off, v); }
static int wr(kh_dev *d, uint32_t off, uint32_t v) { return d->bus.write32(d->bus.ctx, off, v); }

int kh_reset(kh_dev *d)
{
    int e;
    if (!d || !d->core) return KH_E_ARG;
    d->active = 0;
    if (!d->on_bus) return KH_OK;
    e = wr(d, KH_AXI_CTRL, KH_AXI_CTRL_SOFT_RESET);
    if (!e) e = wr(d, KH_AXI_MODE, KH_AXI_MODE_MM_IN | KH_AXI_MODE_MM_OUT);
    return e;
}

int kh_open_bus(kh_dev *d, const kh_core *c, const kh_bus *bus)
{
    uint32_t id = 0;
    int e;
    if (!d) return KH_E_ARG;
    if (!core_ok(c) || !bus || !bus->read32 || !bus->write32) {
        d->core = 0;
        return KH_E_ARG;
    }
    clear(d, c);
    d->bus = *bus;
    d->on_bus = 1;
    e = rd(d, KH_AXI_ID, &id);
    if (!e && id != c->id) e = KH_E_NODEV;
    if (!e) e = kh_reset(d);
    /* a device that did not open is not open: every later call gives KH_E_ARG, none reaches a
       bus or a core that failed its checks */
    if (e) d->core = 0;
    return e;
}

static int model_batch(kh_dev *d)
{
    uint64_t fi[KH_MAX_FIELDS], fo[KH_MAX_FIELDS];
    uint32_t i;
    for (i = 0; i < d->n; i++) {
        int e = kh_unpack(d->core->in_bits, d->core->n_in, d->in + (uint64_t)i * d->in_words, fi);
        if (e) return e;
        d->core->model(d->core->model_ctx, fi, fo);
        e = kh_pack(d->core->out_bits, d->core->n_out, fo, d->out + (uint64_t)i * d->out_words);
        if (e) return e;
    }
    d->sent = d->got = d->n;
    return KH_OK;
}

int kh_submit(kh_dev *d, const uint32_t *in, uint32_t n, uint32_t *out)
{
    int e;
    uint32_t i;
    if (!d || !d->core || (n && (!in || !out))) return KH_E_ARG;
    if (d->active) return KH_E_BUSY;
    /* the wrapper ignores a field's high bits: refuse them here rather than lose them */
    for (i = 0; i < n; i++) {
        uint64_t f[KH_MAX_FIELDS];
        e = kh_unpack(d->core->in_bits, d->core->n_in, in + (uint64_t)i * d->in_words, f);
        if (e) return e;
    }
    d->in = in;
    d->out = out;
    d->n = n;
    d->sent = d->got = d->word = 0;
    if (!d->on_bus) {
        e = model_batch(d);
        if (e) return e;
        d->active = 1;
        return KH_OK;
    }
    e = wr(d, KH_AXI_BATCH, n);
    if (!e) e = wr(d, KH_AXI_CTRL, KH_AXI_CTRL_AP_START);
    if (e) return e;
    d->active = 1;
    return KH_OK;
}

/* one pass: send an item if TXDATA has space, take a result if RXDATA has one, and check for
   the end of the batch */
static int poll_bus(kh_dev *d);

/* Any error ends the batch, as a timeout does: the device's state is then unknown, and kh_reset
   starts it afresh; only KH_E_BUSY leaves the batch running. */
int kh_poll(kh_dev *d)
{
    int e;
    if (!d || !d->core) return KH_E_ARG;
    if (!d->active) return KH_E_IDLE;
    if (!d->on_bus) {
        d->active = 0;
        return KH_OK;
    }
    e = poll_bus(d);
    if (e != KH_E_BUSY) d->active = 0;
    return e;
}

static int poll_bus(kh_dev *d)
{
    uint32_t st, w, ctrl, res;
    int e;
    e = rd(d, KH_AXI_STATUS, &st);
    if (e) return e;
    if (st & (KH_AXI_STATUS_TLAST_ERR | KH_AXI_STATUS_TX_OVERFLOW | KH_AXI_STATUS_RX_UNDERFLOW |
              KH_AXI_STATUS_START_BUSY))
        return KH_E_PROTOCOL;
    if (d->sent < d->n && (st & KH_AXI_STATUS_TX_SPACE)) {
        const uint32_t *item = d->in + (uint64_t)d->sent * d->in_words;
        for (w = 0; w < d->in_words; w++)
            if ((e = wr(d, KH_AXI_TXDATA, item[w])) != 0) return e;
        d->sent++;
    }
    if (d->got < d->n && (st & KH_AXI_STATUS_RX_AVAIL)) {
        uint32_t *item = d->out + (uint64_t)d->got * d->out_words;
        for (w = 0; w < d->out_words; w++)
            if ((e = rd(d, KH_AXI_RXDATA, &item[w])) != 0) return e;
        d->got++;
    }
    if (d->got < d->n) return KH_E_BUSY;
    /* all n results read: the wrapper must say done, and that it delivered exactly n */
    e = rd(d, KH_AXI_CTRL, &ctrl);
    if (e) return e;
    if (!(ctrl & KH_AXI_CTRL_AP_DONE)) return KH_E_BUSY;
    e = rd(d, KH_AXI_RESULTS, &res);
    if (e) return e;
    e = rd(d, KH_AXI_STATUS, &st);
    if (e) return e;
    if (res != d->n || (st & KH_AXI_STATUS_RX_AVAIL)) return KH_E_PROTOCOL;
    return KH_OK;
}

int kh_wait(kh_dev *d, uint32_t timeout_us)
{
    const int clock = d && d->on_bus && d->bus.now_us;
    const uint64_t t0 = clock ? d->bus.now_us(d->bus.ctx) : 0;
    uint64_t polls = 0;
    for (;;) {
        const int e = kh_poll(d);
        if (e != KH_E_BUSY) return e;
        polls++;
        if (clock ? d->bus.now_us(d->bus.ctx) - t0 > timeout_us : polls > timeout_us) {
            d->active = 0; /* the device keeps its state; kh_reset starts it afresh */
            return KH_E_TIMEOUT;
        }
    }
}

int kh_run(kh_dev *d, const uint32_t *in, uint32_t n, uint32_t *out, uint32_t timeout_us)
{
    const int e = kh_submit(d, in, n, out);
    return e ? e : kh_wait(d, timeout_us);
}

int kh_read_counters(kh_dev *d, kh_counters *k)
{
    int e;
    if (!d || !d->core || !k) return KH_E_ARG;
    if (!d->on_bus) {
        k->results = d->got;
        k->in_stalls = k->out_stalls = k->cycles = k->status = 0;
        return KH_OK;
    }
    if ((e = rd(d, KH_AXI_RESULTS, &k->results)) != 0) return e;
    if ((e = rd(d, KH_AXI_IN_STALLS, &k->in_stalls)) != 0) return e;
    if ((e = rd(d, KH_AXI_OUT_STALLS, &k->out_stalls)) != 0) return e;
    if ((e = rd(d, KH_AXI_CYCLES, &k->cycles)) != 0) return e;
    return rd(d, KH_AXI_STATUS, &k->status);
}
