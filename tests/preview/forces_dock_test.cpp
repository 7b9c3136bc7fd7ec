// The Forces dock, offscreen: predicted curves, measured data with its band, calibration of mu(I),
// exports, and a bad file reported with its line.
#include "evmc/gui/forces_dock.h"
#include "evmc/physics/core_model.h"
#include "evmc/physics/force_model.h"
#include "evmc/physics/permeability.h"

#include <QApplication>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc;

namespace {

QApplication& application()
{
    static int argc = 1;
    static char name[] = "forces_dock_tests";
    static char* argv[] = {name, nullptr};
    static QApplication* a = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return new QApplication(argc, argv);
    }();
    return *a;
}

const QString kMeasured = QStringLiteral(EVMC_SOURCE_DIR "/resources/measurements/synthetic-force-measurements.csv");

} // namespace

TEST(ForcesDock, PredictsWithThePapersMu)
{
    application();
    app::ForcesDock dock;
    EXPECT_DOUBLE_EQ(dock.mu().at(1.2), 874);
    EXPECT_GT(dock.predictedPointCount(), 50);
    EXPECT_EQ(dock.measuredPointCount(), 0);
}

TEST(ForcesDock, LoadsCalibratesAndExports)
{
    application();
    app::ForcesDock dock;
    ASSERT_EQ(dock.loadMeasurements(kMeasured), QString());
    EXPECT_TRUE(dock.hasMeasurements());
    EXPECT_GT(dock.measuredPointCount(), 20);
    ASSERT_EQ(dock.calibrate(), QString());
    ASSERT_TRUE(dock.calibration().has_value());
    // The file states each row's uncertainty (sigma_N), so the dock fits weighted, as
    // 'forces calibrate' does: the same fit as the library's on the same rows (unweighted, the
    // rows give mu(1.2 A) = 330 instead of 402: docs/forces.md).
    EXPECT_TRUE(dock.calibration()->weighted);
    physics::ForceModelOptions air;
    air.core = physics::CoreKind::Air;
    const physics::ForceModel airModel(physics::CoilSpec{}, physics::Arrangement::CubeEdge, air);
    const auto airAt1A = [&](double g) { return std::fabs(airModel.at(g, 1).separation_N); };
    const physics::MeasurementFile file = physics::loadMeasurementsCsv(kMeasured.toStdString());
    ASSERT_TRUE(file.ok());
    const physics::Calibration library = physics::calibrate(file.rows, airAt1A, 2);
    ASSERT_FALSE(library.error.has_value());
    EXPECT_TRUE(library.weighted);
    EXPECT_NEAR(dock.mu().at(1.2), library.mu.at(1.2), 1e-6 * library.mu.at(1.2));
    EXPECT_NEAR(dock.calibration()->r_squared, library.r_squared, 1e-9);

    // The synthetic file was made with the physical core model (the uniformly magnetized rod, one
    // slice) plus 3 % noise (its header says so): fitted unweighted (the same rows without the
    // sigma_N column), where the large forces near contact count most, the fit at 1.2 A lands near
    // that model's force over the air-core force at 0.5 mm.
    QTemporaryDir plainDir;
    ASSERT_TRUE(plainDir.isValid());
    const QString plainPath = plainDir.filePath(QStringLiteral("plain.csv"));
    {
        QFile in(kMeasured), out(plainPath);
        ASSERT_TRUE(in.open(QIODevice::ReadOnly | QIODevice::Text));
        ASSERT_TRUE(out.open(QIODevice::WriteOnly | QIODevice::Text));
        while (!in.atEnd()) {
            QByteArray line = in.readLine();
            if (line.startsWith('#')) continue;
            const qsizetype last = line.lastIndexOf(',');
            ASSERT_GT(last, 0);
            out.write(line.left(last) + '\n'); // drops sigma_N, the last column
        }
    }
    app::ForcesDock plain;
    ASSERT_EQ(plain.loadMeasurements(plainPath), QString());
    ASSERT_EQ(plain.calibrate(), QString());
    ASSERT_TRUE(plain.calibration().has_value());
    EXPECT_FALSE(plain.calibration()->weighted);
    const double truth = physics::MagnetizedCorePair(physics::CoilSpec{}, physics::Arrangement::CubeEdge, 0.5e-3, {}, 1)
                             .separation_N(1.2) /
                         (1.44 * airAt1A(0.5e-3));
    EXPECT_NEAR(plain.mu().at(1.2), truth, truth * 0.1);
    EXPECT_GT(plain.calibration()->r_squared, 0.95);
    // Weighted, the small forces far from contact pull the fit away from the 0.5 mm figure.
    EXPECT_GT(dock.mu().at(1.2), plain.mu().at(1.2) * 1.1);

    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    EXPECT_EQ(dock.exportPlot(dir.filePath(QStringLiteral("f.png"))), QString());
    EXPECT_EQ(dock.exportPlot(dir.filePath(QStringLiteral("f.pdf"))), QString());
    EXPECT_GT(QFile(dir.filePath(QStringLiteral("f.png"))).size(), 1000);
    EXPECT_GT(QFile(dir.filePath(QStringLiteral("f.pdf"))).size(), 1000);
    EXPECT_FALSE(dock.exportPlot(dir.filePath(QStringLiteral("f.bmp"))).isEmpty());
    ASSERT_EQ(dock.exportCsv(dir.filePath(QStringLiteral("f.csv"))), QString());
    QFile csv(dir.filePath(QStringLiteral("f.csv")));
    ASSERT_TRUE(csv.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(csv.readAll());
    EXPECT_TRUE(text.startsWith(QStringLiteral("series,x,x_unit,force_N,sd_N\n")));
    EXPECT_TRUE(text.contains(QStringLiteral("predicted_vs_gap,")));
    EXPECT_TRUE(text.contains(QStringLiteral("predicted_vs_current,")));
    EXPECT_TRUE(text.contains(QStringLiteral("measured,")));
}

TEST(ForcesDock, BadFileIsReportedWithItsLine)
{
    application();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.csv"));
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("current_A,gap_mm,force_N,trial\n1.2,0.5,0.3,1\n1.2,abc,0.2,2\n");
    f.close();
    app::ForcesDock dock;
    const QString e = dock.loadMeasurements(path);
    EXPECT_FALSE(e.isEmpty());
    EXPECT_TRUE(e.contains(QStringLiteral("bad.csv"))) << e.toStdString();
    EXPECT_TRUE(e.contains(QStringLiteral(":3"))) << e.toStdString();
    EXPECT_FALSE(dock.hasMeasurements());
    EXPECT_FALSE(dock.calibrate().isEmpty());
}
