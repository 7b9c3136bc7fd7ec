#include "evmc/physics/ampere.h"
#include "evmc/physics/force_model.h"
#include "evmc/physics/loop_method.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

TEST(Ampere, KernelEqualsTheScalarLoopAcrossTileBoundaries)
{
    // The kernel visits source elements in tiles of 512: sizes just below, at and above one and
    // several tiles, on both sides of the sum.
    const PairGeometry p = cubeEdgePair(shortCoil(60), 0.5e-3, 1.2);
    for (long ns : {511L, 512L, 513L, 1024L, 1031L, 1543L}) {
        const long nt = ns == 1031 ? 517 : 1029;
        const Elements a = elementsOf(p, 1, ns, FilamentShape::Helix), b = elementsOf(p, 2, nt, FilamentShape::Helix);
        const Vec3 scalar = ampereSumScalar(b, a);
        for (int threads : {1, 2}) {
            const Vec3 fast = ampereSum(b, a, threads);
            EXPECT_LE(norm(fast - scalar), 1e-12 * norm(scalar))
                << ns << " source, " << nt << " target elements, " << threads << " threads";
        }
    }
}

namespace {

struct PeriodicCase {
    const char* name;
    PairGeometry pair;
    long elements;
    FilamentShape shape;
    double phase_rad;
    bool half_turn = false; // symmetric side by side: the half-turn shortcut must apply
};

Discretization discretized(const PairGeometry& p, int which, long d, FilamentShape shape, double phase = 0)
{
    CoilPose pose = which == 1 ? p.pose1 : p.pose2;
    if (phase != 0) pose.reference = Vec3{std::cos(phase), std::sin(phase), 0};
    return discretize(which == 1 ? p.coil1 : p.coil2, pose, d, shape);
}

// Every pair in long double: an oracle whose own rounding (1e-19 per term) is far below the
// 1e-12 compared against. (The plain double loop accumulates up to 2e-12 relative over 1.4 M
// terms with cancellation, as much as the difference under test.)
Vec3 directLongDouble(const Elements& t, const Elements& s)
{
    long double fx = 0, fy = 0, fz = 0;
    for (std::size_t p = 0; p < t.size(); ++p)
        for (std::size_t q = 0; q < s.size(); ++q) {
            const long double rx = (long double)t.x[p] - s.x[q], ry = (long double)t.y[p] - s.y[q],
                              rz = (long double)t.z[p] - s.z[q];
            const long double r2 = rx * rx + ry * ry + rz * rz, inv3 = 1 / (r2 * std::sqrt(r2));
            const long double lp_r = t.dx[p] * rx + t.dy[p] * ry + t.dz[p] * rz;
            const long double lp_lq =
                (long double)t.dx[p] * s.dx[q] + (long double)t.dy[p] * s.dy[q] + (long double)t.dz[p] * s.dz[q];
            fx += (s.dx[q] * lp_r - rx * lp_lq) * inv3;
            fy += (s.dy[q] * lp_r - ry * lp_lq) * inv3;
            fz += (s.dz[q] * lp_r - rz * lp_lq) * inv3;
        }
    return {double(fx), double(fy), double(fz)};
}

} // namespace

