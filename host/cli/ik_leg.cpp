// ik_leg.cpp - see ik_leg.hpp.
#include "ik_leg.hpp"

#include <cmath>

#include "kh_kernels.h"
#include "kh_ref_biped.hpp"

namespace kh::cli {

namespace {

// What is undefined, from the status precedence (the kernel's flags or the reference's own
// findings mapped onto them): out_of_range > unreachable > singular > ok.
//   out_of_range: nothing computed, all five angles undefined;
//   unreachable:  side angles undefined; front angles given unless the front view is singular;
//   singular:     front angles undefined if y = z = 0, side angles undefined if l1 or l2 is 0.
// An angle is printed only when defined, so a nan never comes with status ok.
void set_status(LegResult& r, unsigned flags)
{
    const bool front_ok = !(flags & (KH_IK_OUT_OF_RANGE | KH_IK_FRONT_SINGULAR));
    const bool side_ok = !(flags & (KH_IK_OUT_OF_RANGE | KH_IK_UNREACHABLE | KH_IK_DEGENERATE));
    if (flags & KH_IK_EINTERNAL)
        r.status = LegStatus::kError;  // none of its angles can be trusted
    else if (flags & KH_IK_OUT_OF_RANGE)
        r.status = LegStatus::kOutOfRange;
    else if (flags & KH_IK_UNREACHABLE)
        r.status = LegStatus::kUnreachable;
    else if (flags & (KH_IK_FRONT_SINGULAR | KH_IK_DEGENERATE))
        r.status = LegStatus::kSingular;
    else
        r.status = LegStatus::kOk;
    const bool trusted = r.status != LegStatus::kError;
    for (int i = 0; i < 5; i++)
        r.defined[i] = trusted && (i < 2 ? front_ok : side_ok);
}

}  // namespace

const char* status_word(LegStatus s)
{
    switch (s) {
    case LegStatus::kOk: return "ok";
    case LegStatus::kUnreachable: return "unreachable";
    case LegStatus::kSingular: return "singular";
    case LegStatus::kOutOfRange: return "out_of_range";
    case LegStatus::kError: return "error";
    }
    return "error";
}

bool quantize_leg(const kh_biped_cfg& c, const LegInput& in, kh_ik_leg_in& codes)
{
    const kh_leg_target t{in.x, in.y, in.z, in.l1, in.l2};
    return kh_biped_codes(&c, &t, &codes) != 0;
}

LegResult from_kernel(const kh_biped_cfg& c, const kh_ik_leg_out& out)
{
    LegResult r;
    set_status(r, out.flags);
    for (int i = 0; i < 5; i++) {
        if (!r.defined[i])
            continue;
        const int64_t q = i < 2 ? out.front[i] : out.side[i - 2];
        r.rad[i] = std::ldexp((double)q, -(int)c.angle_frac);  // exact: |q| < 2^53
        r.seed_unit[i] = kh_biped_seed_unit(&c, q);
    }
    return r;
}

LegResult out_of_range_leg()
{
    LegResult r;
    set_status(r, KH_IK_OUT_OF_RANGE);
    return r;
}

LegResult ref_leg(const kh_biped_cfg& c, const LegInput& in)
{
    LegResult r;
    kh_ik_leg_in codes{};
    if (!quantize_leg(c, in, codes)) {
        set_status(r, KH_IK_OUT_OF_RANGE);
        return r;
    }
    using kh::ref::ld;
    const ld x = in.x, y = in.y, z = in.z, l1 = in.l1, l2 = in.l2;
    const kh::ref::BipedLeg leg = kh::ref::biped_leg(x, y, z, l1, l2);
    unsigned flags = KH_IK_OK;
    if (!leg.front_defined)
        flags |= KH_IK_FRONT_SINGULAR;
    if (!leg.side_defined) {
        // The reference does not say why; the kernel's rule: a zero-length segment is degenerate
        // (singular) where the foot is still reachable, which for one zero length means the foot
        // is exactly at the other length's distance; every other case is unreachable.
        const bool one_zero = (l1 == 0) != (l2 == 0);
        const bool degenerate = one_zero && x * x + z * z == (l1 + l2) * (l1 + l2);
        flags |= degenerate ? KH_IK_DEGENERATE : KH_IK_UNREACHABLE;
    }
    set_status(r, flags);
    for (int i = 0; i < 5; i++) {
        if (!r.defined[i])
            continue;
        const ld theta = i < 2 ? leg.front[i] : leg.side[i - 2];
        r.rad[i] = (double)theta;
        // |theta| < 8, so theta * 1e7 fits; nearbyintl: ties to even in the default mode
        r.seed_unit[i] = (int64_t)std::nearbyintl(theta * 1e7L);
    }
    return r;
}

}  // namespace kh::cli
