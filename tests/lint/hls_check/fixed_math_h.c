/* expect: float */
#include <math.h>
#include <stdint.h>
int32_t one(void)
{
    return 1;
}
