// The motion rules: every orientation x every rotation x the neighbour patterns, checked against
// the independent model of reference_model.h; then 10,000 random legal maneuvers.
#include "reference_model.h"

#include "evmc/core/magnet_assignment.h"
#include "evmc/core/maneuver.h"

#include <gtest/gtest.h>

#include <random>

using namespace evmc::core;
using namespace evmc::test;

namespace {

struct Rotation {
    Axis axis;
    Direction dir;
};

std::vector<Rotation> allRotations()
{
    std::vector<Rotation> r;
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        for (Direction d : {Direction::CCW, Direction::CW}) r.push_back({a, d});
    return r;
}

std::vector<Vec3i> inPlane(Axis a)
{
    std::vector<Vec3i> out;
    for (const Vec3i& d : kFaceDirections)
        if (d[axisIndex(a)] == 0) out.push_back(d);
    return out;
}

void addCube(Lattice& l, int id, const Vec3i& cell, const Orientation& o = {})
{
    ASSERT_EQ(l.add({id, cell, o, 0}), Lattice::AddError::None);
}

// Orientation after a world rotation, derived with the test's own quarter turn of the body axes.
Orientation expectedFinal(const Orientation& o, Axis axis, int sign, int quarters)
{
    int m[3][3];
    matrixOf(o, m);
    std::string text;
    for (int col = 0; col < 3; ++col) {
        P2 v{{m[0][col], m[1][col], m[2][col]}};
        for (int q = 0; q < quarters; ++q) v = quarterAbout(v, P2{{0, 0, 0}}, axisIndex(axis), sign);
        for (int r = 0; r < 3; ++r)
            if (v.v[r]) text += std::string(1, v.v[r] > 0 ? '+' : '-') + "XYZ"[r];
    }
    return *Orientation::parse(text);
}

} // namespace

