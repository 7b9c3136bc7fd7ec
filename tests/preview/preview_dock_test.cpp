// The Preview dock, offscreen: run, plots, playback, scrub, and the poses it sends the viewport.
#include "evmc/gui/preview_dock.h"

#include "evmc/gui/forces_dock.h"

#include "evmc/preview/fidelity.h"

#include <qcustomplot.h>

#include <QApplication>
#include <QTableWidget>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>

using namespace evmc;

namespace {

QApplication& application()
{
    static int argc = 1;
    static char name[] = "preview_dock_tests";
    static char* argv[] = {name, nullptr};
    static QApplication* a = [] {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return new QApplication(argc, argv);
    }();
    return *a;
}

bool runAndWait(app::PreviewDock& dock)
{
    QSignalSpy done(&dock, &app::PreviewDock::runFinished);
    dock.run();
    return done.wait(60000) && !done.isEmpty();
}

} // namespace

TEST(PreviewDock, RunsThePivotAndPlotsIt)
{
    application();
    app::PreviewDock dock;
    dock.setScript(preview::pivotPrimitive(), 0);
    dock.setEnvironment(preview::Environment::Microgravity);
    QSignalSpy poses(&dock, &app::PreviewDock::posesChanged);
    ASSERT_TRUE(runAndWait(dock));
    ASSERT_TRUE(dock.hasResult());
    EXPECT_TRUE(dock.result()->ok());
    EXPECT_GT(dock.anglePointCount(), 100);
    EXPECT_GT(dock.forcePointCount(), 100);
    EXPECT_TRUE(dock.statusText().contains(QStringLiteral("caught"))) << dock.statusText().toStdString();
    EXPECT_FALSE(poses.isEmpty()); // the start pose went out with the result

    // Scrub to the end: cube 2 sits on cube 1's far face, turned half round about Z relative to it.
    poses.clear();
    dock.seek(1e9);
    ASSERT_EQ(poses.size(), 1);
    const auto list = poses.takeFirst().at(0).value<std::vector<preview::CubePose>>();
    ASSERT_EQ(list.size(), 2u);
    const auto& c1 = list[0];
    const auto& c2 = list[1];
    const double d = norm(c2.position_m - c1.position_m);
    EXPECT_NEAR(d, 0.060, 1e-3);
    // Relative rotation conj(q1) q2: a half turn about Z has w = 0, z = +-1.
    const auto& a = c1.quaternion;
    const auto& b = c2.quaternion;
    const double w = dot(a, b);
    const double z = a.w * b.z - a.z * b.w - a.x * b.y + a.y * b.x;
    EXPECT_NEAR(std::fabs(w), 0, 0.02);
    EXPECT_NEAR(std::fabs(z), 1, 0.02);
}

TEST(PreviewDock, PlaysInSlowMotionAndPauses)
{
    application();
    app::PreviewDock dock;
    dock.setScript(preview::pivotPrimitive(), 0);
    ASSERT_TRUE(runAndWait(dock));
    dock.setSpeed(0.1);
    const double t0 = dock.playbackTime();
    dock.play();
    EXPECT_TRUE(dock.isPlaying());
    QTest::qWait(400);
    dock.pause();
    const double played = dock.playbackTime() - t0;
    // 0.4 s of wall time at a tenth of real time: about 0.04 s of simulation (timers are coarse).
    EXPECT_GT(played, 0.01);
    EXPECT_LT(played, 0.2);
    EXPECT_FALSE(dock.isPlaying());
    const double paused = dock.playbackTime();
    QTest::qWait(100);
    EXPECT_EQ(dock.playbackTime(), paused);
}

TEST(PreviewDock, WholeScriptRunsEveryStep)
{
    application();
    core::Script s = preview::pivotPrimitive();
    core::ScriptStep back = s.steps[0];
    back.request.direction = core::Direction::CW; // and back again
    back.request.cube_id = 2;
    s.steps.push_back(back);
    app::PreviewDock dock;
    dock.setScript(s, 0);
    dock.setWholeScript(true);
    ASSERT_TRUE(runAndWait(dock));
    ASSERT_EQ(dock.result()->maneuvers.size(), 2u);
    EXPECT_TRUE(dock.result()->ok()) << dock.statusText().toStdString();
}

