// maneuverLowerBound(): the minimum-cost assignment against brute force over every assignment, the
// cubes in place and the types, and no plan shorter than it.
#include "plan_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace evmc::core {
namespace {

using test::randomShape;

// Written again here from the rule (one maneuver: at most one cell along an axis, two in L1).
int pairCost(const Vec3i& a, const Vec3i& b)
{
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y), dz = std::abs(a.z - b.z);
    return std::max({dx, dy, dz, (dx + dy + dz + 1) / 2});
}

long long bruteForce(const Lattice& start, const std::vector<TargetCell>& target)
{
    std::vector<int> perm(target.size());
    std::iota(perm.begin(), perm.end(), 0);
    long long best = -1;
    do {
        long long cost = 0;
        bool ok = true;
        for (std::size_t k = 0; k < perm.size() && ok; ++k) {
            const Cube& c = start.cubes()[k];
            const TargetCell& t = target[static_cast<std::size_t>(perm[k])];
            ok = c.type == t.type;
            cost += pairCost(c.cell, t.cell);
        }
        if (ok && (best < 0 || cost < best)) best = cost;
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
}

TEST(LowerBound, EqualsTheBestAssignmentByBruteForce)
{
    std::mt19937 rng(77);
    for (int k = 0; k < 30; ++k) {
        const int n = 3 + static_cast<int>(rng() % 5); // up to 7! assignments
        Lattice a = randomShape(n, rng);
        const Lattice b = randomShape(n, rng);
        std::vector<TargetCell> target = targetFromLattice(b);
        const Vec3i shift{static_cast<int>(rng() % 5) - 2, static_cast<int>(rng() % 5) - 2, 0};
        // Two types in the same numbers on both sides (half the cases untyped).
        for (std::size_t i = 0; i < target.size(); ++i) {
            target[i].cell += shift;
            target[i].type = k % 2 ? static_cast<int>(i % 2) : 0;
        }
        std::vector<int> types(static_cast<std::size_t>(n));
        for (std::size_t i = 0; i < types.size(); ++i) types[i] = target[i].type;
        std::shuffle(types.begin(), types.end(), rng);
        Lattice typed;
        for (std::size_t i = 0; i < a.cubes().size(); ++i) {
            Cube c = a.cubes()[i];
            c.type = types[i];
            typed.add(c);
        }
        EXPECT_EQ(maneuverLowerBound(typed, target, true), bruteForce(typed, target)) << "case " << k;
    }
}

TEST(LowerBound, CubesInPlaceCostNothingAndTypesCount)
{
    // Two cubes on each other's cells: nothing to do untyped, one maneuver each typed.
    Lattice start;
    start.add({1, {0, 0, 0}, {}, 1});
    start.add({2, {1, 0, 0}, {}, 2});
    const std::vector<TargetCell> swapped{{{0, 0, 0}, 2}, {{1, 0, 0}, 1}};
    EXPECT_EQ(maneuverLowerBound(start, swapped, false), 0);
    EXPECT_EQ(maneuverLowerBound(start, swapped, true), 2);
    // A cube two cells up and one across: a pivot covers one diagonal, so two maneuvers.
    const std::vector<TargetCell> up{{{0, 0, 0}, 1}, {{0, 1, 2}, 2}};
    EXPECT_EQ(maneuverLowerBound(start, up, true), 2);
    // Counts that differ: no bound.
    EXPECT_EQ(maneuverLowerBound(start, {{{0, 0, 0}, 1}}, true), -1);
}

TEST(LowerBound, NoPlanIsShorterAndWhereItEndsTheCubesLiesBetween)
{
    // Where the plan ends each cube, by the rule written again here: no less than the best
    // assignment (the plan's end cells are one assignment) and no more than the plan's maneuvers.
    std::mt19937 rng(5);
    for (int k = 0; k < 4; ++k) {
        const Lattice a = randomShape(15, rng);
        const Lattice b = randomShape(15, rng);
        PlanOptions o;
        o.search_max_cubes = 0;
        o.time_s = 0.3;
        const PlanResult r = plan(a, targetFromLattice(b), o);
        ASSERT_TRUE(r.reached()) << "pair " << k;
        const long long bound = maneuverLowerBound(a, r.placed_target, false);
        EXPECT_GE(bound, 1) << "pair " << k;
        EXPECT_LE(bound, static_cast<long long>(r.steps.size())) << "pair " << k;
        long long own = 0;
        for (const Cube& c : a.cubes()) {
            const Cube* there = r.final.find(c.id);
            ASSERT_NE(there, nullptr) << "pair " << k << ", cube " << c.id;
            own += pairCost(c.cell, there->cell);
        }
        EXPECT_EQ(endCellsLowerBound(a, r.final), own) << "pair " << k;
        EXPECT_GE(own, bound) << "pair " << k;
        EXPECT_LE(own, static_cast<long long>(r.steps.size())) << "pair " << k;
    }
}

TEST(LowerBound, WhereAPlanEndsTheCubesCountsEachCubeByItsID)
{
    // Two cubes swapped: each needs one maneuver to the other's cell; a missing cube: no bound.
    Lattice start;
    start.add({1, {0, 0, 0}, {}, 0});
    start.add({2, {1, 0, 0}, {}, 0});
    Lattice swapped;
    swapped.add({1, {1, 0, 0}, {}, 0});
    swapped.add({2, {0, 0, 0}, {}, 0});
    EXPECT_EQ(endCellsLowerBound(start, swapped), 2);
    Lattice other;
    other.add({1, {1, 0, 0}, {}, 0});
    other.add({3, {0, 0, 0}, {}, 0});
    EXPECT_EQ(endCellsLowerBound(start, other), -1);
}

} // namespace
} // namespace evmc::core
