// libFuzzer target: the fixed-point C models on any input words, in- or out-of-range.
//   CORDIC (cv16, cv32, cr32, hv32; all CSD-compensated): a status, or outputs within the written
//     error bounds (tests/accuracy/cordic_bounds.h) against long double; an input outside its word gives
//     KH_CORDIC_ERANGE and zero outputs; KH_CORDIC_EINTERNAL never;
//   biped IK (ik8, ik16): a status, never KH_IK_EINTERNAL;
//   DH chains (puma560 d12, ur5 d32): out-of-range joints give KH_DH_OUT_OF_RANGE, a zero pose and
//     their bits in the mask; otherwise the mask is 0; KH_DH_EINTERNAL never.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "cordic_bounds.h"
#include "kh_biped_ik.h"
#include "kh_biped_ik16.h"
#include "kh_biped_ik8.h"
#include "kh_cordic.h"
#include "kh_cordic_cr32.h"
#include "kh_cordic_cv16.h"
#include "kh_cordic_cv32.h"
#include "kh_cordic_hv32.h"
#include "kh_dh_fk.h"
#include "kh_dh_puma560_d12.h"
#include "kh_dh_ur5_d32.h"

namespace {

using ld = long double;

int64_t take(const uint8_t*& p, size_t& n)
{
    uint64_t v = 0;
    for (unsigned i = 0; i < 8 && n; i++, n--) v |= (uint64_t)*p++ << (8 * i);
    // mostly words of the core's size, sometimes anything (to reach the range checks)
    return (int64_t)v;
}

int64_t narrow(int64_t v, unsigned w, unsigned sel)
{
    if (sel % 4 == 0) return v;
    return (int64_t)((uint64_t)v << (64 - w)) >> (64 - w);
}

bool fits(int64_t v, unsigned w) { return v >= -((int64_t)1 << (w - 1)) && v < ((int64_t)1 << (w - 1)); }

void cordic(const kh_cordic_cfg& c, int64_t a, int64_t b, int64_t t)
{
    const unsigned w = c.width;
    if (c.mode == KH_CORDIC_CV) {
        uint64_t m = 7;
        int64_t ang = 7;
        const unsigned st = kh_cordic_cv(&c, a, b, &m, &ang);
        if (st & KH_CORDIC_EINTERNAL) std::abort();
        if (!fits(a, w) || !fits(b, w)) {
            if (st != KH_CORDIC_ERANGE || m != 0 || ang != 0) std::abort();
            return;
        }
        if (st) std::abort();
        const ld r = std::hypot((ld)a, (ld)b);
        if (std::fabs((ld)m - r) > kh::bounds::cv_mag(c, (double)r)) std::abort();
        if (r >= 1) {
            const ld e = std::fabs((ld)ang * std::ldexp((ld)1, -c.angle_frac) - std::atan2((ld)b, (ld)a));
            if (e > kh::bounds::cv_ang(c, (double)r)) std::abort();
        }
    } else if (c.mode == KH_CORDIC_CR) {
        int64_t xo = 7, yo = 7;
        const unsigned st = kh_cordic_cr(&c, a, b, t, &xo, &yo);
        if (st & KH_CORDIC_EINTERNAL) std::abort();
        if (st & KH_CORDIC_ERANGE) {
            if (xo != 0 || yo != 0 || (fits(a, w) && fits(b, w) && fits(t, c.angle_frac + 3))) std::abort();
            return;
        }
        if (st != 0 || !fits(a, w) || !fits(b, w)) std::abort();
        const ld th = t * std::ldexp((ld)1, -c.angle_frac), cs = std::cos(th), sn = std::sin(th);
        const double bound = kh::bounds::cr_xy(c, (double)std::hypot((ld)a, (ld)b));
        if (std::fabs(xo - (a * cs - b * sn)) > bound || std::fabs(yo - (a * sn + b * cs)) > bound) std::abort();
    } else {
        uint64_t r = 7;
        const unsigned st = kh_cordic_hv(&c, a, b, &r);
        if (st & KH_CORDIC_EINTERNAL) std::abort();
        if (st & KH_CORDIC_ERANGE) {
            if (r != 0 || (fits(a, w) && fits(b, w))) std::abort();
        } else if (st & KH_CORDIC_EDOMAIN) {
            if (r != 0 || a >= (b < 0 ? -b : b)) std::abort();
        } else {
            const ld ref = std::sqrt(((ld)a - b) * ((ld)a + b));
            if (std::fabs((ld)r - ref) > kh::bounds::hv_r(c, (double)a)) std::abort();
        }
    }
}

void biped(const kh_biped_cfg& c, const uint8_t*& p, size_t& n, unsigned sel)
{
    kh_ik_leg_in in;
    int32_t* f[5] = {&in.x, &in.y, &in.z, &in.l1, &in.l2};
    for (int32_t* v : f) *v = (int32_t)narrow(take(p, n), sel % 4 == 0 ? 32 : c.in_width, sel);
    kh_ik_leg_out out;
    if (kh_biped_leg(&c, &in, &out) & KH_IK_EINTERNAL) std::abort();
}

void dh(const kh_dh_cfg& c, const uint8_t*& p, size_t& n, unsigned sel)
{
    int64_t q[KH_DH_MAX_JOINTS] = {0}, pos[3], rot[9];
    for (unsigned j = 0; j < c.n_joints; j++) q[j] = narrow(take(p, n), c.in_width, sel >> j);
    uint32_t oor = 0;
    const unsigned st = kh_dh_fk(&c, q, pos, rot, &oor);
    if (st & KH_DH_EINTERNAL) std::abort();
    if (st & KH_DH_OUT_OF_RANGE) {
        if (oor == 0) std::abort();
        for (int64_t v : pos)
            if (v) std::abort();
        for (int64_t v : rot)
            if (v) std::abort();
    } else if (oor != 0) {
        std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    if (size < 1) return 0;
    const uint8_t* p = data + 1;
    size_t n = size - 1;
    const unsigned sel = data[0];
    static const kh_cordic_cfg* const cores[] = {&KH_CORDIC_CV16, &KH_CORDIC_CV32, &KH_CORDIC_CR32, &KH_CORDIC_HV32};
    switch (sel % 8) {
    case 0: case 1: case 2: case 3: {
        const kh_cordic_cfg& c = *cores[sel % 4];
        const int64_t a = narrow(take(p, n), c.width, sel >> 3), b = narrow(take(p, n), c.width, sel >> 5);
        const int64_t t = narrow(take(p, n), c.angle_frac + 3, sel >> 3);
        cordic(c, a, b, t);
        break;
    }
    case 4: biped(KH_BIPED_IK8, p, n, sel >> 3); break;
    case 5: biped(KH_BIPED_IK16, p, n, sel >> 3); break;
    case 6: dh(KH_DH_PUMA560_D12, p, n, sel >> 3); break;
    default: dh(KH_DH_UR5_D32, p, n, sel >> 3); break;
    }
    return 0;
}
