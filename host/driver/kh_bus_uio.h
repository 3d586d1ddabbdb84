/*
 * kh_bus_uio.h - a kh_bus (kinhls.h) over memory-mapped registers on Linux: the wrapper's register
 * page through UIO (/dev/uioN, map 0; offset 0) or through /dev/mem (offset: the wrapper's
 * physical base address, page aligned). Accesses are 32-bit volatile loads and stores; an offset
 * outside the mapping or not word aligned gives KH_E_BUS, never a stray access.
 */
#ifndef KH_BUS_UIO_H
#define KH_BUS_UIO_H

#include <stddef.h>
#include <stdint.h>

#include "kinhls.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    volatile uint32_t *regs;
    size_t size; /* bytes mapped */
    int fd;
} kh_uio;

/* maps size bytes of path at offset; fills bus. KH_E_ARG (size 0, offset not page aligned),
   KH_E_NODEV (path cannot be opened or mapped) */
int kh_uio_open(kh_uio *u, const char *path, uint64_t offset, size_t size, kh_bus *bus);
void kh_uio_close(kh_uio *u);

#ifdef __cplusplus
}
#endif
#endif /* KH_BUS_UIO_H */
