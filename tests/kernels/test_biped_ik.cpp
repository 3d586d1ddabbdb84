// test_biped_ik.cpp - biped leg IK: the reference against its own forward kinematics, the C model
// against the reference (max error per angle <= 1e-6 rad, docs/contracts.md), statuses exactly as
// docs/biped.md states them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include "biped_bounds.h"
#include "kh_biped_ik16.h"
#include "kh_biped_ik8.h"
#include "kh_biped_ik8s.h"
#include "kh_ref_biped.hpp"

namespace {

using kh::ref::ld;
constexpr double kBound = 1e-6;  // rad, the contract's bound (docs/contracts.md)

double rad(const kh_biped_cfg& c, int64_t q) { return std::ldexp((double)q, -c.angle_frac); }

// Exact reachability (docs/seeds.md) in integers: |l1 - l2| <= lR <= l1 + l2 and lR > 0.
bool reachable(int64_t x, int64_t z, int64_t l1, int64_t l2)
{
    const int64_t q = x * x + z * z;
    return q > 0 && (l1 - l2) * (l1 - l2) <= q && q <= (l1 + l2) * (l1 + l2);
}

struct MaxErr {
    double e[5] = {0, 0, 0, 0, 0};
    std::string where[5];
    uint64_t n[5] = {0, 0, 0, 0, 0};
    void add(int i, double err, const std::string& w)
    {
        err = std::fabs(err);
        n[i]++;
        if (err > e[i]) {
            e[i] = err;
            where[i] = w;
        }
    }
    void print(const char* what) const
    {
        std::printf("[biped] %-34s max |err| rad: th1 %.3e th2 %.3e th5 %.3e th6 %.3e th7 %.3e (n %llu/%llu)\n",
                    what, e[0], e[1], e[2], e[3], e[4], (unsigned long long)n[0], (unsigned long long)n[2]);
    }
    // the contract's 1e-6 rad, and the kernel's own written bound (biped_bounds.h)
    void expect_within(double b, const kh_biped_cfg& c) const
    {
        for (int i = 0; i < 5; i++) {
            EXPECT_LE(e[i], b) << "angle " << i << " at " << where[i];
            EXPECT_LE(e[i], kh::bounds::biped(c, i)) << "written bound, angle " << i << " at " << where[i];
        }
    }
};

std::string at(int64_t x, int64_t y, int64_t z, int64_t l1, int64_t l2)
{
    char b[96];
    std::snprintf(b, sizeof b, "(x %lld, y %lld, z %lld, l1 %lld, l2 %lld)", (long long)x, (long long)y,
                  (long long)z, (long long)l1, (long long)l2);
    return b;
}

// One leg through the model and the reference; checks flags exactly and accumulates errors.
void check_leg(const kh_biped_cfg& c, int64_t x, int64_t y, int64_t z, int64_t l1, int64_t l2, MaxErr& M,
               ld scale = 1)
{
    kh_ik_leg_in in{(int32_t)x, (int32_t)y, (int32_t)z, (int32_t)l1, (int32_t)l2};
    kh_ik_leg_out o;
    const unsigned f = kh_biped_leg(&c, &in, &o);
    const bool reach = reachable(x, z, l1, l2);
    ASSERT_EQ((f & KH_IK_EINTERNAL), 0u) << at(x, y, z, l1, l2);
    ASSERT_EQ(!!(f & KH_IK_FRONT_SINGULAR), y == 0 && z == 0) << at(x, y, z, l1, l2);
    ASSERT_EQ(!!(f & KH_IK_UNREACHABLE), !reach) << at(x, y, z, l1, l2);
    ASSERT_EQ(!!(f & KH_IK_DEGENERATE), reach && (l1 == 0 || l2 == 0)) << at(x, y, z, l1, l2);
    const auto r = kh::ref::biped_leg(x / scale, y / scale, z / scale, l1 / scale, l2 / scale);
    const std::string w = at(x, y, z, l1, l2);
    if (!(f & KH_IK_FRONT_SINGULAR)) {
        ASSERT_TRUE(r.front_defined);
        for (int i = 0; i < 2; i++) M.add(i, (double)(rad(c, o.front[i]) - r.front[i]), w);
    }
    if (!(f & (KH_IK_UNREACHABLE | KH_IK_DEGENERATE))) {
        ASSERT_TRUE(r.side_defined) << w;
        for (int i = 0; i < 3; i++) M.add(2 + i, (double)(rad(c, o.side[i]) - r.side[i]), w);
    }
}

TEST(BipedReference, SideAnglesReproduceTheFootThroughForwardKinematics)
{
    // The 1e-13 below is the reference's round trip in long double with a 64-bit significand
    // (x86) or more (aarch64, riscv64: 113 bits). Where long double is double (32-bit ARM), the
    // reference itself is coarser and the bound does not apply; the cross build's model digests
    // still check the C model there.
    if (std::numeric_limits<ld>::digits < 64)
        GTEST_SKIP() << "long double has " << std::numeric_limits<ld>::digits << "-bit significands here";
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> L(1, 500), U(0, 1);
    ld worst = 0;
    for (int i = 0; i < 200000; i++) {
        const ld l1 = L(g), l2 = L(g);
        const ld lR = std::fabs(l1 - l2) + (l1 + l2 - std::fabs(l1 - l2)) * U(g), phi = 2 * kh::ref::kPi * U(g);
        const ld x = lR * std::sin(phi), z = -lR * std::cos(phi);
        const auto r = kh::ref::biped_leg(x, 1, z, l1, l2);
        ASSERT_TRUE(r.side_defined);
        const auto p = kh::ref::sagittal_fk(r.side[0], r.side[1], l1, l2);
        worst = std::max(worst, std::max(std::fabs(p(0) - x), std::fabs(p(1) - z)) / (l1 + l2));
    }
    std::printf("[biped] reference round trip: max |foot error| / (l1 + l2) = %.3Le\n", worst);
    // the corrected equation (3) reproduces (x, z) to 1e-13 (docs/seeds.md)
    EXPECT_LE(worst, 1e-13L);
}

TEST(BipedReference, FrontAngleSatisfiesItsDefinition)
{
    for (int y = -128; y < 128; y += 7)
        for (int z = -128; z < 128; z += 5) {
            if (y == 0 && z == 0) continue;
            const auto r = kh::ref::biped_leg(3, y, z, 60, 60);
            // theta1 = atan(-z / y): y tan(theta1) = -z, theta1 within [-pi/2, pi/2]
            EXPECT_LE(std::fabs(r.front[0]), kh::ref::kPi / 2 + 1e-18L);
            if (y != 0) EXPECT_NEAR((double)(y * std::tan(r.front[0])), -z, 1e-12);
            EXPECT_NEAR((double)(r.front[0] + r.front[1]), (double)kh::ref::kPi, 1e-15);
        }
}

TEST(BipedBounds, WrittenBoundsAreBelowTheIssuesTarget)
{
    for (int i = 0; i < 5; i++) {
        std::printf("[biped] written bound, angle %d: %.3e rad\n", i, kh::bounds::biped(KH_BIPED_IK8, i));
        EXPECT_LT(kh::bounds::biped(KH_BIPED_IK8, i), kBound);
        EXPECT_LT(kh::bounds::biped(KH_BIPED_IK16, i), kBound);
    }
}

TEST(BipedIk8, SeedExampleInUnitsOf1e7Rad)
{
    const kh_biped_cfg& c = KH_BIPED_IK8;
    kh_ik_leg_in in{18, 55, -63, 60, 60};
    kh_ik_leg_out o;
    ASSERT_EQ(kh_biped_leg(&c, &in, &o), 0u);
    const int64_t t1 = kh_biped_seed_unit(&c, o.front[0]), t2 = kh_biped_seed_unit(&c, o.front[1]);
    std::printf("[biped] seed example x=18 y=55 z=-63: theta1 %lld, theta2 %lld (1e-7 rad); exact "
                "0.853091186091417, 2.288501467498376; the seed's chip 8530863, 22885064\n",
                (long long)t1, (long long)t2);
    EXPECT_NEAR(t1, 8530912, 1);
    EXPECT_NEAR(t2, 22885015, 1);
}

// The sweeps of the 8-bit format, for any configuration of it: each checks flags exactly and
// returns the largest errors per angle.
void side_view(const kh_biped_cfg& c, double b)
{
    const int pairs[][2] = {{64, 64}, {50, 70}, {100, 80}, {120, 127}, {200, 90}};
    for (auto& p : pairs) {
        MaxErr M;
        for (int x = -128; x < 128; x++)
            for (int z = -128; z < 128; z++) check_leg(c, x, 1, z, p[0], p[1], M);
        char name[48];
        std::snprintf(name, sizeof name, "every (x, z), l1 %d l2 %d", p[0], p[1]);
        M.print(name);
        M.expect_within(b, c);
        EXPECT_GT(M.n[2], 1000u) << "reachable points were tested";
    }
}

void front_view(const kh_biped_cfg& c, double b)
{
    MaxErr M;
    for (int y = -128; y < 128; y++)
        for (int z = -128; z < 128; z++) check_leg(c, 5, y, z, 60, 60, M);
    M.print("every (y, z)");
    M.expect_within(b, c);
}

void reach_edges(const kh_biped_cfg& c, double b)
{
    // lR = l1 + l2 and lR = |l1 - l2| exactly (on an axis, or on integer points of the circle), and
    // one LSB inside and outside
    MaxErr M;
    for (int l1 = 1; l1 < 256; l1 += 3)
        for (int l2 = 1; l2 < 256; l2 += 5)
            for (int d : {l1 + l2, std::abs(l1 - l2)})
                for (int dd : {-1, 0, 1}) {
                    const int r = d + dd;
                    if (r <= 0 || r > 127) continue;
                    for (auto [x, z] : {std::pair{0, -r}, std::pair{r, 0}, std::pair{0, r}, std::pair{-r, 0}})
                        check_leg(c, x, 7, z, l1, l2, M);
                    // lattice points exactly on the circle of radius r
                    for (int x = -r; x <= r; x++) {
                        const int zz = r * r - x * x, z = (int)std::lround(std::sqrt((double)zz));
                        if (z * z == zz) check_leg(c, x, 7, -z, l1, l2, M);
                    }
                }
    M.print("|l1 +- l2| = lR and +-1");
    M.expect_within(b, c);
}

void random_legs(const kh_biped_cfg& c, double b, int n)
{
    std::mt19937_64 g(2026);
    MaxErr M;
    for (int i = 0; i < n; i++) {
        kh_ik_leg_in in[2];
        for (auto& l : in) {
            l.x = (int)(g() % 256) - 128;
            l.y = (int)(g() % 256) - 128;
            l.z = (int)(g() % 256) - 128;
            l.l1 = (int)(g() % 256);
            l.l2 = (int)(g() % 256);
        }
        kh_ik_leg_out o[2];
        kh_biped_ik(&c, in, o);
        for (int k = 0; k < 2; k++) {  // the pair must equal the single-leg results
            kh_ik_leg_out s;
            kh_biped_leg(&c, &in[k], &s);
            ASSERT_EQ(s.flags, o[k].flags);
            ASSERT_TRUE(std::equal(s.side, s.side + 3, o[k].side));
            check_leg(c, in[k].x, in[k].y, in[k].z, in[k].l1, in[k].l2, M);
        }
    }
    M.print("random inputs, both legs");
    M.expect_within(b, c);
}

TEST(BipedIk8, ExhaustiveSideViewForFiveLegPairsWithin1e6Rad) { side_view(KH_BIPED_IK8, kBound); }
TEST(BipedIk8, ExhaustiveFrontViewWithin1e6Rad) { front_view(KH_BIPED_IK8, kBound); }
TEST(BipedIk8, FullExtensionAndFullFoldNeighbourhoods) { reach_edges(KH_BIPED_IK8, kBound); }
TEST(BipedIk8, RandomFullInputsBothLegsWithin1e6Rad) { random_legs(KH_BIPED_IK8, kBound, 1000000); }

// ik8s: the seed's format at the seed's accuracy. Its written bound per angle lies within the
// seed's Table 1 (absolute maximum errors of its chip: theta1 2.45e-6, theta2 5.63e-6, theta5
// 7.79e-4, theta6 7.54e-4, theta7 1.13e-5 rad), and the measured errors within the written bound
// (expect_within checks both; the looser seed figure is the b it gets).
constexpr double kSeedTable1[5] = {2.45e-6, 5.63e-6, 7.79e-4, 7.54e-4, 1.13e-5};

TEST(BipedIk8s, WrittenBoundsWithinTheSeedsTable1)
{
    for (int i = 0; i < 5; i++) {
        std::printf("[biped] ik8s written bound, angle %d: %.3e rad (seed Table 1: %.3g)\n", i,
                    kh::bounds::biped(KH_BIPED_IK8S, i), kSeedTable1[i]);
        EXPECT_LE(kh::bounds::biped(KH_BIPED_IK8S, i), kSeedTable1[i]);
    }
}

TEST(BipedIk8s, ExhaustiveSideViewWithinTheWrittenBound) { side_view(KH_BIPED_IK8S, kSeedTable1[2]); }
TEST(BipedIk8s, ExhaustiveFrontViewWithinTheWrittenBound) { front_view(KH_BIPED_IK8S, kSeedTable1[1]); }
TEST(BipedIk8s, ReachEdgesWithinTheWrittenBound) { reach_edges(KH_BIPED_IK8S, kSeedTable1[2]); }
TEST(BipedIk8s, RandomInputsWithinTheWrittenBound) { random_legs(KH_BIPED_IK8S, kSeedTable1[2], 300000); }

TEST(BipedIk8, InputsOutsideTheFormatAreOutOfRangeNeverWrapped)
{
    const kh_biped_cfg& c = KH_BIPED_IK8;
    const kh_ik_leg_in bad[] = {{128, 0, -50, 60, 60}, {0, -129, -50, 60, 60}, {0, 0, 128, 60, 60},
                                {10, 10, -50, 256, 60}, {10, 10, -50, 60, -1}};
    for (const auto& in : bad) {
        kh_ik_leg_out o;
        EXPECT_EQ(kh_biped_leg(&c, &in, &o), KH_IK_OUT_OF_RANGE);
        EXPECT_EQ(o.front[0], 0);
        EXPECT_EQ(o.side[0], 0);
    }
}

TEST(BipedIk16, RandomMillimetreRobotsWithin1e6Rad)
{
    // Q11.4 foot positions and Q12.4 lengths: legs of 50..2000 mm with the foot anywhere in reach
    const kh_biped_cfg& c = KH_BIPED_IK16;
    std::mt19937_64 g(16);
    std::uniform_real_distribution<double> L(50, 1000), U(0, 1);
    MaxErr M;
    for (int i = 0; i < 300000; i++) {
        const int64_t l1 = std::llround(L(g) * 16), l2 = std::llround(L(g) * 16);
        const double lR = std::fabs((double)(l1 - l2)) + (double)(l1 + l2 - std::llabs(l1 - l2)) * U(g);
        const double phi = 2 * M_PI * U(g);
        const int64_t x = std::clamp<int64_t>(std::llround(lR * std::sin(phi)), -32768, 32767);
        const int64_t z = std::clamp<int64_t>(std::llround(-lR * std::cos(phi)), -32768, 32767);
        const int64_t y = (int64_t)(g() % 65536) - 32768;
        check_leg(c, x, y, z, l1, l2, M, 16);
    }
    M.print("ik16, 3e5 random mm robots");
    M.expect_within(kBound, c);
}

}  // namespace
