#include "evmc/physics/loop_force.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc::physics;

TEST(Elliptic, AgmMatchesHighPrecisionValues)
{
    // K(k), E(k) by mpmath at 30 digits (mp.ellipk / mp.ellipe take the parameter m = k^2). At
    // k = 0.999999 the double nearest k is itself 1e-17 off, which moves K by ~1e-12.
    struct Ref {
        double k, K, E, tol;
    };
    const Ref refs[] = {
        {0.1, 1.5747455615173559527, 1.5668619420216682912, 4e-15},
        {0.5, 1.6857503548125960429, 1.4674622093394271555, 4e-15},
        {0.9, 2.2805491384227702046, 1.1716970527816141412, 4e-15},
        {0.99, 3.356600523361192376, 1.028475809028804001, 4e-15},
        {0.999999, 7.947479773562344765, 1.0000074474777241924, 2e-12},
    };
    for (const Ref& r : refs) {
        const EllipticKE ke = ellipticKE(r.k);
        EXPECT_NEAR(ke.K, r.K, r.tol * r.K) << "k=" << r.k;
        EXPECT_NEAR(ke.E, r.E, r.tol * r.E) << "k=" << r.k;
    }
    EXPECT_DOUBLE_EQ(ellipticKE(0).K, kPi / 2);
    EXPECT_DOUBLE_EQ(ellipticKE(0).E, kPi / 2);
}

TEST(Elliptic, AgmAgreesWithTheStandardLibrary)
{
    // libstdc++'s comp_ellint_2 drifts to ~1e-13 near k = 1 (checked against mpmath above), so
    // this comparison is looser there.
    for (double k = 0; k < 0.99995; k += 0.0137) {
        const EllipticKE ke = ellipticKE(k);
        EXPECT_NEAR(ke.K, std::comp_ellint_1(k), 1e-14 * std::comp_ellint_1(k)) << "k=" << k;
        EXPECT_NEAR(ke.E, std::comp_ellint_2(k), k < 0.9 ? 1e-14 : 1e-12) << "k=" << k;
    }
}
