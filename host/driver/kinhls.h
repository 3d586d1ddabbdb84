/*
 * kinhls.h - libkinhls: drive a kinhls core from C99, on a PC or an embedded CPU.
 *
 * A device is one core behind its bus wrapper (rtl_gen/wrap/axi.py, registers in
 * build/gen/axi/kh_axi_regs.md), reached through a kh_bus (32-bit register reads and writes:
 * Linux UIO or /dev/mem in kh_bus_uio.h, the simulated device in host/driver/sim), or the core's C
 * model called directly. Every backend takes and gives the same items: each field of the core's
 * ports in ceil(bits / 32) 32-bit words, least significant first, in port order.
 *
 *   kh_open_bus / kh_open_model   check the core's identity, reset it, select register-only data
 *   kh_submit                     start a batch of n items (caller's buffers, no allocation)
 *   kh_poll / kh_wait             move items and results; kh_wait gives up after a timeout
 *   kh_reset                      abandon a batch, clear errors (e.g. after a timeout)
 *   kh_pack / kh_unpack           fields <-> words, with a range check on each field
 *
 * Every function returns KH_OK or an error code (kh_strerror names it). No function allocates,
 * none needs an FPU or libm.
 */
#ifndef KINHLS_H
#define KINHLS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
    KH_OK = 0,
    KH_E_ARG,      /* a null pointer, a core without fields, a device that did not open */
    KH_E_NODEV,    /* the ID register does not hold the expected core's identity */
    KH_E_BUS,      /* the bus reported an error */
    KH_E_TIMEOUT,  /* the batch (or a bus access) did not finish in time */
    KH_E_BUSY,     /* a batch is still running (kh_poll), or one was submitted on top of it */
    KH_E_PROTOCOL, /* the wrapper flagged a protocol error (STATUS), or a result count was off */
    KH_E_RANGE,    /* a field's value does not fit its width */
    KH_E_IDLE      /* kh_poll or kh_wait without a batch */
};
const char *kh_strerror(int code);

typedef struct kh_bus {
    void *ctx;
    /* 0, or an error code (KH_E_BUS, KH_E_TIMEOUT) */
    int (*read32)(void *ctx, uint32_t offset, uint32_t *value);
    int (*write32)(void *ctx, uint32_t offset, uint32_t value);
    /* microseconds from any origin, for timeouts; NULL: a timeout counts polls instead */
    uint64_t (*now_us)(void *ctx);
} kh_bus;

/* an item's fields and bus words at most: the generated kh_abi.h's KH_ITEM_MAX_FIELDS and
   KH_ITEM_MAX_WORDS, for which the generator refuses a wrapper (written out here so that this
   header stands alone; kinhls.c does not compile if they differ) */
#define KH_MAX_FIELDS 24
#define KH_MAX_WORDS 32

/* A core: its identity and item layout (the generated kh_axi_<x>.h has every number), and its C
   model of one item on raw fields (two's complement or IEEE bit patterns in their widths). */
typedef struct kh_core {
    const char *name;
    uint32_t id;
    uint8_t n_in, n_out;
    uint8_t in_bits[KH_MAX_FIELDS], out_bits[KH_MAX_FIELDS];
    void (*model)(const void *ctx, const uint64_t *in, uint64_t *out);
    const void *model_ctx;
} kh_core;

unsigned kh_in_words(const kh_core *c);
unsigned kh_out_words(const kh_core *c);

typedef struct kh_dev {
    const kh_core *core;
    kh_bus bus;
    int on_bus; /* 0: the C model */
    /* the batch in flight */
    const uint32_t *in;
    uint32_t *out;
    uint32_t n, sent, got;
    int active;
    uint32_t in_words, out_words, word; /* word: of the result being read */
} kh_dev;

int kh_open_model(kh_dev *d, const kh_core *c);
int kh_open_bus(kh_dev *d, const kh_core *c, const kh_bus *bus);
/* n items of in (n * kh_in_words words) -> out (n * kh_out_words words); n = 0 is allowed */
int kh_submit(kh_dev *d, const uint32_t *in, uint32_t n, uint32_t *out);
/* KH_OK: the batch is done and every result is in out; KH_E_BUSY: not yet; or an error, which
   ends the batch (kh_reset before the next, as after a timeout) */
int kh_poll(kh_dev *d);
/* polls until done or until timeout_us passed (counted in polls without a clock) */
int kh_wait(kh_dev *d, uint32_t timeout_us);
int kh_run(kh_dev *d, const uint32_t *in, uint32_t n, uint32_t *out, uint32_t timeout_us);
/* ends any batch: the core and the wrapper's buffers, counters and errors reset */
int kh_reset(kh_dev *d);

typedef struct {
    uint32_t results, in_stalls, out_stalls, cycles, status;
} kh_counters;
int kh_read_counters(kh_dev *d, kh_counters *k);

/* fields (raw, each below 2^bits) -> the item's words; KH_E_RANGE if one has bits above.
   Both: KH_E_ARG for more than KH_MAX_FIELDS fields, a width outside 1..64, more than
   KH_MAX_WORDS words, or a null pointer (nothing written). */
int kh_pack(const uint8_t *bits, unsigned n, const uint64_t *fields, uint32_t *words);
/* words -> fields; KH_E_RANGE if a word has bits above its field (never from a wrapper) */
int kh_unpack(const uint8_t *bits, unsigned n, const uint32_t *words, uint64_t *fields);
/* two's complement helpers for signed fields */
uint64_t kh_field_of(int64_t v, unsigned bits, int *fits);
int64_t kh_signed_of(uint64_t field, unsigned bits);

#ifdef __cplusplus
}
#endif
#endif /* KINHLS_H */
