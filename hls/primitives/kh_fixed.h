/*
 * kh_fixed.h - fixed-point helpers without undefined behaviour (C99, HLS subset).
 *
 * Shifts of negative numbers: a left shift of a negative value is undefined in C, and a right
 * shift of one is implementation-defined. The helpers below give the two's-complement results
 * that the RTL computes (arithmetic shift right = floor division by 2^s) for every compiler.
 */
#ifndef KH_FIXED_H
#define KH_FIXED_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* floor(v / 2^s), 0 <= s <= 63 */
static inline int64_t kh_asr(int64_t v, unsigned s)
{
    return v >= 0 ? (int64_t)((uint64_t)v >> s) : ~(int64_t)((uint64_t)~v >> s);
}

/* v * 2^s for results that fit in int64_t (the caller guarantees it) */
static inline int64_t kh_shl(int64_t v, unsigned s)
{
    return (int64_t)((uint64_t)v << s);
}

/* 1 if v is representable as a w-bit two's-complement number (1 <= w <= 63) */
static inline int kh_fits_signed(int64_t v, unsigned w)
{
    int64_t lim = (int64_t)1 << (w - 1);
    return v >= -lim && v < lim;
}

/* 1 if v is representable as a w-bit unsigned number (1 <= w <= 63) */
static inline int kh_fits_unsigned(int64_t v, unsigned w)
{
    return v >= 0 && v < ((int64_t)1 << w);
}

enum { KH_ROUND_TRUNC = 0, KH_ROUND_RNE = 1 };

/* v / 2^s rounded: KH_ROUND_TRUNC = floor, KH_ROUND_RNE = to nearest, ties to even; s >= 1 */
static inline int64_t kh_round_shr(int64_t v, unsigned s, int mode)
{
    int64_t t, q;
    int sticky, inc;
    if (mode == KH_ROUND_TRUNC)
        return kh_asr(v, s);
    t = kh_asr(v, s - 1);                       /* keeps the half bit in bit 0 */
    sticky = (v & (((int64_t)1 << (s - 1)) - 1)) != 0;
    q = kh_asr(t, 1);
    inc = (t & 1) && (sticky || (q & 1));
    return q + inc;
}

/* Unsigned 64 x 64 -> 128-bit product as (hi, lo), from 32-bit limbs (no compiler extension). */
static inline void kh_mul_u64(uint64_t a, uint64_t b, uint64_t *hi, uint64_t *lo)
{
    uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
    uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
    uint64_t mid = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
    *lo = (p00 & 0xffffffffu) | (mid << 32);
    *hi = p11 + (p01 >> 32) + (p10 >> 32) + (mid >> 32);
}

/* Low 64 bits of the 128-bit (hi, lo) shifted right by s, 0 <= s <= 127 (logical). */
static inline uint64_t kh_shr128(uint64_t hi, uint64_t lo, unsigned s)
{
    if (s == 0)
        return lo;
    if (s >= 64)
        return hi >> (s - 64);
    return (lo >> s) | (hi << (64 - s));
}

/* Number of significant bits of v (0 for v = 0). */
static inline unsigned kh_bitlen_u64(uint64_t v)
{
    unsigned n = 0, i;
bitlen_scan:
    for (i = 0; i < 64; i++) {
#pragma HLS UNROLL
        if ((v >> i) & 1u)
            n = i + 1;
    }
    return n;
}

/* Significant bits of the 128-bit (hi, lo). */
static inline unsigned kh_bitlen_u128(uint64_t hi, uint64_t lo)
{
    return hi ? 64 + kh_bitlen_u64(hi) : kh_bitlen_u64(lo);
}

/* floor(x * k / 2^f) computed exactly (128-bit intermediate); 0 <= f <= 63 and the result must
 * fit in int64_t */
static inline int64_t kh_mul_shr(int64_t x, uint64_t k, unsigned f)
{
    uint64_t m = x >= 0 ? (uint64_t)x : (uint64_t)0 - (uint64_t)x;
    uint64_t hi, lo;
    kh_mul_u64(m, k, &hi, &lo);
    if (x < 0) { /* two's-complement negate the 128-bit product */
        lo = ~lo + 1u;
        hi = ~hi + (lo == 0 ? 1u : 0u);
    }
    return (int64_t)kh_shr128(hi, lo, f);
}

#ifdef __cplusplus
}
#endif

#endif /* KH_FIXED_H */
