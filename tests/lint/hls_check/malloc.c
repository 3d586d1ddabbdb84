/* expect: dynamic-memory */
#include <stdint.h>
#include <stdlib.h>
int32_t sum_heap(const int32_t *x)
{
    int32_t *t = (int32_t *)malloc(4 * sizeof(int32_t)), s = 0;
    unsigned i;
copy:
    for (i = 0; i < 4; i++) {
#pragma HLS UNROLL
        t[i] = x[i];
        s += t[i];
    }
    free(t);
    return s;
}
