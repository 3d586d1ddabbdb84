/* expect: loop-pragma */
#include <stdint.h>
int32_t sum4(const int32_t *x)
{
    int32_t s = 0;
    unsigned i;
terms:
    for (i = 0; i < 4; i++) {
        s += x[i];
    }
    return s;
}
