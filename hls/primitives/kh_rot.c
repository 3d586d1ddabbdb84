/*
 * kh_rot.c - shared-direction CORDIC rotation (see kh_rot.h for the contract).
 */
#include "kh_rot.h"

uint64_t kh_rot_sigma(const int64_t atan[KH_ROT_MAX_ITERS], unsigned iters, int64_t pi_half,
                      int64_t pi, int64_t z, unsigned *pre, int64_t *z_end)
{
    uint64_t mask = 0;
    unsigned j;
    *pre = 0;
    if (z > pi_half) {
        z -= pi;
        *pre = 1;
    } else if (z < -pi_half) {
        z += pi;
        *pre = 1;
    }
sigma_iter:
    for (j = 0; j < KH_ROT_MAX_ITERS; j++) {
#pragma HLS UNROLL
        if (j < iters) {
            if (z >= 0) {
                mask |= (uint64_t)1 << j;
                z -= atan[j];
            } else {
                z += atan[j];
            }
        }
    }
    *z_end = z;
    return mask;
}

unsigned kh_rot_apply(unsigned iters, uint64_t sigma, unsigned pre, unsigned live, unsigned n_csd,
                      const uint8_t csd_shift[KH_ROT_MAX_CSD], const int8_t csd_sign[KH_ROT_MAX_CSD],
                      unsigned iw, int64_t u[KH_ROT_VECTORS], int64_t v[KH_ROT_VECTORS])
{
    unsigned i, j, k, bad = 0;
rot_vectors:
    for (i = 0; i < KH_ROT_VECTORS; i++) {
#pragma HLS UNROLL
        /* pre-rotation by pi as ones' complement (-x - 1): the RTL folds it into the first
           iteration's adders instead of spending a negation */
        int64_t U = pre ? ~u[i] : u[i], V = pre ? ~v[i] : v[i], gu = 0, gv = 0;
        if (!((live >> i) & 1u))
            continue;
    rot_iter:
        for (j = 0; j < KH_ROT_MAX_ITERS; j++) {
#pragma HLS UNROLL
            if (j < iters) {
                int64_t us = kh_asr(U, j), vs = kh_asr(V, j);
                if ((sigma >> j) & 1u) {
                    U -= vs;
                    V += us;
                } else {
                    U += vs;
                    V -= us;
                }
                bad |= !kh_fits_signed(U, iw) || !kh_fits_signed(V, iw);
            }
        }
    rot_gain:
        for (k = 0; k < KH_ROT_MAX_CSD; k++) {
#pragma HLS UNROLL
            if (k < n_csd) {
                int64_t tu = kh_asr(U, csd_shift[k]), tv = kh_asr(V, csd_shift[k]);
                gu += csd_sign[k] > 0 ? tu : -tu;
                gv += csd_sign[k] > 0 ? tv : -tv;
            }
        }
        bad |= !kh_fits_signed(gu, iw) || !kh_fits_signed(gv, iw);
        u[i] = gu;
        v[i] = gv;
    }
    return bad;
}
