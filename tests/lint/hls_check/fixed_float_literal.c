/* expect: float */
#include <stdint.h>
int32_t half(int32_t x)
{
    return (int32_t)(x * 0.5f);
}
