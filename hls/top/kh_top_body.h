/*
 * kh_top_body.h - the HLS top-level function of one core, for an HLS tool (Vitis HLS style). It is
 * included by the core's generated kh_top_<x>.c (python3 -m rtl_gen axi), whose header
 * kh_top_<x>.h defines first:
 *   KH_TOP_NAME                   the function
 *   KH_TOP_IN_WORDS, _OUT_WORDS   an item's words in and out (kh_axi_<x>.h)
 *   KH_TOP_N_IN, _N_OUT, _IN_BITS, _OUT_BITS   its fields and their widths
 *   KH_TOP_ITEM(in, out)          the item (kh_items.h) with the core's configuration
 * and optionally KH_TOP_MAX_BATCH (default 1024).
 *
 * Ports: in and out are AXI4-Stream, one item per beat in the bus wrapper's layout (the same
 * TDATA as kh_axi_<x>.v's streams; C has no side channels, so no TLAST); n and the return value
 * (the items processed: n, or KH_TOP_MAX_BATCH if n is larger) are s_axilite, with the control.
 * With KH_TOP_DECLARE_ONLY only the item types and the prototype (for the testbench,
 * tests/hls/kh_top_tb.c).
 */
#include <stdint.h>

#include "kh_items.h"

#ifndef KH_TOP_MAX_BATCH
#define KH_TOP_MAX_BATCH 1024
#endif

typedef struct {
    uint32_t w[KH_TOP_IN_WORDS];
} kh_top_in;
typedef struct {
    uint32_t w[KH_TOP_OUT_WORDS];
} kh_top_out;

uint32_t KH_TOP_NAME(const kh_top_in in[KH_TOP_MAX_BATCH], kh_top_out out[KH_TOP_MAX_BATCH], uint32_t n);

#ifndef KH_TOP_DECLARE_ONLY
uint32_t KH_TOP_NAME(const kh_top_in in[KH_TOP_MAX_BATCH], kh_top_out out[KH_TOP_MAX_BATCH], uint32_t n)
{
#pragma HLS INTERFACE mode = axis port = in
#pragma HLS INTERFACE mode = axis port = out
#pragma HLS INTERFACE mode = s_axilite port = n
#pragma HLS INTERFACE mode = s_axilite port = return
    static const uint8_t ib[KH_TOP_N_IN] = KH_TOP_IN_BITS, ob[KH_TOP_N_OUT] = KH_TOP_OUT_BITS;
    const uint32_t todo = n < KH_TOP_MAX_BATCH ? n : KH_TOP_MAX_BATCH;
    uint32_t i;
items:
    for (i = 0; i < KH_TOP_MAX_BATCH; i++) {
#pragma HLS PIPELINE II = 1
        if (i < todo) {
            uint64_t fi[KH_ITEM_MAX_FIELDS], fo[KH_ITEM_MAX_FIELDS];
            kh_item_from_words(ib, KH_TOP_N_IN, in[i].w, fi);
            KH_TOP_ITEM(fi, fo);
            kh_item_to_words(ob, KH_TOP_N_OUT, fo, out[i].w);
        }
    }
    return todo;
}
#endif