TEST(Ampere, PeriodicSumEqualsTheDirectSum)
{
    CoilSpec wound = shortCoil(60);
    wound.layers = 3; // alternating axial directions: both signs of the shift
    CoilSpec uneven = shortCoil(61);
    uneven.layers = 3; // 21, 21, 19 turns: runs of different lengths
    const std::vector<PeriodicCase> cases = {
        {"edge, 10 per turn", cubeEdgePair(shortCoil(60), 0.5e-3, 1.2), 600, FilamentShape::Helix, 0, true},
        {"coaxial, 10 per turn", coaxialPair(shortCoil(60), 0.5e-3, 1.2), 600, FilamentShape::Helix, 0},
        {"edge, 10 per turn, phase 1.1", cubeEdgePair(shortCoil(60), 0.5e-3, 1.2), 600, FilamentShape::Helix, 1.1},
        // Phases without the half-turn at other elements per turn: every distinct class is summed.
        {"edge, 7 per turn, phase 2", cubeEdgePair(shortCoil(80), 0.5e-3, 1.2), 560, FilamentShape::Helix, 2.0},
        {"edge, 37 per turn, phase 0.4", cubeEdgePair(shortCoil(31), 0.5e-3, 1.2), 1147, FilamentShape::Helix, 0.4},
        {"edge, 100 per turn, phase 0.9", cubeEdgePair(shortCoil(12), 0.5e-3, 1.2), 1200, FilamentShape::Helix, 0.9},
        {"coaxial, 7 per turn, phase 1.3", coaxialPair(shortCoil(80), 1e-3, 1.2), 560, FilamentShape::Helix, 1.3},
        // The helix start turned by half a turn: still symmetric (the axis meets the helix's middle).
        {"edge, 10 per turn, phase pi", cubeEdgePair(shortCoil(60), 0.5e-3, 1.2), 600, FilamentShape::Helix, kPi, true},
        // 1,030 elements on 103 turns: 10 per turn, not a multiple of the kernel's tile.
        {"edge, 1030 elements", cubeEdgePair(shortCoil(103), 1e-3, 1.2), 1030, FilamentShape::Helix, 0, true},
        // 25 per 2 turns: a period of 25 elements, 12.5 per turn.
        {"edge, 12.5 per turn", cubeEdgePair(shortCoil(50), 0.7e-3, 1.2), 625, FilamentShape::Helix, 0, true},
        // 160 per turn (the benchmark's hardest case), 2,400 elements: periods longer than a tile.
        {"edge, 160 per turn", cubeEdgePair(shortCoil(15), 0.5e-3, 1.2), 2400, FilamentShape::Helix, 0, true},
        // 37 per turn, 1,147 elements: one incomplete period at the end of the run.
        {"coaxial, 37 per turn", coaxialPair(shortCoil(31), 2e-3, 1.2), 1147, FilamentShape::Helix, 0.3},
        {"edge, 3 layers", cubeEdgePair(wound, 0.5e-3, 1.2), 1200, FilamentShape::Helix, 0, true},
        {"coaxial, 3 layers", coaxialPair(wound, 0.5e-3, 1.2), 1200, FilamentShape::Helix, 0},
        {"edge, uneven layers", cubeEdgePair(uneven, 0.5e-3, 1.2), 1220, FilamentShape::Helix, 0.5},
        // Runs of 21, 21 and 19 turns: the equal ones take the half-turn, the others every class.
        {"edge, uneven layers, phase 0", cubeEdgePair(uneven, 0.5e-3, 1.2), 1220, FilamentShape::Helix, 0, true},
        {"edge, loops", cubeEdgePair(shortCoil(60), 0.5e-3, 1.2), 720, FilamentShape::Loops, 0, true},
        {"coaxial, loops, 3 layers", coaxialPair(wound, 1e-3, 1.2), 1200, FilamentShape::Loops, 0},
        // 40 per turn over 3 layers: the class loop's residues fill several SIMD widths, and the
        // layers that run the other way pair by the sum of their period indices.
        {"coaxial, 3 layers, 40 per turn", coaxialPair(wound, 0.5e-3, 1.2), 2400, FilamentShape::Helix, 0.8},
        {"edge, 3 layers, 40 per turn, phase 0.8", cubeEdgePair(wound, 0.5e-3, 1.2), 2400, FilamentShape::Helix, 0.8},
    };
    for (const PeriodicCase& c : cases) {
        const Discretization src = discretized(c.pair, 1, c.elements, c.shape);
        const Discretization tgt = discretized(c.pair, 2, c.elements, c.shape, c.phase_rad);
        ASSERT_FALSE(src.error || tgt.error) << c.name;
        const PeriodicPlan plan = planPeriodic(tgt, src);
        EXPECT_TRUE(plan.usable) << c.name;
        EXPECT_EQ(plan.half_turn_axis.has_value(), c.half_turn) << c.name;
        EXPECT_LT(plan.terms, 0.2 * double(c.elements) * double(c.elements)) << c.name;
        const Vec3 direct = directLongDouble(tgt.elements, src.elements);
        const Vec3 kernel = ampereSum(tgt.elements, src.elements, 1);
        EXPECT_LE(norm(kernel - direct), 1e-12 * norm(direct)) << c.name << ": the direct kernel";
        // Both class loops: AVX-512 (where the CPU has it) and the portable one.
        for (bool avx512 : {true, false}) {
            const bool before = ampereAllowAvx512(avx512);
            for (int threads : {1, 2}) {
                const Vec3 periodic = ampereSumPeriodic(tgt, src, threads);
                EXPECT_LE(norm(periodic - direct), 1e-12 * norm(direct))
                    << c.name << ", " << threads << " threads, AVX-512 " << avx512 << ": " << periodic.x << " "
                    << periodic.y << " " << periodic.z << " against " << direct.x << " " << direct.y << " " << direct.z;
            }
            ampereAllowAvx512(before);
        }
    }
}

