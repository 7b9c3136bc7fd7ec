#include "evmc/physics/core_model.h"
#include "evmc/physics/force_model.h"
#include "evmc/physics/loop_force.h"
#include "evmc/physics/solenoid_field.h"
#include "evmc/physics/vec3.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc::physics;

TEST(SolenoidField, BulirschCelGivesTheCompleteEllipticIntegrals)
{
    for (double k : {0.05, 0.3, 0.7, 0.95, 0.999}) {
        const double kc = std::sqrt(1 - k * k);
        const EllipticKE ke = ellipticKE(k); // the AGM of loop_force.h, an independent code path
        EXPECT_NEAR(bulirschCel(kc, 1, 1, 1), ke.K, 1e-13 * ke.K) << k;
        EXPECT_NEAR(bulirschCel(kc, 1, 1, kc * kc), ke.E, 1e-13 * ke.E) << k;
    }
}

TEST(SolenoidField, SheetEqualsManyLoopsInsideAndOutside)
{
    const double a = 2e-3, half = 5e-3, k = 1000; // A/m
    const int n = 20000;
    for (const auto& [rho, z] : {std::pair{0.0, 1e-3}, {1.2e-3, 3e-3}, {1.9e-3, -4.9e-3}, {3e-3, 2e-3}, {5e-3, 9e-3}}) {
        double bz = 0, br = 0;
        for (int i = 0; i < n; ++i) {
            const double zi = -half + 2 * half * (i + 0.5) / n;
            const FieldRZ f = loopField(a, k * 2 * half / n, rho, z - zi);
            bz += f.b_z;
            br += f.b_rho;
        }
        const SheetField s = sheetField(a, half, k, rho, z);
        EXPECT_NEAR(s.b_z_T, bz, 1e-6 * std::fabs(bz) + 1e-15) << rho << " " << z;
        EXPECT_NEAR(s.b_rho_T, br, 1e-6 * std::fabs(bz) + 1e-15) << rho << " " << z;
    }
    // On the axis: mu0 K / 2 (cos theta1 - cos theta2); deep inside a long sheet: mu0 K.
    const double z = 1e-3;
    const double axis = 0.5 * kMu0 * k * ((z + half) / std::hypot(z + half, a) - (z - half) / std::hypot(z - half, a));
    EXPECT_NEAR(sheetField(a, half, k, 0, z).b_z_T, axis, 1e-13 * axis);
    EXPECT_NEAR(sheetField(a, 1.0, k, 0.5 * a, 0).b_z_T, kMu0 * k, 1e-5 * kMu0 * k);
}

namespace {

// Nagaoka's coefficient of a thin solenoid of diameter d and length l by Lorenz's formula
// (Rosa & Grover, Bull. Bureau of Standards 8, 1912): k_N = 4 / (3 pi k') [(k'^2 / k^2)(K - E) + E - k],
// k = d / sqrt(d^2 + l^2). The solenoid's mean axial field over its cross-section and length is k_N
// times the infinite one's, so a uniformly magnetized cylinder's magnetometric factor is 1 - k_N.
double nagaoka(double d, double l)
{
    const double k = d / std::hypot(d, l), kp = l / std::hypot(d, l);
    const EllipticKE ke = ellipticKE(k);
    return 4 / (3 * kPi * kp) * (kp * kp / (k * k) * (ke.K - ke.E) + ke.E - k);
}

} // namespace

TEST(CoreModel, CylinderDemagnetizingFactorIsOneMinusNagaoka)
{
    EXPECT_NEAR(nagaoka(1, 1), 0.6884, 1e-4); // the tabulated value for d / l = 1
    for (double ratio : {0.5, 1.0, 4.0, 17.08}) {
        const double r = 1e-3, l = 2 * r * ratio;
        EXPECT_NEAR(cylinderDemagnetizingFactor(r, l), 1 - nagaoka(2 * r, l), 2e-4) << ratio;
    }
    // The paper's rod: 0.0244, almost three times the prolate spheroid's 0.0087.
    const PhysicalCore core{CoilSpec{}};
    EXPECT_NEAR(core.demagnetizing_factor, 0.0244, 2e-4);
    EXPECT_NEAR(demagnetizingFactor(17.08), 0.0087, 0.0002);
    EXPECT_DOUBLE_EQ(demagnetizingFactor(1.0), 1.0 / 3.0);
}

