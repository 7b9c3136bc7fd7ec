#include "evmc/model/maneuver_animation.h"
#include "evmc/render/scene.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc;
using namespace evmc::app;

namespace {

core::Lattice lattice(std::initializer_list<core::Vec3i> cells)
{
    core::Lattice l;
    int id = 1;
    for (const auto& c : cells) {
        core::Cube cube;
        cube.id = id++;
        cube.cell = c;
        l.add(cube);
    }
    return l;
}

// Every matrix entry within 1e-4.
void expectNear(const QMatrix4x4& a, const QMatrix4x4& b)
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a(r, c), b(r, c), 1e-4) << "row " << r << " column " << c;
}

void checkEndsOnTheLatticePose(const core::Lattice& l, const core::ManeuverRequest& req, core::ManeuverKind kind)
{
    const core::Resolution r = core::resolve(l, req);
    ASSERT_TRUE(r.ok());
    ASSERT_EQ(r.maneuver->kind, kind);
    const ManeuverAnimation anim(*r.maneuver, core::assignMagnets(l, *r.maneuver));
    const core::Cube& before = *l.find(req.cube_id);
    core::Lattice after = l;
    core::apply(after, *r.maneuver);
    const core::Cube& moved = *after.find(req.cube_id);
    expectNear(anim.transformAt(anim.duration_s()) * cubeMatrix(before.cell, before.orientation),
               cubeMatrix(moved.cell, moved.orientation));
    expectNear(anim.transformAt(0), QMatrix4x4());
    // Halfway through Travel the cube is part way round the hinge, never through it: its centre
    // stays sqrt(2)/2 (pivot: 1/2 along i and j) from the hinge line.
    const double mid = anim.plan().phases[0].duration_s + anim.plan().phases[1].duration_s / 2;
    const QVector3D centre = (anim.transformAt(mid) * cubeMatrix(before.cell, before.orientation)).map(QVector3D());
    const QVector3D hinge = toVector(r.maneuver->hinge_centre2) / 2;
    QVector3D off = centre - hinge;
    off[core::axisIndex(req.axis)] = 0;
    EXPECT_NEAR(off.length(), std::sqrt(0.5), 1e-4);
    EXPECT_GT(anim.turnFractionAt(mid), 0.3);
    EXPECT_LT(anim.turnFractionAt(mid), 0.7);
}

} // namespace

TEST(ManeuverAnimation, PivotAndTraversalEndWhereTheModelPutsTheCube)
{
    checkEndsOnTheLatticePose(lattice({{0, 0, 0}, {1, 0, 0}}), {2, core::Axis::Z, core::Direction::CCW, 0},
                              core::ManeuverKind::Pivot);
    checkEndsOnTheLatticePose(lattice({{0, 0, 0}, {1, 0, 0}}), {2, core::Axis::Z, core::Direction::CW, 0},
                              core::ManeuverKind::Pivot);
    checkEndsOnTheLatticePose(lattice({{0, 0, 0}, {1, 0, 0}}), {2, core::Axis::Y, core::Direction::CW, 0},
                              core::ManeuverKind::Pivot);
    checkEndsOnTheLatticePose(lattice({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), {2, core::Axis::Z, core::Direction::CCW, 0},
                              core::ManeuverKind::Traversal);
}

TEST(ManeuverAnimation, MagnetsFollowThePhasesAndGoOffAtTheEnd)
{
    const core::Lattice l = lattice({{0, 0, 0}, {1, 0, 0}});
    const core::Resolution r = core::resolve(l, {2, core::Axis::Z, core::Direction::CCW, 0});
    ASSERT_TRUE(r.ok());
    const core::MagnetPlan plan = core::assignMagnets(l, *r.maneuver);
    const ManeuverAnimation anim(*r.maneuver, plan);
    const Polarities launch = anim.polaritiesAt(0.01);
    ASSERT_FALSE(launch.empty());
    for (const auto& a : plan.phases[0].assignments) EXPECT_EQ(launch.at(a.cube_id)[a.magnet_id - 1], a.polarity);
    const double catchStart = plan.phases[0].duration_s + plan.phases[1].duration_s + 0.01;
    EXPECT_EQ(anim.phaseAt(catchStart), 2);
    for (const auto& a : plan.phases[2].assignments)
        EXPECT_EQ(anim.polaritiesAt(catchStart).at(a.cube_id)[a.magnet_id - 1], a.polarity);
    EXPECT_TRUE(anim.polaritiesAt(anim.duration_s() + 0.01).empty());
    EXPECT_EQ(anim.phaseAt(anim.duration_s() + 0.01), 3);
}

TEST(Scene, HighlightsAndPolaritiesReachTheInstances)
{
    const core::Lattice l = lattice({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
    ViewState v;
    v.selected = {1};
    v.hovered = 2;
    v.blocking = {{2, 0, 0}};
    v.polarity[2][6] = -1;
    v.must_be_empty = {{0, 1, 0}};
    const Scene s = buildScene(l, v);
    ASSERT_EQ(s.cubes.size(), 3u);
    EXPECT_EQ(s.cubes[0].glow, palette::selected);
    EXPECT_EQ(s.cubes[1].glow, palette::hovered);
    EXPECT_EQ(s.cubes[2].glow, palette::blocking);
    EXPECT_EQ(s.cubes[1].polarity[6], -1.0f);
    EXPECT_EQ(s.cubes[0].polarity[6], 0.0f);
    ASSERT_EQ(s.markers.size(), 1u);
    EXPECT_EQ(s.markers[0].colour, palette::must_be_empty);
    EXPECT_EQ(s.ground_y, -0.5f);
}

TEST(Scene, ATargetGhostOutlinesItsCellsInItsOwnColour)
{
    const core::Lattice l = lattice({{0, 0, 0}, {1, 0, 0}});
    ViewState v;
    v.target = {{1, 0, 0}, {1, 1, 0}};
    const Scene s = buildScene(l, v);
    ASSERT_EQ(s.markers.size(), 2u);
    for (const CellMarker& m : s.markers) EXPECT_EQ(m.colour, palette::target);
    EXPECT_TRUE(s.markers[0].around_cube) << "an occupied target cell is outlined around its cube, never tinting it";
    EXPECT_FALSE(s.markers[1].around_cube);
    EXPECT_EQ(s.cubes[1].glow, QVector4D()) << "the cube under the ghost keeps its colour";
}