TEST(Ampere, ScrewSumOfCoaxialHelicesEqualsTheDirectSum)
{
    // Coaxial single-layer helices (any phase, any elements per turn, an incomplete last turn): the
    // screw sum applies and equals the every-pair sum; side by side, with layers or as loops it
    // does not apply.
    struct Case {
        const char* name;
        PairGeometry pair;
        long elements;
        double phase_rad;
    };
    for (const Case& c : {Case{"10 per turn", coaxialPair(shortCoil(60), 0.5e-3, 1.2), 600, 0},
                          Case{"37 per turn, phase 0.3", coaxialPair(shortCoil(31), 2e-3, 1.2), 1147, 0.3},
                          Case{"12.5 per turn, 20 mm", coaxialPair(shortCoil(50), 20e-3, 1.2), 625, 1.0},
                          // The period is the whole run: 31 turns in 601 elements, and one turn.
                          Case{"19.39 per turn, phase 0.4", coaxialPair(shortCoil(31), 0.5e-3, 1.2), 601, 0.4},
                          Case{"one turn of 500", coaxialPair(shortCoil(1), 0.5e-3, 1.2), 500, 0}}) {
        const Discretization src = discretized(c.pair, 1, c.elements, FilamentShape::Helix);
        const Discretization tgt = discretized(c.pair, 2, c.elements, FilamentShape::Helix, c.phase_rad);
        const auto screw = ampereSumScrew(tgt, src);
        ASSERT_TRUE(screw.has_value()) << c.name;
        const Vec3 direct = directLongDouble(tgt.elements, src.elements);
        EXPECT_LE(norm(*screw - direct), 1e-12 * norm(direct)) << c.name;
    }
    CoilSpec wound = shortCoil(60);
    wound.layers = 3;
    const PairGeometry edge = cubeEdgePair(shortCoil(60), 0.5e-3, 1.2), layered = coaxialPair(wound, 0.5e-3, 1.2);
    EXPECT_FALSE(
        ampereSumScrew(discretized(edge, 2, 600, FilamentShape::Helix), discretized(edge, 1, 600, FilamentShape::Helix))
            .has_value());
    EXPECT_FALSE(ampereSumScrew(discretized(layered, 2, 1200, FilamentShape::Helix),
                                discretized(layered, 1, 1200, FilamentShape::Helix))
                     .has_value());
    const PairGeometry coax = coaxialPair(shortCoil(60), 0.5e-3, 1.2);
    EXPECT_FALSE(
        ampereSumScrew(discretized(coax, 2, 600, FilamentShape::Loops), discretized(coax, 1, 600, FilamentShape::Loops))
            .has_value());
}