TEST(Maneuver, ExhaustivePatternsForEveryOrientationAndRotation)
{
    int cases = 0, blocked = 0;
    for (const Orientation& o : Orientation::all()) {
        for (const Rotation& rot : allRotations()) {
            const int sign = directionSign(rot.dir);
            for (const Vec3i& i : inPlane(rot.axis)) {
                const Vec3i c{0, 0, 0};
                const Vec3i a = unit(rot.axis);
                // The independent model gives j from the pivot pattern.
                Lattice pivotOnly;
                addCube(pivotOnly, 1, c, o);
                addCube(pivotOnly, 2, c + i);
                const Expectation pe = expectFor(pivotOnly, c, i, axisIndex(rot.axis), sign);
                const Vec3i j = pe.j;
                SCOPED_TRACE("orientation " + o.toString() + " axis " + axisName(rot.axis) + " " +
                             directionName(rot.dir) + " i " + toString(i));

                // 1. Pivot: C and P only.
                {
                    ASSERT_TRUE(pe.legal);
                    ASSERT_FALSE(pe.traversal);
                    const Resolution r = resolve(pivotOnly, {1, rot.axis, rot.dir, 0});
                    ASSERT_TRUE(r.ok()) << r.refusal->message().format();
                    EXPECT_EQ(r.maneuver->kind, ManeuverKind::Pivot);
                    EXPECT_EQ(r.maneuver->to, pe.to);
                    EXPECT_EQ(r.maneuver->to, c + i + j);
                    EXPECT_EQ(r.maneuver->pivot_id, 2);
                    EXPECT_EQ(r.maneuver->destination_id, 2);
                    EXPECT_EQ(r.maneuver->final_orientation, expectedFinal(o, rot.axis, sign, 2));
                    const MagnetPlan plan = assignMagnets(pivotOnly, *r.maneuver);
                    EXPECT_EQ(checkPlan(pivotOnly, *r.maneuver, plan), "");
                    Lattice after = pivotOnly;
                    apply(after, *r.maneuver);
                    EXPECT_EQ(after.find(1)->cell, c + i + j);
                    ++cases;
                }
                // 2. Traversal: C, P and P + j.
                {
                    Lattice l = pivotOnly;
                    addCube(l, 3, c + i + j);
                    const Expectation e = expectFor(l, c, i, axisIndex(rot.axis), sign);
                    ASSERT_TRUE(e.legal && e.traversal);
                    const Resolution r = resolve(l, {1, rot.axis, rot.dir, 0});
                    ASSERT_TRUE(r.ok()) << r.refusal->message().format();
                    EXPECT_EQ(r.maneuver->kind, ManeuverKind::Traversal);
                    EXPECT_EQ(r.maneuver->to, e.to);
                    EXPECT_EQ(r.maneuver->to, c + j);
                    EXPECT_EQ(r.maneuver->pivot_id, 2);
                    EXPECT_EQ(r.maneuver->destination_id, 3);
                    EXPECT_EQ(r.maneuver->final_orientation, expectedFinal(o, rot.axis, sign, 1));
                    const MagnetPlan plan = assignMagnets(l, *r.maneuver);
                    EXPECT_EQ(checkPlan(l, *r.maneuver, plan), "");
                    EXPECT_EQ(plan.phases[0].assignments.size(), 8u); // launch, hinge and two holding pairs
                    ++cases;
                }
                // 3. Obstructed: a cube on the far landing cell, attached to P out of the plane.
                {
                    Lattice l = pivotOnly;
                    addCube(l, 3, c + i + a);
                    addCube(l, 4, c + i + a + j);
                    addCube(l, 5, c + i + a + j + j);
                    addCube(l, 6, c + i + j + j);
                    const Resolution r = resolve(l, {1, rot.axis, rot.dir, 0});
                    ASSERT_FALSE(r.ok());
                    EXPECT_EQ(r.refusal->kind, RefusalKind::Obstructed);
                    ASSERT_EQ(r.refusal->blocking_cells.size(), 1u);
                    EXPECT_EQ(r.refusal->blocking_cells[0], c + i + j + j);
                    EXPECT_EQ(r.refusal->blocking_ids[0], 6);
                    EXPECT_FALSE(expectFor(l, c, i, axisIndex(rot.axis), sign).legal);
                    ++cases;
                }
                // 3b. Each cell the pivot and the traversal sweep, blocked in turn, refuses the
                // move on P (named) as obstructed by exactly that cell. The blocker hangs on P
                // through the layer above the plane, which the move does not touch.
                for (const bool traversal : {false, true}) {
                    const std::vector<Vec3i> swept =
                        traversal ? std::vector<Vec3i>{c + j, c - i, c - i + j}
                                  : std::vector<Vec3i>{c + j, c + j + j, c + i + j + j, c - i, c - i + j};
                    for (const Vec3i& x : swept) {
                        Lattice l = pivotOnly;
                        if (traversal) addCube(l, 3, c + i + j);
                        int id = 10;
                        Vec3i at = c + i + a;
                        addCube(l, id++, at);
                        const Vec3i goal = x + a;
                        for (int k = 0; k < 3; ++k)
                            while (at[k] != goal[k]) {
                                at[k] += goal[k] > at[k] ? 1 : -1;
                                addCube(l, id++, at);
                            }
                        addCube(l, 99, x);
                        SCOPED_TRACE(std::string(traversal ? "traversal" : "pivot") + " blocked at " + toString(x - c));
                        EXPECT_FALSE(expectFor(l, c, i, axisIndex(rot.axis), sign).legal);
                        const Resolution r = resolve(l, {1, rot.axis, rot.dir, 2});
                        ASSERT_FALSE(r.ok());
                        EXPECT_EQ(r.refusal->kind, RefusalKind::Obstructed);
                        ASSERT_EQ(r.refusal->blocking_cells.size(), 1u);
                        EXPECT_EQ(r.refusal->blocking_cells[0], x);
                        ASSERT_EQ(r.refusal->blocking_ids.size(), 1u);
                        EXPECT_EQ(r.refusal->blocking_ids[0], 99);
                        ++blocked;
                    }
                }
                // 4. Splitting: a cube hangs on C from out of the plane.
                {
                    Lattice l = pivotOnly;
                    addCube(l, 3, c - a);
                    const Resolution r = resolve(l, {1, rot.axis, rot.dir, 0});
                    ASSERT_FALSE(r.ok());
                    EXPECT_EQ(r.refusal->kind, RefusalKind::WouldSplit);
                    EXPECT_FALSE(connectedWithout(l, 1));
                    ++cases;
                }
            }
        }
    }
    EXPECT_EQ(cases, 24 * 6 * 4 * 4);
    EXPECT_EQ(blocked, 24 * 6 * 4 * (5 + 3));
}

