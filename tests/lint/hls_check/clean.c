/* expect: none -- the idioms the subset allows: a do { } while (0) macro, a loop counted down
   from a constant expression, a step by a constant, constant-sized arrays, nested labelled
   loops, calls without a cycle */
#include <stdint.h>
#define LEN 8
#define CHECK(st, v)          \
    do {                      \
        if ((v) < 0)          \
            (st) |= 1u;       \
    } while (0)
static int32_t twice(int32_t v)
{
    return v * 2;
}
int32_t horner(const int32_t c[LEN], int32_t x, unsigned *st)
{
    int32_t acc = 0, t[LEN / 2];
steps:
    for (int i = LEN - 1; i >= 0; i--) {
#pragma HLS UNROLL
        acc = acc * x + c[i];
        CHECK(*st, acc);
    }
evens:
    for (unsigned i = 0; i < LEN; i += 2) {
#pragma HLS PIPELINE II = 1
        t[i / 2] = twice(c[i]);
    inner:
        for (unsigned j = 0; j < 2; j++) {
#pragma HLS UNROLL
            acc += t[i / 2] >> j;
        }
    }
    return acc;
}
