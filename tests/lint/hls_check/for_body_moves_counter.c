/* expect: unbounded-loop */
#include <stdint.h>
int32_t sum_skip(const int32_t *x)
{
    int32_t s = 0;
    unsigned i;
terms:
    for (i = 0; i < 16; i++) {
#pragma HLS UNROLL
        s += x[i];
        if (s < 0)
            i += 2;
    }
    return s;
}
