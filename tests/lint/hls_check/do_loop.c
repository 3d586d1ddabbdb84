/* expect: unbounded-loop */
#include <stdint.h>
unsigned bit_length(uint32_t v)
{
    unsigned n = 0;
scan:
    do {
#pragma HLS PIPELINE
        v >>= 1;
        n++;
    } while (v);
    return n;
}