TEST(CoreModel, FerriteCurvePassesTheDatasheetPointAndSaturates)
{
    const FerriteCurve f;
    EXPECT_NEAR(kMu0 * (f.h_ref_A_m + f.magnetization_A_m(f.h_ref_A_m)), f.b_ref_T, 1e-9);
    // Linear with the initial permeability at small fields.
    EXPECT_NEAR(f.magnetization_A_m(0.1) / 0.1, f.mu_initial - 1, 1e-3 * f.mu_initial);
    const double ms = f.saturation_A_m();
    EXPECT_GT(ms, f.b_ref_T / kMu0 - f.h_ref_A_m);
    EXPECT_LT(ms, 1.01 * f.b_ref_T / kMu0);
    EXPECT_NEAR(f.magnetization_A_m(1e5), ms, 1e-9 * ms);
    EXPECT_NEAR(f.magnetization_A_m(-1e5), -ms, 1e-9 * ms);
}

TEST(CoreModel, RealWindingIsThreeLayersOf34AwgOverTheRod)
{
    const CoilSpec w = realWinding(CoilSpec{});
    const CoilDerived d = derive(w);
    EXPECT_EQ(w.layers, 3); // 315 insulated 34 AWG turns fit on 55.5 mm: 800 turns need 3 layers
    EXPECT_EQ(d.turns_per_layer, 267);
    EXPECT_NEAR(d.winding_length_m, 55.5e-3, 1e-12);
    EXPECT_GE(d.pitch_m, d.wire_outer_diameter_m);
    EXPECT_NEAR(d.wire_outer_diameter_m, 0.176e-3, 0.002e-3);
    EXPECT_NEAR(d.outer_radius_m, 1.625e-3 + 3 * d.wire_outer_diameter_m, 1e-12);
    EXPECT_TRUE(warnings(w).empty());
}

TEST(CoreModel, LongSolenoidLimitOfTheWindingField)
{
    // A long thin winding: the field it makes in its rod, averaged, tends to N I / l.
    CoilSpec c;
    c.core_radius_m = 0.5e-3;
    c.core_length_m = 300e-3;
    c.turns = 1000;
    EXPECT_NEAR(windingFieldOnRod_A_m_per_A(realWinding(c)), c.turns / c.core_length_m,
                0.01 * c.turns / c.core_length_m);
    // The paper's coil: 3 % below the long-solenoid value by its ends.
    const MagnetizedCorePair paper(CoilSpec{}, Arrangement::CubeEdge, 0.5e-3);
    EXPECT_NEAR(paper.h_own_per_A / (800 / 55.5e-3), 0.97, 0.01);
}

namespace {

// The uniformly magnetized rod (one slice).
const MagnetizedCorePair& edgeAtHalfMillimetre()
{
    static const MagnetizedCorePair p(CoilSpec{}, Arrangement::CubeEdge, 0.5e-3, {}, 1);
    return p;
}

} // namespace

TEST(CoreModel, LinearRegimeMatchesTheClosedForm)
{
    // Small currents: M = chi H_drive / (1 + chi (N - g)), the demagnetized linear rod.
    const MagnetizedCorePair& p = edgeAtHalfMillimetre();
    const double chi = p.ferrite.mu_initial - 1, i = 1e-3;
    const double expected = chi * i * (p.h_own_per_A + p.h_other_winding_per_A) /
                            (1 + chi * (p.demagnetizing_factor - p.h_other_rod_per_M));
    EXPECT_NEAR(p.magnetization_A_m(i), expected, 1e-6 * expected);
    // The other electromagnet side by side, like polarity, weakens the rod's field a little.
    EXPECT_LT(p.h_other_winding_per_A, 0);
    EXPECT_LT(p.h_other_rod_per_M, 0);
    // No core (mu_i = 1): the force is the real winding's air-core force.
    CoilSpec air;
    air.core_mu_initial = 1;
    for (int slices : {1, 133}) { // the uniform rod and the default graded one
        const MagnetizedCorePair a(air, Arrangement::CubeEdge, 0.5e-3, {}, slices);
        EXPECT_NEAR(a.magnetization_A_m(1.2), 0, 1e-6) << slices << " slices";
        EXPECT_NEAR(a.separation_N(1.2), 1.44 * dot(a.f_ww_N, a.pair.separationDirection()), 1e-12)
            << slices << " slices";
    }
}

