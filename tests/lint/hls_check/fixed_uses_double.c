/* expect: float */
#include <stdint.h>
int32_t to_q16(int32_t x)
{
    double d = (double)x;
    return (int32_t)d;
}
