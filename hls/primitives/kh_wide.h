/*
 * kh_wide.h - 64-bit word helpers shared by the floating-point operators (C99 HLS subset):
 * the full 128-bit product of two words and the position of a word's leading one.
 */
#ifndef KH_WIDE_H
#define KH_WIDE_H

#include <stdint.h>

/* 64 x 64 -> 128-bit product from 32-bit halves. */
static inline void kh_mul64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    const uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
    const uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    const uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    *lo = (mid << 32) | (p00 & 0xffffffffu);
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

/* Position of the most significant one of v != 0 (a six-step binary search, constant depth). */
static inline unsigned kh_msb64(uint64_t v)
{
    unsigned p = 0;
    unsigned step = 32;
msb_search:
    for (unsigned i = 0; i < 6; i++) {
#pragma HLS unroll
        if (v >> step) {
            v >>= step;
            p += step;
        }
        step >>= 1;
    }
    return p;
}

static inline uint64_t kh_low_mask(unsigned n) { return n >= 64 ? ~(uint64_t)0 : (((uint64_t)1 << n) - 1u); }

#endif /* KH_WIDE_H */