TEST(CoreModel, SaturationBendsTheForceDownAtHalfAMillimetre)
{
    const MagnetizedCorePair& p = edgeAtHalfMillimetre();
    const double ms = p.ferrite.saturation_A_m();
    // Magnetization rises monotonically to Ms; the force per ampere squared falls.
    double m_prev = 0, per_i2_prev = 1e300;
    for (double i = 0.05; i <= 1.2001; i += 0.05) {
        const double m = p.magnetization_A_m(i), per_i2 = p.separation_N(i) / (i * i);
        EXPECT_GE(m, m_prev) << i;
        EXPECT_LT(per_i2, per_i2_prev * (1 + 1e-12)) << i;
        m_prev = m, per_i2_prev = per_i2;
    }
    EXPECT_GT(p.magnetization_A_m(1.2), 0.999 * ms);
    EXPECT_LT(p.magnetization_A_m(0.5), 0.7 * ms); // not saturated at half the current
    // Concave down across the onset of saturation (a quadratic law would give F(1.2) = 4 F(0.6));
    // once saturated, M is fixed and the force grows only through the windings' own currents.
    EXPECT_LT(p.separation_N(1.2) - 2 * p.separation_N(0.9) + p.separation_N(0.6), 0);
    EXPECT_LT(p.separation_N(1.0) - 2 * p.separation_N(0.85) + p.separation_N(0.7), 0);
    EXPECT_LT(p.separation_N(1.2), 2.5 * p.separation_N(0.6));
    // Like polarities side by side repel; end to end they attract.
    EXPECT_GT(p.separation_N(1.2), 0);
    EXPECT_LT(MagnetizedCorePair(CoilSpec{}, Arrangement::Coaxial, 0.5e-3, {}, 1).separation_N(1.2), 0);
}

TEST(CoreModel, LoopStacksEqualTheLoopMethodWithoutAxialCurrent)
{
    const CoilSpec w = realWinding(CoilSpec{});
    const PairGeometry pair = makePair(Arrangement::CubeEdge, w, 1e-3, 1.0);
    LoopOptions o;
    o.include_axial_current = false;
    const CoilDerived d = derive(w);
    std::vector<LoopStack> stacks;
    for (int k = 0; k < d.layers; ++k)
        stacks.push_back(
            {d.layerRadius_m(k), -0.5 * d.turnsInLayer(k) * d.pitch_m + 0.5 * d.pitch_m, d.pitch_m, d.turnsInLayer(k)});
    const Vec3 a = loopMethodForce(pair, o).force_on_2_N;
    const Vec3 b = loopStacksForce(stacks, pair.pose1, 1.0, stacks, pair.pose2, 1.0, o).force_on_2_N;
    EXPECT_NEAR(b.x, a.x, 1e-12 * std::fabs(a.x));
}

TEST(CoreModel, ForceModelPhysicalCoreUsesTheMagnetizedPair)
{
    ForceModelOptions o;
    o.core = CoreKind::Physical;
    o.core_slices = 1;
    const ForceModel m(CoilSpec{}, Arrangement::CubeEdge, o);
    const MagnetizedCorePair& p = edgeAtHalfMillimetre();
    EXPECT_NEAR(m.at(0.5e-3, 1.2).separation_N, p.separation_N(1.2), 1e-12);
    const auto forces = m.forcesAt(0.5e-3, {0.3, 1.2});
    EXPECT_NEAR(forces[1].x, p.force_N(1.2).x, 1e-12);
    EXPECT_TRUE(m.check(0.5e-3).empty());
}
