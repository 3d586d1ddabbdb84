/* expect: unbounded-loop */
#include <stdint.h>
int32_t sum(const int32_t *x, unsigned n)
{
    int32_t s = 0;
    unsigned i;
terms:
    for (i = 0; i < n; i++) {
#pragma HLS PIPELINE II = 1
        s += x[i];
    }
    return s;
}
