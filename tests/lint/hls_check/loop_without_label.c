/* expect: loop-label */
#include <stdint.h>
int32_t sum4(const int32_t *x)
{
    int32_t s = 0;
    unsigned i;
    for (i = 0; i < 4; i++) {
#pragma HLS UNROLL
        s += x[i];
    }
    return s;
}
