// The real renderer draws a known configuration with the expected colours at the expected pixels.
#include "evmc/render/offscreen_renderer.h"

#include "test_support.h"

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::app;

namespace {

class RenderTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::app();
        QString error;
        if (!renderer_.create(&error)) GTEST_FAIL() << "no OpenGL 3.3 core context: " << error.toStdString();
        core::Cube c;
        c.id = 1;
        lattice_.add(c);
        camera_.fit({0, 0, 0}, {0, 0, 0});
    }
    QColor pixel(const QImage& img, const QVector3D& world)
    {
        const QVector3D s = camera_.project(world, img.size());
        return img.pixelColor(int(s.x()), int(s.y()));
    }
    QImage render(const ViewState& v) { return renderer_.render(buildScene(lattice_, v), camera_, kSize, 0); }

    static constexpr QSize kSize{320, 240};
    OffscreenRenderer renderer_;
    core::Lattice lattice_;
    Camera camera_;
};

bool reddish(const QColor& c) { return c.red() > 110 && c.red() > 2 * c.green() && c.red() > 2 * c.blue(); }
bool bluish(const QColor& c) { return c.blue() > 110 && c.blue() > 2 * c.red() && c.blue() > c.green() + 40; }
bool greyish(const QColor& c)
{
    return std::abs(c.red() - c.green()) < 12 && std::abs(c.green() - c.blue()) < 12 && c.red() > 60;
}

} // namespace

TEST_F(RenderTest, MagnetsTakeTheColourOfTheirPolarity)
{
    // Magnet 7 runs along body Y at (+x, +z): the vertical edge nearest the default camera.
    const QVector3D magnet7 = magnetCentre(7);
    ViewState v;
    v.fidelity = Fidelity::Detailed;
    v.polarity[1][6] = +1;
    v.polarity[1][3] = -1; // magnet 4: along X at (y-, z+), the front bottom edge
    const QImage img = render(v);
    ASSERT_FALSE(img.isNull());
    EXPECT_TRUE(reddish(pixel(img, magnet7))) << pixel(img, magnet7).name().toStdString();
    EXPECT_TRUE(bluish(pixel(img, magnetCentre(4)))) << pixel(img, magnetCentre(4)).name().toStdString();
    EXPECT_TRUE(greyish(pixel(img, magnetCentre(3))))
        << "magnet 3 (along X at y+, z+) is off: " << pixel(img, magnetCentre(3)).name().toStdString();
}

TEST_F(RenderTest, BodyBackgroundAndHighlights)
{
    ViewState v;
    v.fidelity = Fidelity::Proxy;
    const QImage plain = render(v);
    const QColor top = pixel(plain, {0, 0.47f, 0});
    EXPECT_EQ(plain.pixelColor(2, 2), Scene().background) << "the sky is the background colour";
    // The cube's top face: the light body colour, shaded but not tinted.
    EXPECT_GT(top.red(), 150);
    EXPECT_LT(std::abs(top.red() - top.green()), 20);
    EXPECT_GE(top.green(), top.blue());
    v.blocking = {{0, 0, 0}};
    const QColor blocked = pixel(render(v), {0, 0.47f, 0});
    EXPECT_TRUE(reddish(blocked)) << "a blocking cube lights up red: " << blocked.name().toStdString();
    v.blocking.clear();
    v.selected = {1};
    const QColor selected = pixel(render(v), {0, 0.47f, 0});
    EXPECT_GT(selected.red(), selected.blue() + 60) << "the selection glows orange: " << selected.name().toStdString();
}

TEST_F(RenderTest, LeavingOutHiddenPartsChangesNoPixel)
{
    // A 4x4x4 block with turned cubes and a gap (a concave corner), seen from two sides: the
    // image with the hidden parts left out equals the one with every part drawn, but for the
    // slivers seen through the hair-thin slots between neighbouring magnets.
    core::Lattice l;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y)
            for (int z = 0; z < 4; ++z) {
                if (x == 3 && y == 3 && z == 3) continue;
                core::Cube c;
                c.id = int(l.size()) + 1;
                c.cell = {x, y, z};
                if (c.id % 4 == 0) c.orientation = core::Orientation::fromIndex(c.id % 24);
                l.add(c);
            }
    ViewState v;
    v.fidelity = Fidelity::Detailed;
    for (float yaw : {35.0f, 215.0f}) {
        Camera cam;
        cam.fit({0, 0, 0}, {3, 3, 3}, float(kSize.width()) / float(kSize.height()));
        cam.yaw_deg = yaw;
        const Scene culled = buildScene(l, v);
        EXPECT_GT(culled.hidden_cubes, 0);
        Scene whole = culled;
        for (CubeInstance& c : whole.cubes) c.open_groups = kAllGroups;
        const QImage a = renderer_.render(culled, cam, kSize, 0);
        const long long culledTriangles = renderer_.stats().triangles;
        const QImage b = renderer_.render(whole, cam, kSize, 0);
        ASSERT_EQ(a.size(), b.size());
        int differ = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x) {
                const QColor p = a.pixelColor(x, y), q = b.pixelColor(x, y);
                if (std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue()) > 30)
                    ++differ;
            }
        EXPECT_LT(differ, a.width() * a.height() / 1000) << "yaw " << yaw;
        EXPECT_LT(double(culledTriangles), 0.7 * double(culled.cubes.size() * detailedCubeMesh().size() / 3))
            << "fewer triangles than whole cubes";
    }
}