TEST(PreviewDock, ResultsInATableAndTracesWithGapsBetweenManeuvers)
{
    application();
    core::Script s = preview::pivotPrimitive();
    core::ScriptStep back = s.steps[0];
    back.request.direction = core::Direction::CW;
    back.request.cube_id = 2;
    s.steps.push_back(back);
    app::PreviewDock dock;
    dock.setScript(s, 0);
    dock.setWholeScript(true);
    dock.resize(400, 800);
    dock.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dock));
    const QList<QCustomPlot*> plots = dock.findChildren<QCustomPlot*>();
    ASSERT_EQ(plots.size(), 2);
    for (QCustomPlot* p : plots) EXPECT_FALSE(p->legend->visible()) << "no empty legend before a run";
    auto* table = dock.findChild<QTableWidget*>();
    ASSERT_TRUE(table);
    ASSERT_TRUE(runAndWait(dock));
    QTest::qWait(50);
    if (const QString dir = qEnvironmentVariable("EVMC_SCREENSHOT_DIR"); !dir.isEmpty())
        dock.grab().save(dir + QStringLiteral("/preview-dock.png"));
    ASSERT_EQ(table->rowCount(), 2);
    EXPECT_EQ(table->columnCount(), 5);
    EXPECT_EQ(table->item(1, 0)->text(), QStringLiteral("2"));
    EXPECT_EQ(table->item(1, 1)->text(), QStringLiteral("2"));
    EXPECT_EQ(table->item(0, 2)->text(), QStringLiteral("caught"));
    EXPECT_FALSE(table->item(0, 4)->text().isEmpty());
    for (QCustomPlot* p : plots) {
        EXPECT_TRUE(p->legend->visible());
        // The legend sits under the axes, not over the traces.
        EXPECT_GE(p->legend->outerRect().top(), p->axisRect()->outerRect().bottom() - 1);
        EXPECT_GT(p->height(), 150) << "plots keep their height";
        // One gap (a NaN point) between the two maneuvers in the first trace.
        int gaps = 0;
        for (auto it = p->graph(0)->data()->constBegin(); it != p->graph(0)->data()->constEnd(); ++it)
            gaps += std::isnan(it->value) ? 1 : 0;
        EXPECT_EQ(gaps, 1);
        // Launch, Travel and Catch bands for each maneuver, behind the traces.
        int bands = 0;
        for (int k = 0; k < p->itemCount(); ++k) bands += qobject_cast<QCPItemRect*>(p->item(k)) ? 1 : 0;
        EXPECT_GE(bands, 6);
        // The axes leave a margin around the data.
        EXPECT_LT(p->xAxis->range().lower, dock.result()->maneuvers.front().samples.front().t_s);
    }
}

TEST(PreviewDock, RunsWithTheChosenForceLaw)
{
    // The paper's constant mu by default; a calibrated mu(I) once the Forces dock gives one; the
    // physical core: the swing follows the law (half the paper's mu, and the physical core's weaker
    // 0.078 N at 0.5 mm against 0.31 N, swing slower).
    application();
    app::PreviewDock dock;
    dock.setScript(preview::pivotPrimitive(), 0);
    dock.setEnvironment(preview::Environment::Microgravity);
    EXPECT_EQ(dock.law(), app::PreviewDock::Law::PaperMu);
    ASSERT_TRUE(runAndWait(dock));
    const double paper_s = dock.result()->maneuvers.at(0).arrival_s;
    dock.setLaw(app::PreviewDock::Law::Calibrated);
    EXPECT_EQ(dock.law(), app::PreviewDock::Law::PaperMu) << "no calibration given yet";
    physics::MuModel half;
    half.coefficients = {437};
    dock.setCalibratedMu(half);
    dock.setLaw(app::PreviewDock::Law::Calibrated);
    ASSERT_EQ(dock.law(), app::PreviewDock::Law::Calibrated);
    ASSERT_TRUE(runAndWait(dock));
    const double half_s = dock.result()->maneuvers.at(0).arrival_s;
    dock.setLaw(app::PreviewDock::Law::Physical);
    ASSERT_TRUE(runAndWait(dock));
    const double physical_s = dock.result()->maneuvers.at(0).arrival_s;
    EXPECT_GT(paper_s, 0);
    EXPECT_GT(half_s, 1.2 * paper_s);
    EXPECT_GT(physical_s, 1.4 * paper_s);
}

TEST(PreviewDock, NewMeasurementsWithdrawTheCalibratedLaw)
{
    // A fit belongs to the rows it was made from: once the Forces dock loads other measurements,
    // neither it nor the preview may go on using the old fit as if it held.
    application();
    app::ForcesDock forces;
    app::PreviewDock dock;
    QObject::connect(&forces, &app::ForcesDock::calibrated, &dock, &app::PreviewDock::setCalibratedMu);
    QObject::connect(&forces, &app::ForcesDock::calibrationCleared, &dock, &app::PreviewDock::clearCalibratedMu);
    const QString measured = QStringLiteral(EVMC_SOURCE_DIR "/resources/measurements/synthetic-force-measurements.csv");
    const double paperMu = forces.mu().at(1.2);
    ASSERT_EQ(forces.loadMeasurements(measured), QString());
    ASSERT_EQ(forces.calibrate(), QString());
    ASSERT_NE(forces.mu().at(1.2), paperMu);
    dock.setLaw(app::PreviewDock::Law::Calibrated);
    ASSERT_EQ(dock.law(), app::PreviewDock::Law::Calibrated);
    QSignalSpy cleared(&forces, &app::ForcesDock::calibrationCleared);
    ASSERT_EQ(forces.loadMeasurements(measured), QString());
    EXPECT_EQ(cleared.count(), 1);
    EXPECT_FALSE(forces.calibration().has_value());
    EXPECT_DOUBLE_EQ(forces.mu().at(1.2), paperMu);
    EXPECT_EQ(dock.law(), app::PreviewDock::Law::PaperMu);
    dock.setLaw(app::PreviewDock::Law::Calibrated);
    EXPECT_EQ(dock.law(), app::PreviewDock::Law::PaperMu) << "the choice is gone until the next fit";
    ASSERT_EQ(forces.calibrate(), QString());
    dock.setLaw(app::PreviewDock::Law::Calibrated);
    EXPECT_EQ(dock.law(), app::PreviewDock::Law::Calibrated);
}
