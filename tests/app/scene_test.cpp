// The scene leaves out the parts of cubes that their neighbours hide: the open groups of each
// instance follow the lattice, in the cube's body frame.
#include "evmc/render/overlay.h"
#include "evmc/render/scene.h"

#include "test_support.h"

#include <QImage>

#include <gtest/gtest.h>

#include <bit>

using namespace evmc;
using namespace evmc::app;

namespace {

core::Lattice block(int side)
{
    core::Lattice l;
    for (int x = 0; x < side; ++x)
        for (int y = 0; y < side; ++y)
            for (int z = 0; z < side; ++z) {
                core::Cube c;
                c.id = int(l.size()) + 1;
                c.cell = {x, y, z};
                l.add(c);
            }
    return l;
}

const CubeInstance* instance(const Scene& s, int id)
{
    for (const CubeInstance& c : s.cubes)
        if (c.id == id) return &c;
    return nullptr;
}

std::uint32_t bit(const core::Vec3i& d) { return 1u << neighbourGroup(d); }

} // namespace

TEST(SceneCulling, GroupOffsetsRoundTrip)
{
    for (int g = 0; g < kNeighbourGroups; ++g) EXPECT_EQ(neighbourGroup(groupOffset(g)), g);
    EXPECT_EQ(groupOffset(neighbourGroup({1, -1, 0})), (core::Vec3i{1, -1, 0}));
}

TEST(SceneCulling, DetailedMeshPartsGoWithTheirFaceEdgeOrCorner)
{
    const std::vector<MeshVertex> mesh = detailedCubeMesh();
    const std::vector<int> groups = triangleGroups(mesh);
    ASSERT_EQ(groups.size() * 3, mesh.size());
    int faces = 0, edges = 0, corners = 0;
    for (int g : groups) {
        const core::Vec3i d = groupOffset(g);
        const int n = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
        (n == 1 ? faces : n == 2 ? edges : corners)++;
    }
    // The body's six faces (12 triangles); every group has triangles.
    EXPECT_EQ(faces, 12);
    EXPECT_GT(edges, 12 * 12);
    EXPECT_GT(corners, 8 * 6);
    std::uint32_t used = 0;
    for (int g : groups) used |= 1u << g;
    EXPECT_EQ(used, kAllGroups);
}

TEST(SceneCulling, ABlockShowsOnlyItsOutside)
{
    const core::Lattice l = block(3);
    const Scene s = buildScene(l, ViewState{});
    EXPECT_EQ(s.hidden_cubes, 1) << "the centre cube is enclosed";
    EXPECT_EQ(s.cubes.size(), 26u);
    // The middle of the top face, (1, 2, 1): its top face, the four edges and four corners around it.
    const CubeInstance* top = instance(s, l.idAt({1, 2, 1}));
    ASSERT_TRUE(top);
    EXPECT_EQ(std::popcount(top->open_groups), 9);
    EXPECT_TRUE(top->open_groups & bit({0, 1, 0}));
    EXPECT_FALSE(top->open_groups & bit({1, 0, 0})) << "a face against a neighbour is left out";
    EXPECT_TRUE(top->open_groups & bit({1, 1, 0}));
    EXPECT_FALSE(top->open_groups & bit({1, 0, 1})) << "an edge with its three cells occupied is left out";
    EXPECT_TRUE(top->open_groups & bit({-1, 1, -1}));
    // A corner cube is open on its three outer faces and everything that touches them.
    const CubeInstance* corner = instance(s, l.idAt({0, 0, 0}));
    ASSERT_TRUE(corner);
    EXPECT_TRUE(corner->open_groups & bit({-1, -1, -1}));
    EXPECT_FALSE(corner->open_groups & bit({1, 1, 1}));
}

TEST(SceneCulling, OpenGroupsAreInTheBodyFrame)
{
    // Two cubes along x; the second turned a quarter about z, so its body -y points along world +x
    // and its body +x along world +y.
    core::Lattice l;
    core::Cube a;
    a.id = 1;
    l.add(a);
    core::Cube b;
    b.id = 2;
    b.cell = {1, 0, 0};
    b.orientation = core::Orientation::quarterTurn(core::Axis::Z, +1);
    l.add(b);
    const Scene s = buildScene(l, ViewState{});
    const CubeInstance* turned = instance(s, 2);
    ASSERT_TRUE(turned);
    const core::Vec3i towardsA = b.orientation.applyInverse({-1, 0, 0}); // body direction of world -x
    EXPECT_FALSE(turned->open_groups & bit(towardsA)) << "the face against cube 1, in body coordinates";
    EXPECT_EQ(std::popcount(turned->open_groups), kNeighbourGroups - 1);
    EXPECT_FALSE(instance(s, 1)->open_groups & bit({1, 0, 0}));
}