// At the paper's D = 8,000 (the benchmark's sizes), where the discretization's angles reach 5,000 rad
// and the screw's turn between neighbours is small: the half-turn at 10 per turn, the screw sum at
// 160 per turn (which once missed by 7e-11 here) and the class loop side by side at 160 per turn and
// a phase of 63 degrees against the long-double sum. About 8 s.
TEST(Ampere, SumsAtThePapersSizeEqualTheDirectSum)
{
    struct Case {
        Arrangement arrangement;
        long per_turn;
        double phase_rad;
    };
    for (const Case c : {Case{Arrangement::CubeEdge, 10, 0}, Case{Arrangement::Coaxial, 160, 0},
                         Case{Arrangement::CubeEdge, 160, 63 * kPi / 180}}) {
        CoilSpec coil;
        coil.turns = int(8000 / c.per_turn);
        const PairGeometry p = makePair(c.arrangement, coil, 0.5e-3, 1.2);
        CoilPose pose2 = p.pose2;
        pose2.reference = Vec3{std::cos(c.phase_rad), std::sin(c.phase_rad), 0};
        const Discretization src = discretize(p.coil1, p.pose1, 8000, FilamentShape::Helix);
        const Discretization tgt = discretize(p.coil2, pose2, 8000, FilamentShape::Helix);
        ASSERT_FALSE(src.error || tgt.error);
        if (c.arrangement == Arrangement::Coaxial) {
            EXPECT_TRUE(ampereSumScrew(tgt, src));
        } else {
            EXPECT_EQ(planPeriodic(tgt, src).half_turn_axis.has_value(), c.phase_rad == 0);
        }
        const Vec3 direct = directLongDouble(tgt.elements, src.elements);
        EXPECT_LE(norm(ampereSumPeriodic(tgt, src, 1) - direct), 1e-12 * norm(direct))
            << arrangementName(c.arrangement) << ", " << c.per_turn << " per turn";
    }
}

TEST(Ampere, PeriodicSumFallsBackWhenTheCoilsDoNotRepeatAlike)
{
    // A tilted coil 2 shifts along another axis; 601 elements on 60 turns never repeat: both are
    // summed directly (side by side at a phase other than 0 or pi), and still correctly.
    PairGeometry tilted = cubeEdgePair(shortCoil(20), 3e-3, 1.0);
    tilted.arrangement = Arrangement::Custom;
    tilted.pose2.axis = normalized(Vec3{0.3, 0, 1});
    tilted.pose2.reference = normalized(cross(Vec3{0, 1, 0}, tilted.pose2.axis));
    const PairGeometry edge = cubeEdgePair(shortCoil(60), 0.5e-3, 1.2);
    for (const auto& [t, s] : {std::pair{discretized(tilted, 2, 200, FilamentShape::Helix),
                                         discretized(tilted, 1, 200, FilamentShape::Helix)},
                               std::pair{discretized(edge, 2, 601, FilamentShape::Helix, 0.4),
                                         discretized(edge, 1, 601, FilamentShape::Helix)}}) {
        EXPECT_FALSE(planPeriodic(t, s).usable);
        const Vec3 direct = directLongDouble(t.elements, s.elements);
        EXPECT_LE(norm(ampereSumPeriodic(t, s) - direct), 1e-12 * norm(direct));
    }
    // At phase 0 the same never-repeating pair keeps its half-turn: half the pairs, one turn too.
    for (const auto& [turns, elements] : {std::pair{60, 601L}, std::pair{1, 400L}}) {
        const PairGeometry p = cubeEdgePair(shortCoil(turns), 0.5e-3, 1.2);
        const Discretization t = discretized(p, 2, elements, FilamentShape::Helix);
        const Discretization s = discretized(p, 1, elements, FilamentShape::Helix);
        const PeriodicPlan plan = planPeriodic(t, s);
        EXPECT_TRUE(plan.usable && plan.half_turn_axis) << turns << " turns";
        EXPECT_LE(plan.terms, 0.51 * double(elements) * double(elements)) << turns << " turns";
        const Vec3 direct = directLongDouble(t.elements, s.elements);
        for (int threads : {1, 2})
            EXPECT_LE(norm(ampereSumPeriodic(t, s, threads) - direct), 1e-12 * norm(direct)) << turns << " turns";
    }
}

