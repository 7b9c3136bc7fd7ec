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
bool greyish(const QColor& c) { return std::abs(c.red() - c.green()) < 12 && std::abs(c.green() - c.blue()) < 12 && c.red() > 60; }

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
    EXPECT_TRUE(greyish(pixel(img, magnetCentre(3)))) << "magnet 3 (along X at y+, z+) is off: " << pixel(img, magnetCentre(3)).name().toStdString();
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