TEST(SceneCulling, AMovingOrLooseCubeUncoversItsNeighbours)
{
    const core::Lattice l = block(3);
    const int centre = l.idAt({1, 1, 1});
    const int top = l.idAt({1, 2, 1});
    ViewState v;
    v.moving_cube = top;
    Scene s = buildScene(l, v);
    EXPECT_EQ(s.hidden_cubes, 0) << "the centre cube shows through the top cube's empty cell";
    ASSERT_TRUE(instance(s, centre));
    EXPECT_EQ(instance(s, centre)->open_groups & bit({0, 1, 0}), bit({0, 1, 0}));
    EXPECT_EQ(instance(s, top)->open_groups, kAllGroups) << "the moving cube is drawn whole";
    v.moving_cube = 0;
    v.unanchored = {top};
    s = buildScene(l, v);
    EXPECT_EQ(s.hidden_cubes, 0);
    EXPECT_EQ(instance(s, top)->open_groups, kAllGroups);
}

namespace {

core::Lattice chair()
{
    // The paper's chair: a 3x3 seat at y = 1, the back at y = 2..3 along z = 0, legs at the corners.
    core::Lattice l;
    auto add = [&](int x, int y, int z) {
        core::Cube c;
        c.id = int(l.size()) + 1;
        c.cell = {x, y, z};
        l.add(c);
    };
    for (int x = 0; x < 3; ++x)
        for (int z = 0; z < 3; ++z) add(x, 1, z);
    for (int y = 2; y < 4; ++y)
        for (int x = 0; x < 3; ++x) add(x, y, 0);
    for (int x : {0, 2})
        for (int z : {0, 2}) add(x, 0, z);
    return l;
}

std::vector<PlacedLabel> labels(const core::Lattice& l, const Camera& cam, bool magnets)
{
    QImage img(800, 600, QImage::Format_RGB32);
    QPainter p(&img);
    OverlayOptions o;
    o.cube_ids = !magnets;
    o.magnet_ids = magnets;
    o.occluders = &l;
    return drawOverlay(p, buildScene(l, ViewState{}), cam, img.size(), o);
}

} // namespace

TEST(Labels, NeverOverlapEvenAtSharedEdges)
{
    test::app();
    const core::Lattice l = chair();
    Camera cam;
    cam.fit({0, 0, 0}, {2, 3, 2}, 800.0f / 600.0f);
    for (float zoom : {0.0f, -6.0f}) {
        Camera c = cam;
        c.zoom(zoom);
        for (bool magnets : {true, false}) {
            const std::vector<PlacedLabel> placed = labels(l, c, magnets);
            if (zoom == 0.0f) {
                EXPECT_GT(placed.size(), magnets ? 20u : 8u);
            }
            EXPECT_FALSE(placed.empty());
            for (std::size_t a = 0; a < placed.size(); ++a)
                for (std::size_t b = a + 1; b < placed.size(); ++b)
                    EXPECT_FALSE(placed[a].rect.intersects(placed[b].rect))
                        << placed[a].text.toStdString() << " and " << placed[b].text.toStdString() << " overlap";
        }
    }
}

TEST(Labels, OnlyForWhatCanBeSeen)
{
    test::app();
    const core::Lattice l = chair();
    Camera cam;
    cam.fit({0, 0, 0}, {2, 3, 2}, 800.0f / 600.0f);
    cam.yaw_deg = 35; // from +x +z, above: the back leg at (0, 0, 0) is behind the seat's front
    cam.pitch_deg = 50;
    const int backLeg = l.idAt({0, 0, 0});
    const int frontLeg = l.idAt({2, 0, 2});
    std::set<QString> shown;
    for (const PlacedLabel& p : labels(l, cam, false)) shown.insert(p.text);
    EXPECT_FALSE(shown.contains(QString::number(backLeg))) << "the hidden leg's ID does not float on the seat";
    EXPECT_TRUE(shown.contains(QString::number(frontLeg)));
    // The point test on its own: through the seat, no; beside the lattice, yes.
    EXPECT_FALSE(pointVisible(l, {}, {2, 0, 2}, {2, 0.52f, 2}, {2, 10, 2}));
    EXPECT_TRUE(pointVisible(l, {}, {2, 0, 2}, {2.52f, 0, 2}, {10, 0, 2}));
    EXPECT_TRUE(pointVisible(l, {l.idAt({2, 1, 2})}, {2, 0, 2}, {2, 0.52f, 2}, {2, 10, 2}))
        << "a loose cube hides nothing";
}
