/*
 * kh_isqrt.c - the integer alternative to hyperbolic vectoring for exact integer inputs:
 * r = sqrt(a^2 - b^2) rounded to nearest, from one multiply and a restoring square root.
 * C99, HLS subset: constant loop bound, one result bit per iteration.
 */
#include "kh_isqrt.h"

uint64_t kh_isqrt_u64_rn(uint64_t n)
{
    uint64_t rem = 0, root = 0;
    unsigned i;
isqrt_bits:
    for (i = 0; i < 32; i++) {
#pragma HLS PIPELINE II = 1
        /* bring down the next two bits; try root bit 1: subtract 4 root + 1 */
        uint64_t trial;
        rem = (rem << 2) | (n >> 62);
        n <<= 2;
        trial = (root << 2) | 1u;
        root <<= 1;
        if (rem >= trial) {
            rem -= trial;
            root |= 1u;
        }
    }
    /* floor root s with n - s^2 = rem; round up when n > s^2 + s (no ties for integers) */
    return root + (rem > root ? 1u : 0u);
}

unsigned kh_isqrt_diff_sq(int64_t a, int64_t b, unsigned width, uint64_t *r)
{
    int64_t babs;
    *r = 0;
    if (width < 2 || width > 32 || !kh_fits_signed(a, width) || !kh_fits_signed(b, width))
        return KH_CORDIC_ERANGE;
    babs = b < 0 ? -b : b;
    if (a < babs)
        return KH_CORDIC_EDOMAIN;
    /* a^2 - b^2 = (a + |b|)(a - |b|) < 2^(2 width - 2): fits, and is exact */
    *r = kh_isqrt_u64_rn((uint64_t)(a + babs) * (uint64_t)(a - babs));
    return KH_CORDIC_OK;
}
