#include "evmc/physics/ampere.h"
#include "evmc/physics/force_model.h"
#include "evmc/physics/loop_method.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc::physics;

namespace {

// A short coil with the paper's cross-section, so the tests stay fast.
CoilSpec shortCoil(int turns = 20)
{
    CoilSpec c;
    c.turns = turns;
    c.core_length_m = turns * 55.5e-3 / 800; // the paper's pitch
    return c;
}

Elements elementsOf(const PairGeometry& p, int which, long d, FilamentShape shape)
{
    return discretize(which == 1 ? p.coil1 : p.coil2, which == 1 ? p.pose1 : p.pose2, d, shape).elements;
}

} // namespace

TEST(Ampere, VectorizedKernelEqualsTheScalarLoop)
{
    const PairGeometry p = cubeEdgePair(shortCoil(), 0.5e-3, 1.2);
    const Elements a = elementsOf(p, 1, 397, FilamentShape::Helix), b = elementsOf(p, 2, 411, FilamentShape::Helix);
    const Vec3 scalar = ampereSumScalar(b, a);
    for (int threads : {1, 2, 3}) {
        const Vec3 fast = ampereSum(b, a, threads);
        EXPECT_NEAR(fast.x, scalar.x, 1e-12 * std::fabs(scalar.x)) << threads << " threads";
        EXPECT_NEAR(fast.y, scalar.y, 1e-12 * std::fabs(scalar.x));
        EXPECT_NEAR(fast.z, scalar.z, 1e-12 * std::fabs(scalar.x));
    }
}

TEST(Ampere, NewtonsThirdLawHoldsAsTheElementsShrink)
{
    // The discrete Grassmann sum obeys F12 = -F21 only in the limit; the mismatch must shrink.
    const PairGeometry p = cubeEdgePair(shortCoil(), 1e-3, 1.0);
    double previous = 1e300;
    for (long per_turn : {10, 40, 160}) {
        const Elements a = elementsOf(p, 1, per_turn * 20, FilamentShape::Helix), b = elementsOf(p, 2, per_turn * 20, FilamentShape::Helix);
        const Vec3 on2 = ampereSum(b, a), on1 = ampereSum(a, b);
        const double mismatch = norm(on2 + on1) / norm(on2);
        EXPECT_LT(mismatch, previous);
        previous = mismatch;
    }
    EXPECT_LT(previous, 1e-3);
}

TEST(Ampere, ComponentsThatVanishBySymmetryDo)
{
    // Loop filaments side by side: only the separation component survives.
    const PairGeometry edge = cubeEdgePair(shortCoil(), 0.5e-3, 1.0);
    AmpereOptions o;
    o.elements_per_coil = 20 * 24;
    o.shape = FilamentShape::Loops;
    const Vec3 f = ampereForce(edge, o).force_on_2_N;
    EXPECT_GT(f.x, 0) << "like polarities side by side repel";
    EXPECT_LT(std::fabs(f.y), 1e-9 * f.x);
    EXPECT_LT(std::fabs(f.z), 1e-9 * f.x);
    // End to end: only the axial component, and like polarities attract.
    const Vec3 g = ampereForce(coaxialPair(shortCoil(), 1e-3, 1.0), o).force_on_2_N;
    EXPECT_LT(g.z, 0);
    EXPECT_LT(std::hypot(g.x, g.y), 1e-9 * std::fabs(g.z));
    // Unlike polarities: the same force reversed.
    PairGeometry unlike = edge;
    unlike.current2_A = -1.0;
    const Vec3 h = ampereForce(unlike, o).force_on_2_N;
    EXPECT_NEAR(h.x, -f.x, 1e-12 * f.x);
}

TEST(Ampere, ConvergesMonotonicallyToTheLoopMethod)
{
    for (double gap : {0.5e-3, 5e-3}) {
        const PairGeometry p = cubeEdgePair(shortCoil(), gap, 1.2);
        for (FilamentShape shape : {FilamentShape::Loops, FilamentShape::Helix}) {
            LoopOptions lo;
            lo.include_axial_current = shape == FilamentShape::Helix;
            const double reference = loopMethodForce(p, lo).force_on_2_N.x;
            double previous = 1e300;
            for (long per_turn : {10, 20, 40, 80, 160}) {
                AmpereOptions o;
                o.elements_per_coil = per_turn * 20;
                o.shape = shape;
                const double err = std::fabs(ampereForce(p, o).force_on_2_N.x / reference - 1);
                EXPECT_LT(err, previous) << "gap " << gap << " per turn " << per_turn;
                previous = err;
            }
            EXPECT_LT(previous, 2e-3) << "160 elements per turn, gap " << gap;
        }
    }
}

