// The loop formulas against a direct numerical double integral of Ampere's law over the two exact
// circles (trapezoidal rule, which converges geometrically for smooth periodic integrands).
#include "evmc/physics/loop_force.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc::physics;

namespace {

Vec3 directForce(const Loop& src, const Loop& tgt, int n)
{
    const Vec3 su = anyPerpendicular(src.normal), sv = cross(src.normal, su);
    const Vec3 tu = anyPerpendicular(tgt.normal), tv = cross(tgt.normal, tu);
    std::vector<Vec3> sp(n), sl(n);
    for (int j = 0; j < n; ++j) {
        const double phi = 2 * kPi * j / n;
        sp[j] = src.center + (su * std::cos(phi) + sv * std::sin(phi)) * src.radius_m;
        sl[j] = (sv * std::cos(phi) - su * std::sin(phi)) * (src.radius_m * 2 * kPi / n);
    }
    Vec3 f;
    for (int i = 0; i < n; ++i) {
        const double phi = 2 * kPi * i / n;
        const Vec3 p = tgt.center + (tu * std::cos(phi) + tv * std::sin(phi)) * tgt.radius_m;
        const Vec3 dl = (tv * std::cos(phi) - tu * std::sin(phi)) * (tgt.radius_m * 2 * kPi / n);
        Vec3 acc;
        for (int j = 0; j < n; ++j) {
            const Vec3 r = p - sp[j];
            const double rn = norm(r);
            acc += cross(dl, cross(sl[j], r)) / (rn * rn * rn);
        }
        f += acc;
    }
    return f * (kMu0 / (4 * kPi) * src.current_A * tgt.current_A);
}

void expectClose(const Vec3& a, const Vec3& b, double rel)
{
    const double scale = std::max(norm(a), norm(b));
    EXPECT_LE(norm(a - b), rel * scale) << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", " << b.y
                                        << ", " << b.z << ")";
}

constexpr double kA = 1.715e-3; // the paper's coil's filament radius

} // namespace

TEST(LoopForce, CoaxialClosedFormMatchesDirectIntegration)
{
    for (double z : {0.3e-3, 2e-3, 10e-3}) {
        for (double b : {kA, 0.6 * kA}) {
            const Loop src{{0, 0, 0}, {0, 0, 1}, kA, 1.2};
            const Loop tgt{{0, 0, z}, {0, 0, 1}, b, 1.2};
            const Vec3 closed = coaxialLoopForce(kA, b, z, 1.2, 1.2);
            expectClose(closed, directForce(src, tgt, 1500), 1e-6);
            EXPECT_LT(closed.z, 0) << "co-directional coaxial loops attract";
        }
    }
}

TEST(LoopForce, LaterallyDisplacedMatchesDirectIntegration)
{
    const double axis_distance = 2 * 1.80116e-3 + 0.5e-3; // the paper's coils side by side, 0.5 mm gap
    for (double dz : {0.0, 0.2e-3, 3e-3}) {
        const Loop src{{0, 0, 0}, {0, 0, 1}, kA, 1.0};
        const Loop tgt{{axis_distance, 0, dz}, {0, 0, 1}, kA, 1.0};
        expectClose(loopPairForce(src, tgt), directForce(src, tgt, 1500), 1e-6);
    }
    // Lateral and axial offset with a tilted, smaller target.
    const Loop src{{0, 0, 0}, {0, 0, 1}, kA, 1.0};
    const Loop tgt{{1.1e-3, 0.7e-3, 1.5e-3}, normalized(Vec3{0.3, -0.2, 1}), 0.8e-3, -0.7};
    expectClose(loopPairForce(src, tgt), directForce(src, tgt, 1500), 1e-6);
}

TEST(LoopForce, NewtonsThirdLaw)
{
    const Loop a{{0, 0, 0}, {0, 0, 1}, kA, 1.0};
    const Loop b{{4.1e-3, 0.3e-3, 0.9e-3}, normalized(Vec3{0.1, 0, 1}), 1.2e-3, 0.8};
    expectClose(loopPairForce(a, b), -loopPairForce(b, a), 1e-10);
    const Loop c{{0, 0, 2e-3}, {0, 0, 1}, 1.0e-3, 0.8};
    expectClose(loopPairForce(a, c), -loopPairForce(c, a), 1e-12);
}

TEST(LoopForce, ComponentsThatVanishBySymmetryDo)
{
    // Coplanar side by side: no force along the axis, none sideways.
    const Loop a{{0, 0, 0}, {0, 0, 1}, kA, 1.0};
    const Loop b{{4.1e-3, 0, 0}, {0, 0, 1}, kA, 1.0};
    const Vec3 f = loopPairForce(a, b);
    EXPECT_GT(f.x, 0) << "co-directional side-by-side coplanar loops repel";
    EXPECT_LT(std::fabs(f.y), 1e-12 * f.x);
    EXPECT_LT(std::fabs(f.z), 1e-12 * f.x);
    // Coaxial: nothing sideways.
    const Vec3 g = loopPairForce(a, Loop{{0, 0, 3e-3}, {0, 0, 1}, kA, 1.0});
    EXPECT_EQ(g.x, 0);
    EXPECT_EQ(g.y, 0);
    // The field on the axis is the textbook one.
    const double z = 2e-3;
    EXPECT_NEAR(loopField(a, {0, 0, z}).z, kMu0 * kA * kA / (2 * std::pow(kA * kA + z * z, 1.5)), 1e-15);
}

TEST(LoopForce, FarCoaxialLoopsApproachTheDipoleForce)
{
    // F = 3 mu0 m1 m2 / (2 pi z^4), m = I pi a^2; the next term is O((a/z)^2).
    for (double ratio : {30.0, 50.0}) {
        const double z = ratio * kA;
        const double m = 1.0 * kPi * kA * kA;
        const double dipole = 3 * kMu0 * m * m / (2 * kPi * std::pow(z, 4));
        const double f = -coaxialLoopForce(kA, kA, z, 1.0, 1.0).z;
        EXPECT_NEAR(f / dipole, 1.0, 0.01) << "z/a = " << ratio;
    }
    // Side by side in one plane: F = 3 mu0 m1 m2 / (4 pi d^4), repulsive.
    const double d = 40 * kA, m = kPi * kA * kA;
    const Vec3 f = loopPairForce(Loop{{0, 0, 0}, {0, 0, 1}, kA, 1.0}, Loop{{d, 0, 0}, {0, 0, 1}, kA, 1.0});
    EXPECT_NEAR(f.x / (3 * kMu0 * m * m / (4 * kPi * std::pow(d, 4))), 1.0, 0.01);
}
