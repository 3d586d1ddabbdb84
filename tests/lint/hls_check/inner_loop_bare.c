/* expect: loop-label, loop-pragma */
#include <stdint.h>
int32_t trace3(const int32_t m[3][3])
{
    int32_t s = 0;
rows:
    for (unsigned i = 0; i < 3; i++) {
#pragma HLS UNROLL
        for (unsigned j = 0; j < 3; j++) s += i == j ? m[i][j] : 0;
    }
    return s;
}
