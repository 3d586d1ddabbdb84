/*
 * kh_fp_fk5.c - seed 002's closed form in floating point; the contract is in kh_fp_fk5.h.
 */
#include "kh_fp_fk5.h"

#include "kh_fp_trig.h"

unsigned kh_fp_fk5(const kh_fp_fk5_cfg *c, const uint64_t q[5], uint64_t p[3], uint64_t r[9])
{
    const kh_fp_fmt f = c->w, fo = c->f;
    const uint64_t sb = (uint64_t)1 << (f.e + f.m), nan = kh_fp_nan(f);
    uint64_t S1, C1, S2, C2, S4, C4, S5, C5, d3, rw[9], pw[3];
    uint64_t a, b, u, v, c12, s12, c24, c1s2, s1s2;
    unsigned i;
    /* f -> w is exact (w is at least as wide); w -> f rounds once */
    kh_fp_sincos(f, kh_fp_convert(fo, f, q[0]), &S1, &C1);
    kh_fp_sincos(f, kh_fp_convert(fo, f, q[1]), &S2, &C2);
    kh_fp_sincos(f, kh_fp_convert(fo, f, q[3]), &S4, &C4);
    kh_fp_sincos(f, kh_fp_convert(fo, f, q[4]), &S5, &C5);
    d3 = kh_fp_convert(fo, f, q[2]);
    if (S1 == nan || S2 == nan || S4 == nan || S5 == nan) {
    all_nan:
        for (i = 0; i < 9; i++) {
#pragma HLS unroll
            r[i] = kh_fp_nan(fo);
            if (i < 3) p[i] = kh_fp_nan(fo);
        }
        return KH_FP_FK5_DOMAIN;
    }
#define MUL(x, y) kh_fp_mul(f, (x), (y))
#define ADD(x, y) kh_fp_add(f, (x), (y))
#define SUB(x, y) kh_fp_sub(f, (x), (y))
#define NEG(x) ((x) ^ sb)
    a = MUL(S2, C4);
    b = MUL(S2, S4);
    u = SUB(NEG(MUL(C1, a)), MUL(S1, S4));
    v = ADD(NEG(MUL(S1, a)), MUL(C1, S4));
    c12 = MUL(C1, C2);
    s12 = MUL(S1, C2);
    c24 = MUL(C2, C4);
    c1s2 = MUL(C1, S2);
    s1s2 = MUL(S1, S2);
    rw[0] = SUB(MUL(u, C5), MUL(c12, S5));                      /* x_x (4) */
    rw[3] = SUB(MUL(v, C5), MUL(s12, S5));                      /* x_y (5), corrected */
    rw[6] = SUB(MUL(c24, C5), MUL(S2, S5));                     /* x_z (6) */
    rw[1] = SUB(NEG(MUL(u, S5)), MUL(c12, C5));                 /* y_x (7) */
    rw[4] = SUB(NEG(MUL(v, S5)), MUL(s12, C5));                 /* y_y (8) */
    rw[7] = SUB(NEG(MUL(c24, S5)), MUL(S2, C5));                /* y_z (9) */
    rw[2] = ADD(NEG(MUL(C1, b)), MUL(S1, C4));                  /* z_x (10) */
    rw[5] = SUB(NEG(MUL(S1, b)), MUL(C1, C4));                  /* z_y (11) */
    rw[8] = MUL(C2, S4);                                        /* z_z (12) */
    pw[0] = ADD(SUB(NEG(MUL(c12, d3)), MUL(c1s2, c->l2)), MUL(S1, c->d2)); /* (13) */
    pw[1] = SUB(SUB(NEG(MUL(s12, d3)), MUL(s1s2, c->l2)), MUL(C1, c->d2)); /* (14) */
    pw[2] = ADD(ADD(NEG(MUL(S2, d3)), MUL(c->l2, C2)), c->d1);             /* (15) */
#undef MUL
#undef ADD
#undef SUB
#undef NEG
to_f:
    for (i = 0; i < 9; i++) {
#pragma HLS unroll
        r[i] = kh_fp_convert(f, fo, rw[i]);
        if (i < 3) p[i] = kh_fp_convert(f, fo, pw[i]);
    }
    return KH_FP_FK5_OK;
}