TEST(Ampere, TurningCoil2InPlaceEqualsANewModel)
{
    // forces phase-sweep turns one model's coil 2 (setHelixPhase) instead of building a model per
    // phase: every phase, back to 0 and on again, gives the new model's force bit for bit, and a
    // copy of the model keeps its own phase.
    for (Arrangement arr : {Arrangement::CubeEdge, Arrangement::Coaxial}) {
        ForceModelOptions fo;
        fo.method = Method::Ampere;
        fo.ampere.elements_per_coil = 400;
        fo.core = CoreKind::Air;
        ForceModel turned(shortCoil(40), arr, fo);
        for (double phase : {0.7, 0.0, 2.5, 2.5, 0.3}) {
            const ForceModel before = turned;
            turned.setHelixPhase(phase);
            ForceModelOptions o = fo;
            o.ampere.helix_phase_rad = phase;
            const ForceModel fresh(shortCoil(40), arr, o);
            const Vec3 a = turned.airForceAt1A(0.5e-3), b = fresh.airForceAt1A(0.5e-3);
            EXPECT_EQ(a.x, b.x) << arrangementName(arr) << " " << phase;
            EXPECT_EQ(a.z, b.z) << arrangementName(arr) << " " << phase;
            EXPECT_EQ(turned.describe(), fresh.describe());
            if (phase != before.options().ampere.helix_phase_rad) {
                EXPECT_NE(before.airForceAt1A(0.5e-3).x + before.airForceAt1A(0.5e-3).z, a.x + a.z)
                    << "the copy kept its own coil 2";
            }
        }
    }
}

TEST(Ampere, ForceFromOneDiscretizationEqualsTwo)
{
    // ampereForce and the force model use coil 1's elements, shifted, for coil 2: the same force as
    // discretizing both and summing every pair. A helix phase makes coil 2 a different helix, which
    // the force model discretizes once and moves from gap to gap: one model serves every gap.
    struct Case {
        int turns;
        long elements;
    };
    for (const Case c : {Case{40, 400}, Case{12, 1200}}) {
        for (Arrangement arr : {Arrangement::CubeEdge, Arrangement::Coaxial}) {
            for (double phase : {0.0, 0.7, 2.5}) {
                AmpereOptions fast, slow;
                fast.elements_per_coil = slow.elements_per_coil = c.elements;
                fast.helix_phase_rad = slow.helix_phase_rad = phase;
                slow.use_periodicity = false;
                ForceModelOptions fo;
                fo.method = Method::Ampere;
                fo.ampere = fast;
                fo.core = CoreKind::Air;
                const ForceModel model(shortCoil(c.turns), arr, fo);
                for (double gap_m : {0.5e-3, 2e-3, 7e-3}) {
                    const PairGeometry p = makePair(arr, shortCoil(c.turns), gap_m, 1.2);
                    const Vec3 a = ampereForce(p, fast).force_on_2_N, b = ampereForce(p, slow).force_on_2_N;
                    const std::string what = std::string(arrangementName(arr)) + ", " + std::to_string(c.elements) +
                                             " elements, phase " + std::to_string(phase) + ", gap " +
                                             std::to_string(gap_m * 1e3) + " mm";
                    EXPECT_LE(norm(a - b), 1e-12 * norm(b)) << what;
                    const Vec3 m = model.airForceAt1A(gap_m) * (1.2 * 1.2);
                    EXPECT_LE(norm(m - b), 1e-12 * norm(b)) << "force model, " << what;
                }
            }
        }
    }
}

TEST(Ampere, NewtonsThirdLawHoldsAsTheElementsShrink)
{
    // The discrete Grassmann sum obeys F12 = -F21 only in the limit; the mismatch must shrink.
    const PairGeometry p = cubeEdgePair(shortCoil(), 1e-3, 1.0);
    double previous = 1e300;
    for (long per_turn : {10, 40, 160}) {
        const Elements a = elementsOf(p, 1, per_turn * 20, FilamentShape::Helix),
                       b = elementsOf(p, 2, per_turn * 20, FilamentShape::Helix);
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
    // A valid coil whose last layer holds no turns (9 turns in 4 layers of 3): that layer is skipped.
    CoilSpec sparse = shortCoil(9);
    sparse.layers = 4;
    ASSERT_TRUE(validate(sparse).empty());
    for (const PairGeometry& p : {cubeEdgePair(sparse, 0.7e-3, 1.0), coaxialPair(sparse, 0.7e-3, 1.0)}) {
        LoopOptions fast, slow;
        slow.use_symmetry = false;
        const Vec3 a = loopMethodForce(p, fast).force_on_2_N, b = loopMethodForce(p, slow).force_on_2_N;
        EXPECT_TRUE(std::isfinite(norm(a)));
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
