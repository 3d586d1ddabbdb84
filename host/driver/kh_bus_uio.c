/*
 * kh_bus_uio.c - kh_bus_uio.h on POSIX mmap.
 */
#define _POSIX_C_SOURCE 200809L
#include "kh_bus_uio.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

static int uio_read(void *ctx, uint32_t off, uint32_t *v)
{
    const kh_uio *u = (const kh_uio *)ctx;
    if ((off & 3u) || (size_t)off + 4u > u->size) return KH_E_BUS;
    *v = u->regs[off / 4u];
    return KH_OK;
}

static int uio_write(void *ctx, uint32_t off, uint32_t v)
{
    const kh_uio *u = (const kh_uio *)ctx;
    if ((off & 3u) || (size_t)off + 4u > u->size) return KH_E_BUS;
    u->regs[off / 4u] = v;
    return KH_OK;
}

static uint64_t uio_now(void *ctx)
{
    struct timespec t;
    (void)ctx;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (uint64_t)t.tv_sec * 1000000u + (uint64_t)t.tv_nsec / 1000u;
}

int kh_uio_open(kh_uio *u, const char *path, uint64_t offset, size_t size, kh_bus *bus)
{
    void *p;
    const long page = sysconf(_SC_PAGESIZE);
    if (!u || !path || !bus || size == 0 || page <= 0 || offset % (uint64_t)page) return KH_E_ARG;
    u->regs = 0;
    u->size = 0;
    u->fd = open(path, O_RDWR | O_SYNC);
    if (u->fd < 0) return KH_E_NODEV;
    p = mmap(0, size, PROT_READ | PROT_WRITE, MAP_SHARED, u->fd, (off_t)offset);
    if (p == MAP_FAILED) {
        close(u->fd);
        u->fd = -1;
        return KH_E_NODEV;
    }
    u->regs = (volatile uint32_t *)p;
    u->size = size;
    bus->ctx = u;
    bus->read32 = uio_read;
    bus->write32 = uio_write;
    bus->now_us = uio_now;
    return KH_OK;
}

void kh_uio_close(kh_uio *u)
{
    if (!u || u->fd < 0) return;
    if (u->regs) munmap((void *)u->regs, u->size);
    close(u->fd);
    u->regs = 0;
    u->size = 0;
    u->fd = -1;
}
