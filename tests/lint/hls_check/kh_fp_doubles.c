/* expect: none -- a soft floating-point source (kh_fp*) may convert from and to double */
#include <stdint.h>
#include <string.h>
uint64_t bits_of(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u + (x < 0.5 ? 0u : 1u);
}