TEST(Maneuver, RefusalsNameTheirReason)
{
    Lattice l;
    addCube(l, 1, {0, 0, 0});
    addCube(l, 2, {0, 0, 1}); // only a Z neighbour: nothing to pivot on in the XY plane
    auto r = resolve(l, {1, Axis::Z, Direction::CCW, 0});
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.refusal->kind, RefusalKind::NoNeighbour);
    EXPECT_NE(r.refusal->message().format().find("no face neighbour"), std::string::npos);

    r = resolve(l, {9, Axis::Z, Direction::CCW, 0});
    EXPECT_EQ(r.refusal->kind, RefusalKind::UnknownCube);
    EXPECT_NE(r.refusal->message().format().find("9"), std::string::npos);

    r = resolve(l, {1, Axis::X, Direction::CCW, 7});
    EXPECT_EQ(r.refusal->kind, RefusalKind::UnknownPivot);
    r = resolve(l, {1, Axis::Z, Direction::CCW, 2}); // 2 is a neighbour, but not in the XY plane
    EXPECT_EQ(r.refusal->kind, RefusalKind::PivotNotNeighbour);
}

TEST(Maneuver, ObstructionMessageListsCellsAndCubes)
{
    // Cube 1 would pivot over cube 2 (i = +X, Z CW, so j = +Y) onto (1, 1, 0); cube 7 at (0, 2, 0)
    // is on the swept path, held by a bridge of cubes 3..6 above the plane.
    Lattice l;
    addCube(l, 1, {0, 0, 0});
    addCube(l, 2, {1, 0, 0});
    addCube(l, 3, {1, 0, 1});
    addCube(l, 4, {1, 1, 1});
    addCube(l, 5, {1, 2, 1});
    addCube(l, 6, {0, 2, 1});
    addCube(l, 7, {0, 2, 0}); // C + 2j for i = +x, j = +y (Z, CW): blocked
    const auto r = resolve(l, {1, Axis::Z, Direction::CW, 0});
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.refusal->kind, RefusalKind::Obstructed);
    const std::string text = r.refusal->message().format();
    EXPECT_NE(text.find("(0, 2, 0) (cube 7)"), std::string::npos) << text;
}

TEST(Maneuver, NamedPivotIsUsed)
{
    // Two in-plane neighbours, only one gives a legal CCW move; naming the other reports its block.
    Lattice l;
    addCube(l, 1, {0, 0, 0});
    addCube(l, 2, {1, 0, 0});
    addCube(l, 3, {0, -1, 0});
    addCube(l, 4, {1, -1, 0}); // closes the ring, so cube 1 is no bridge
    const auto free = resolve(l, {1, Axis::Z, Direction::CCW, 0});
    ASSERT_TRUE(free.ok());
    const int chosen = free.maneuver->pivot_id;
    const int other = chosen == 2 ? 3 : 2;
    const auto named = resolve(l, {1, Axis::Z, Direction::CCW, other});
    ASSERT_FALSE(named.ok());
    EXPECT_EQ(named.refusal->kind, RefusalKind::Obstructed);
    EXPECT_EQ(named.refusal->pivot_id, other);
    const auto same = resolve(l, {1, Axis::Z, Direction::CCW, chosen});
    ASSERT_TRUE(same.ok());
    EXPECT_EQ(same.maneuver->to, free.maneuver->to);
}

