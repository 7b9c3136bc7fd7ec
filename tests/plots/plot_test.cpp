#include "evmc/cli/plot_forces.h"

#include <QApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

using namespace evmc::app::cli;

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
