/*
 * kh_top_tb.c - C-simulation testbench of one core's HLS top (kh_top_body.h), for the HLS tool's
 * csim and cosim steps (run_hls.tcl) and for tests/hls/hls_tops.cmake: random items within their
 * fields' widths through the top give what the core's item (KH_TOP_ITEM, kh_items.h) gives for
 * each one, and a batch longer than KH_TOP_MAX_BATCH is cut there and says so. Built with
 * -DKH_TOP_H="kh_top_<x>.h". Returns 0 when every check holds.
 */
#include <stdint.h>
#include <stdio.h>

#include KH_TOP_H
#define KH_TOP_DECLARE_ONLY
#include "kh_top_body.h"

#define TB_ITEMS 200u

static uint64_t lcg = 0x2545f4914f6cdd1dull;
static uint32_t next32(void)
{
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return (uint32_t)(lcg >> 32);
}

static kh_top_in in[KH_TOP_MAX_BATCH];
static kh_top_out out[KH_TOP_MAX_BATCH];

int main(void)
{
    static const uint8_t ib[KH_TOP_N_IN] = KH_TOP_IN_BITS, ob[KH_TOP_N_OUT] = KH_TOP_OUT_BITS;
    unsigned i, k, bad = 0;
    uint32_t done;
    for (i = 0; i < KH_TOP_MAX_BATCH; i++) {
        uint64_t f[KH_ITEM_MAX_FIELDS];
        for (k = 0; k < KH_TOP_N_IN; k++) {
            const uint64_t r = (uint64_t)next32() << 32 | next32();
            f[k] = ib[k] >= 64 ? r : r & (((uint64_t)1 << ib[k]) - 1u);
        }
        kh_item_to_words(ib, KH_TOP_N_IN, f, in[i].w);
    }
    done = KH_TOP_NAME(in, out, TB_ITEMS);
    if (done != TB_ITEMS) bad++;
    for (i = 0; i < TB_ITEMS; i++) {
        uint64_t fi[KH_ITEM_MAX_FIELDS], fo[KH_ITEM_MAX_FIELDS];
        uint32_t w[KH_TOP_OUT_WORDS];
        kh_item_from_words(ib, KH_TOP_N_IN, in[i].w, fi);
        KH_TOP_ITEM(fi, fo);
        kh_item_to_words(ob, KH_TOP_N_OUT, fo, w);
        for (k = 0; k < KH_TOP_OUT_WORDS; k++) bad += w[k] != out[i].w[k];
    }
    if (KH_TOP_NAME(in, out, KH_TOP_MAX_BATCH + 1u) != KH_TOP_MAX_BATCH) bad++;
    printf("%s: %u items, %u mismatches\n", KH_TOP_TB_NAME, TB_ITEMS, bad);
    return bad ? 1 : 0;
}
