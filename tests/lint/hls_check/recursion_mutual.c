/* expect: recursion */
#include <stdint.h>
static uint32_t odd(uint32_t n);
static uint32_t even(uint32_t n)
{
    return n == 0 ? 1u : odd(n - 1u);
}
static uint32_t odd(uint32_t n)
{
    return n == 0 ? 0u : even(n - 1u);
}
uint32_t parity(uint32_t n)
{
    return odd(n);
}