TEST(Ampere, RejectsImpossibleDiscretizations)
{
    const CoilSpec c = shortCoil();
    EXPECT_TRUE(discretize(c, {}, 2, FilamentShape::Helix).error.has_value());
    EXPECT_TRUE(discretize(c, {}, 20 * 10 + 1, FilamentShape::Loops).error.has_value());
    EXPECT_FALSE(discretize(c, {}, 20 * 10 + 1, FilamentShape::Helix).error.has_value());
}

TEST(LoopMethod, SymmetryShortcutEqualsEveryTurnPair)
{
    CoilSpec c = shortCoil(12);
    c.layers = 3; // 4 turns per layer, alternating direction
    for (const PairGeometry& p : {cubeEdgePair(c, 0.7e-3, 1.0), coaxialPair(c, 0.7e-3, 1.0)}) {
        LoopOptions fast, slow;
        slow.use_symmetry = false;
        const Vec3 a = loopMethodForce(p, fast).force_on_2_N, b = loopMethodForce(p, slow).force_on_2_N;
        EXPECT_LE(norm(a - b), 1e-10 * norm(b));
    }
    // The paper's coil: 800 x 800 turn pairs reduce to the distinct axial offsets.
    const LoopResult r = loopMethodForce(cubeEdgePair(CoilSpec{}, 1e-3, 1.2));
    EXPECT_EQ(r.loop_pairs_evaluated, 800);
}

TEST(LoopMethod, NewtonsThirdLawAndSymmetryForWholeCoils)
{
    CoilSpec c = shortCoil(30);
    for (const PairGeometry& p : {cubeEdgePair(c, 0.8e-3, 1.1), coaxialPair(c, 0.8e-3, 1.1)}) {
        PairGeometry swapped = p;
        std::swap(swapped.pose1, swapped.pose2);
        const Vec3 on2 = loopMethodForce(p).force_on_2_N, on1 = loopMethodForce(swapped).force_on_2_N;
        EXPECT_LE(norm(on2 + on1), 1e-10 * norm(on2));
    }
    // Side by side only the separation component survives; end to end only the axial one.
    const Vec3 edge = loopMethodForce(cubeEdgePair(c, 0.8e-3, 1.1)).force_on_2_N;
    EXPECT_GT(edge.x, 0);
    EXPECT_LE(std::hypot(edge.y, edge.z), 1e-12 * edge.x);
    const Vec3 coax = loopMethodForce(coaxialPair(c, 0.8e-3, 1.1)).force_on_2_N;
    EXPECT_LT(coax.z, 0);
    EXPECT_LE(std::hypot(coax.x, coax.y), 1e-12 * std::fabs(coax.z));
    // A tilted, displaced coil (every turn pair): still F12 = -F21 for the closed loops. (The
    // helix's open axial currents at an angle need not obey it: Grassmann's force between open
    // segments is not antisymmetric, in the Ampere sum as here.)
    PairGeometry tilted = cubeEdgePair(shortCoil(6), 3e-3, 1.0);
    tilted.arrangement = Arrangement::Custom;
    tilted.pose2.axis = normalized(Vec3{0.3, 0, 1});
    tilted.pose2.reference = normalized(cross(Vec3{0, 1, 0}, tilted.pose2.axis));
    ASSERT_TRUE(validate(tilted).empty());
    PairGeometry back = tilted;
    std::swap(back.pose1, back.pose2);
    LoopOptions closed;
    closed.include_axial_current = false;
    const Vec3 t2 = loopMethodForce(tilted, closed).force_on_2_N, t1 = loopMethodForce(back, closed).force_on_2_N;
    EXPECT_LE(norm(t2 + t1), 1e-8 * norm(t2));
}
