/* expect: dynamic-memory */
#include <stdint.h>
#define N_MAX 8
int32_t sum_vla(const int32_t *x, unsigned n)
{
    int32_t t[n];
    int32_t s = 0;
    unsigned i;
copy:
    for (i = 0; i < N_MAX; i++) {
#pragma HLS UNROLL
        if (i < n) {
            t[i] = x[i];
            s += t[i];
        }
    }
    return s;
}