namespace {

Lattice randomShape(std::mt19937& rng, int n)
{
    Lattice l;
    std::uniform_int_distribution<int> orient(0, 23), face(0, 5);
    l.add({1, {0, 0, 0}, Orientation::fromIndex(orient(rng)), 0});
    while (static_cast<int>(l.size()) < n) {
        const Cube& from = l.cubes()[std::uniform_int_distribution<std::size_t>(0, l.size() - 1)(rng)];
        const Vec3i cell = from.cell + kFaceDirections[face(rng)];
        if (!l.occupied(cell)) l.add({static_cast<int>(l.size()) + 1, cell, Orientation::fromIndex(orient(rng)), 0});
    }
    return l;
}

} // namespace

TEST(Maneuver, TenThousandRandomLegalManeuversStayExactAndConsistent)
{
    std::mt19937 rng(20261213);
    const auto rotations = allRotations();
    int legal = 0, refused = 0, shapes = 0;
    while (legal < 10000) {
        const int n = std::uniform_int_distribution<int>(2, 200)(rng);
        Lattice l = randomShape(rng, n);
        ++shapes;
        for (int attempt = 0; attempt < 4000 && legal < 10000; ++attempt) {
            const int id = std::uniform_int_distribution<int>(1, n)(rng);
            const Rotation rot = rotations[std::uniform_int_distribution<std::size_t>(0, 5)(rng)];
            const Resolution r = resolve(l, {id, rot.axis, rot.dir, 0});

            // The independent model must agree on legality.
            const Cube* cube = l.find(id);
            bool modelLegal = false;
            for (const Vec3i& i : inPlane(rot.axis)) {
                if (!l.occupied(cube->cell + i)) continue;
                const Expectation e = expectFor(l, cube->cell, i, axisIndex(rot.axis), directionSign(rot.dir));
                if (e.legal) {
                    modelLegal = true;
                    if (r.ok()) {
                        ASSERT_EQ(r.maneuver->to, e.to);
                        ASSERT_EQ(r.maneuver->kind == ManeuverKind::Traversal, e.traversal);
                    }
                }
            }
            modelLegal = modelLegal && connectedWithout(l, id);
            ASSERT_EQ(r.ok(), modelLegal) << "cube " << id << " " << axisName(rot.axis) << " " << directionName(rot.dir)
                                          << (r.ok() ? "" : " refused: " + r.refusal->message().format());
            if (!r.ok()) {
                ++refused;
                continue;
            }
            const MagnetPlan plan = assignMagnets(l, *r.maneuver);
            ASSERT_EQ(checkPlan(l, *r.maneuver, plan), "");
            apply(l, *r.maneuver);
            ASSERT_TRUE(l.isConnected());
            ++legal;
        }
        for (const Cube& c : l.cubes()) ASSERT_TRUE(c.orientation.isProperRotation());
    }
    EXPECT_EQ(legal, 10000);
    EXPECT_GT(refused, 0);
    EXPECT_GT(shapes, 2);
}

TEST(Maneuver, OrientationStaysExactAfterMillionsOfTurns)
{
    // A cube pivoting back and forth, then round and round in all three planes.
    Orientation o;
    std::mt19937 rng(7);
    Orientation q[6];
    int k = 0;
    for (Axis a : {Axis::X, Axis::Y, Axis::Z})
        for (int s : {1, -1}) q[k++] = Orientation::quarterTurn(a, s);
    for (int n = 0; n < 2'000'000; ++n) o = q[rng() % 6] * o;
    EXPECT_TRUE(o.isProperRotation());
    EXPECT_GE(o.index(), 0);
    EXPECT_LT(o.index(), 24);
}
