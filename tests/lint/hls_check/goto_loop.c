/* expect: unbounded-loop */
#include <stdint.h>
unsigned bit_length(uint32_t v)
{
    unsigned n = 0;
again:
    if (v) {
        v >>= 1;
        n++;
        goto again;
    }
    return n;
}
