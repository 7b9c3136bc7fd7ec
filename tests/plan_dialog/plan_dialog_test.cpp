#include "evmc/gui/plan_dialog.h"

#include "evmc/core/replay.h"

#include "evmc/core/script.h"

#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace evmc;

namespace {

QApplication& qtApp()
{
    static int argc = 1;
    static char name[] = "plan_dialog_tests";
    static char* argv[] = {name, nullptr};
    qputenv("QT_QPA_PLATFORM", "offscreen");
    static QApplication a(argc, argv);
    return a;
}

core::Lattice line(int n)
{
    core::Lattice l;
    for (int k = 0; k < n; ++k) l.add({k + 1, {k, 0, 0}, {}, 0});
    return l;
}

} // namespace

TEST(PlanDialog, PlansInTheBackgroundAndReturnsAReplayableScript)
{
    qtApp();
    QTemporaryDir dir;
    const QString target = dir.filePath(QStringLiteral("l.json"));
    {
        QFile f(target);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        // An L of four cubes: the line's end cube has to climb.
        f.write(R"({"format": "evmc-shape", "version": 1, "cubes": [
          {"id": 1, "cell": [0, 0, 0]}, {"id": 2, "cell": [1, 0, 0]},
          {"id": 3, "cell": [2, 0, 0]}, {"id": 4, "cell": [2, 1, 0]}]})");
    }
    const core::Lattice start = line(4);
    app::PlanDialog dialog(start);
    ASSERT_TRUE(dialog.setTargetFile(target));
    QSignalSpy finished(&dialog, &app::PlanDialog::planFinished);
    dialog.startPlanning();
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_TRUE(finished.takeFirst().at(0).toBool());
    auto* buttons = dialog.findChild<QDialogButtonBox*>();
    ASSERT_TRUE(buttons);
    EXPECT_EQ(buttons->button(QDialogButtonBox::Cancel)->text(), QStringLiteral("Close"))
        << "nothing to cancel after a plan";
    ASSERT_TRUE(dialog.result().has_value());
    const core::Script& s = *dialog.result();
    EXPECT_EQ(s.cubes, start.cubes());
    ASSERT_FALSE(s.steps.empty());
    const core::ReplayResult r = core::replay(s);
    ASSERT_TRUE(r.ok());
    // Every cube on the target where the planner placed it, and the replay ends exactly there.
    const auto& placed = dialog.planResult().placed_target;
    ASSERT_EQ(placed.size(), 4u);
    EXPECT_EQ(core::countMatched(r.final, placed, false), 4);
    EXPECT_EQ(r.final, dialog.planResult().final);
}

TEST(PlanDialog, RefusesATargetOfAnotherSize)
{
    qtApp();
    app::PlanDialog dialog(line(3));
    EXPECT_TRUE(dialog.setTargetFile(QStringLiteral(":/shapes/chair.json")));
    QSignalSpy finished(&dialog, &app::PlanDialog::planFinished);
    dialog.startPlanning(); // the Plan button is disabled; a call does nothing either
    EXPECT_FALSE(finished.wait(300));
}

TEST(PlanDialog, ProposesAnotherShapeThanTheCurrentOne)
{
    qtApp();
    const core::LoadResult chair = core::loadFile(EVMC_SOURCE_DIR "/resources/shapes/chair.json");
    ASSERT_TRUE(chair.script);
    app::PlanDialog dialog(chair.script->initialLattice());
    auto* box = dialog.findChild<QComboBox*>();
    ASSERT_TRUE(box);
    EXPECT_FALSE(box->currentData().toString().contains(QStringLiteral("chair"))) << box->currentText().toStdString();
    EXPECT_TRUE(box->currentData().toString().startsWith(QStringLiteral(":/shapes/")));
}
