#include "evmc/plots/plot_forces.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

using namespace evmc::app::plots;

namespace {
QApplication& qtApp()
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static int argc = 1;
    static char name[] = "plot_tests";
    static char* argv[] = {name, nullptr};
    static QApplication a(argc, argv);
    return a;
}

// Saves one panel with one series and reports how long it took.
double saveOne(const QString& path, Series s, bool logY = false)
{
    Panel p;
    p.title = QStringLiteral("t");
    p.lines = {std::move(s)};
    p.log_y = logY;
    QString error;
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_TRUE(savePanels(path, {p}, 320, 240, &error)) << error.toStdString();
    EXPECT_GT(QFileInfo(path).size(), 0);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

TEST(Plots, DegenerateSeriesStillPlot)
{
    qtApp();
    QTemporaryDir dir;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    saveOne(dir.filePath(QStringLiteral("one.png")), {QStringLiteral("one point"), {1.0}, {2.0}});
    saveOne(dir.filePath(QStringLiteral("flat.png")), {QStringLiteral("constant"), {0, 1, 2, 3}, {5, 5, 5, 5}});
    saveOne(dir.filePath(QStringLiteral("zero.png")), {QStringLiteral("zeros"), {0, 1, 2}, {0, 0, 0}});
    saveOne(dir.filePath(QStringLiteral("nan.png")), {QStringLiteral("nan"), {0, 1, 2}, {nan, nan, nan}});
    saveOne(dir.filePath(QStringLiteral("log.pdf")), {QStringLiteral("log"), {1, 2, 3}, {1e-3, 1e-3, 1e-3}}, true);
    saveOne(dir.filePath(QStringLiteral("normal.png")), {QStringLiteral("normal"), {0.5, 1, 2}, {0.3, 0.2, 0.1}});
}

TEST(Plots, RejectsUnknownExtensions)
{
    qtApp();
    QTemporaryDir dir;
    Panel p;
    p.lines = {{QStringLiteral("x"), {0, 1}, {0, 1}}};
    QString error;
    EXPECT_FALSE(savePanels(dir.filePath(QStringLiteral("a.bmp")), {p}, 100, 100, &error));
    EXPECT_NE(error.indexOf(QStringLiteral(".png or .pdf")), -1);
}

namespace {

// The pixel nearest to a data point's coordinates, and whether `colour` is drawn within 2 pixels.
bool drawnNear(const QImage& image, QPoint at, QColor colour)
{
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QColor c = image.pixelColor(at.x() + dx, at.y() + dy);
            if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                    std::abs(c.blue() - colour.blue()) <
                40)
                return true;
        }
    return false;
}

// The measured points are small grey rings, antialiased: a neutral pixel clearly darker than the
// shaded band (which is lighter than 200) within 2 pixels.
bool darkGreyNear(const QImage& image, QPoint at)
{
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const QColor c = image.pixelColor(at.x() + dx, at.y() + dy);
            if (std::max({c.red(), c.green(), c.blue()}) < 180 && std::abs(c.red() - c.green()) < 12 &&
                std::abs(c.green() - c.blue()) < 12)
                return true;
        }
    return false;
}

QPoint pixelOf(const QCPGraph* g, double x, double y)
{
    return QPoint(int(std::lround(g->keyAxis()->coordToPixel(x))), int(std::lround(g->valueAxis()->coordToPixel(y))));
}

} // namespace

