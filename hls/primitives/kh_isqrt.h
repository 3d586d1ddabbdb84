/*
 * kh_isqrt.h - correctly rounded integer square root, and sqrt(a^2 - b^2) from it.
 */
#ifndef KH_ISQRT_H
#define KH_ISQRT_H

#include <stdint.h>

#include "kh_cordic.h" /* status codes */

#ifdef __cplusplus
extern "C" {
#endif

/* round(sqrt(n)) to nearest for every 64-bit n */
uint64_t kh_isqrt_u64_rn(uint64_t n);

/* r = round(sqrt(a^2 - b^2)) for width-bit signed a, b with 0 <= |b| <= a (width <= 32);
   KH_CORDIC_EDOMAIN outside the domain, KH_CORDIC_ERANGE for inputs outside the width. */
unsigned kh_isqrt_diff_sq(int64_t a, int64_t b, unsigned width, uint64_t *r);

#ifdef __cplusplus
}
#endif

#endif /* KH_ISQRT_H */