// Values, not presence: the prediction's points and the measured points are drawn at their
// coordinates in the saved PNG, in their colours, and nowhere near them is a point that is not data.
TEST(Plots, TheSavedFileShowsEachDataPointAtItsCoordinates)
{
    qtApp();
    Panel p;
    p.title = QStringLiteral("force against gap");
    p.lines = {{QStringLiteral("prediction"), {1, 2, 3, 4}, {10, 20, 15, 5}}};
    p.measured = groupMeasurements({1.5, 1.5, 3.5}, {2, 4, 6});
    const int w = 480, h = 360;
    QCustomPlot plot;
    drawPanels(plot, {p}, w, h);

    QCPGraph* line = nullptr;
    QCPGraph* raw = nullptr;
    for (int k = 0; k < plot.graphCount(); ++k) {
        if (plot.graph(k)->name() == QStringLiteral("prediction")) line = plot.graph(k);
        if (plot.graph(k)->lineStyle() == QCPGraph::lsNone) raw = plot.graph(k);
    }
    ASSERT_TRUE(line && raw);
    ASSERT_EQ(line->dataCount(), 4);
    EXPECT_DOUBLE_EQ(line->data()->at(1)->key, 2);
    EXPECT_DOUBLE_EQ(line->data()->at(1)->value, 20);
    EXPECT_EQ(raw->dataCount(), 3);

    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("forces.png"));
    QString error;
    ASSERT_TRUE(savePanels(path, {p}, w, h, &error)) << error.toStdString();
    const QImage image(path);
    ASSERT_EQ(image.size(), QSize(w, h));
    const QColor red(200, 30, 30);
    for (int i = 0; i < 4; ++i) {
        const double x = line->data()->at(i)->key, y = line->data()->at(i)->value;
        EXPECT_TRUE(drawnNear(image, pixelOf(line, x, y), red)) << "prediction point " << x << ", " << y;
    }
    for (const auto& [x, y] : std::initializer_list<std::pair<double, double>>{{1.5, 2.0}, {1.5, 4.0}, {3.5, 6.0}})
        EXPECT_TRUE(darkGreyNear(image, pixelOf(raw, x, y))) << "measured point " << x << ", " << y;
    // Far from the line (at x = 4 it is at 5; 20 is the top of the range) nothing red is drawn.
    EXPECT_FALSE(drawnNear(image, pixelOf(line, 4, 20), red));
    EXPECT_FALSE(drawnNear(image, pixelOf(line, 1, 20), red));
    EXPECT_FALSE(darkGreyNear(image, pixelOf(raw, 4, 2))) << "no measurement there";
}

// y_from_zero takes the y axis down to 0 (the phase sweep's force reads against itself); y_headroom
// leaves room above the data for the legend.
TEST(Plots, YAxisFromZeroWithHeadroom)
{
    qtApp();
    Panel p;
    p.lines = {{QStringLiteral("force"), {0, 90, 180}, {300, 50, 400}}};
    QCustomPlot plain;
    drawPanels(plain, {p}, 480, 360);
    const QCPRange a = plain.axisRect()->axis(QCPAxis::atLeft)->range();
    EXPECT_NEAR(a.lower, 50 - 0.05 * 350, 1e-9);
    EXPECT_NEAR(a.upper, 400 + 0.05 * 350, 1e-9);
    p.y_from_zero = true;
    p.y_headroom = 0.3;
    QCustomPlot zero;
    drawPanels(zero, {p}, 480, 360);
    const QCPRange b = zero.axisRect()->axis(QCPAxis::atLeft)->range();
    EXPECT_NEAR(b.lower, -0.05 * 400, 1e-9);
    EXPECT_NEAR(b.upper, 400 + 0.3 * 400, 1e-9);
    EXPECT_NEAR(zero.axisRect()->axis(QCPAxis::atBottom)->range().upper, 180 + 0.05 * 180, 1e-9);
}

TEST(Plots, PdfIsAPdfOfThePlot)
{
    qtApp();
    Panel p;
    p.lines = {{QStringLiteral("x"), {0, 1}, {0, 1}}};
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("a.pdf"));
    QString error;
    ASSERT_TRUE(savePanels(path, {p}, 300, 200, &error)) << error.toStdString();
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF-"));
    EXPECT_TRUE(bytes.trimmed().endsWith("%%EOF"));
    // One page of 300 x 200 points.
    const QRegularExpression page(QStringLiteral("/MediaBox \\[0 0 300(\\.0+)? 200(\\.0+)?\\]"));
    EXPECT_TRUE(page.match(QString::fromLatin1(bytes)).hasMatch());
}
