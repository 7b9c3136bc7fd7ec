// The window as a user drives it: clicks on cubes and rotation arrows, undo, saving and reopening.
#include "evmc/gui/main_window.h"
#include "evmc/gui/maneuver_dock.h"
#include "evmc/gui/settings_dock.h"
#include "evmc/gui/plan_dialog.h"
#include "evmc/gui/preview_dock.h"
#include "evmc/gui/viewport.h"

#include "test_support.h"
#include "window_shot.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QMimeData>
#include <QPushButton>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::app;

namespace {

class WindowTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::app();
        QSettings().remove(QStringLiteral("window")); // the first start's layout, whatever ran before
        window_ = std::make_unique<MainWindow>();
        window_->setQuiet(true);
        window_->resize(1200, 800);
        window_->show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
        view()->setAnimationSpeed(0); // the model changes at once; the animation has its own tests
    }
    void TearDown() override { window_.reset(); }

    Viewport* view() { return window_->viewport(); }
    Document* doc() { return window_->document(); }

    void load(std::initializer_list<core::Vec3i> cells)
    {
        Project p;
        int id = 1;
        for (const auto& c : cells) {
            core::Cube cube;
            cube.id = id++;
            cube.cell = c;
            p.configuration.add(cube);
        }
        p.script.cubes = p.configuration.cubes();
        doc()->reset(p, QString());
        view()->fitToView();
        QTest::qWait(20);
    }

    void shot(const QString& path) { test::saveWindowShot(*window_, path); }

    void clickAt(const QPointF& p) { QTest::mouseClick(view(), Qt::LeftButton, {}, p.toPoint()); }
    void clickCube(int id) { clickAt(view()->screenPosition(toVector(doc()->lattice().find(id)->cell))); }
    const Viewport::Arrow* arrow(core::Axis axis, core::Direction d)
    {
        for (const auto& a : view()->arrows())
            if (a.request.axis == axis && a.request.direction == d) return &a;
        return nullptr;
    }

    std::unique_ptr<MainWindow> window_;
};

} // namespace

TEST_F(WindowTest, ClickingACubeThenAnArrowPerformsTheManeuverAndUndoRestores)
{
    load({{0, 0, 0}, {1, 0, 0}});
    const core::Lattice before = doc()->lattice();
    clickCube(2);
    ASSERT_EQ(view()->selection(), std::set<int>{2});
    ASSERT_EQ(view()->arrows().size(), 6u);
    const Viewport::Arrow* a = arrow(core::Axis::Z, core::Direction::CCW);
    ASSERT_TRUE(a);
    ASSERT_TRUE(a->resolution.ok()) << "legal arrows show as legal";
    clickAt(a->position);
    EXPECT_EQ(doc()->lattice().find(2)->cell, (core::Vec3i{0, 1, 0})) << "the pivot put cube 2 on top of cube 1";
    EXPECT_TRUE(window_->isWindowModified());
    // Edit > Undo, found by its standard shortcut (other test processes on the same X server
    // may hold the keyboard focus, so the action is triggered rather than the key pressed).
    QAction* undo = nullptr;
    for (QAction* action : window_->findChildren<QAction*>())
        if (action->shortcuts().contains(QKeySequence(QKeySequence::Undo))) undo = action;
    ASSERT_TRUE(undo);
    undo->trigger();
    EXPECT_EQ(doc()->lattice(), before);
}

TEST_F(WindowTest, AnObstructedArrowRefusesShowsWhyAndLightsTheBlockingCell)
{
    // Cube 2's turn about Z (CCW) on cube 1 must sweep cell (2, 1, 0), which cube 6 fills; the
    // other cubes keep everything connected without cube 2.
    load({{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {2, 0, 1}, {2, 1, 1}, {2, 1, 0}, {0, 0, 1}});
    const core::Resolution expected = core::resolve(doc()->lattice(), {2, core::Axis::Z, core::Direction::CCW, 0});
    ASSERT_FALSE(expected.ok());
    ASSERT_EQ(expected.refusal->kind, core::RefusalKind::Obstructed);

    view()->camera().yaw_deg = 200; // look from -z, where cube 2 is in front
    view()->update();
    QTest::qWait(20);
    clickCube(2);
    ASSERT_EQ(view()->selection(), std::set<int>{2});
    const Viewport::Arrow* a = arrow(core::Axis::Z, core::Direction::CCW);
    ASSERT_TRUE(a);
    ASSERT_FALSE(a->resolution.ok());
    EXPECT_TRUE(view()->arrowText(*a).contains(QStringLiteral("not possible"))) << view()->arrowText(*a).toStdString();
    EXPECT_TRUE(view()->arrowText(*a).contains(QStringLiteral("6"))) << "the tooltip names the blocking cube";

    QSignalSpy status(view(), &Viewport::statusMessage);
    const core::Lattice before = doc()->lattice();
    clickAt(a->position);
    EXPECT_EQ(doc()->lattice(), before);
    EXPECT_FALSE(doc()->undoStack()->canUndo());
    ASSERT_GE(status.count(), 1);
    EXPECT_TRUE(status.last().at(0).toString().startsWith(QStringLiteral("Refused:")))
        << status.last().at(0).toString().toStdString();
    ASSERT_EQ(view()->blockingCells().size(), 1u);
    EXPECT_EQ(view()->blockingCells()[0], (core::Vec3i{2, 1, 0}));
}

TEST_F(WindowTest, EditModeAddsOnTheClickedFaceAndRemoves)
{
    load({{0, 0, 0}});
    view()->setMode(Viewport::Mode::AddCubes);
    // The top face of cube 1, seen from above the horizon.
    clickAt(view()->screenPosition(QVector3D(0, 0.45f, 0)));
    ASSERT_EQ(doc()->lattice().size(), 2u);
    EXPECT_EQ(doc()->lattice().idAt({0, 1, 0}), 2);
    view()->setMode(Viewport::Mode::RemoveCubes);
    clickCube(2);
    EXPECT_EQ(doc()->lattice().size(), 1u);
    doc()->undoStack()->undo();
    doc()->undoStack()->undo();
    EXPECT_EQ(doc()->lattice().size(), 1u);
    EXPECT_EQ(doc()->lattice().find(1)->cell, (core::Vec3i{0, 0, 0}));
}

TEST_F(WindowTest, SavedProjectReopensIdentical)
{
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/scripts/four-cube-demo.json"), false));
    ASSERT_TRUE(window_->maneuverDock()->step());
    const Project before = doc()->project();
    EXPECT_EQ(before.next_step, 1);
    EXPECT_EQ(doc()->undoStack()->count(), 0) << "running a step is not an edit";
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("demo.evmc"));
    ASSERT_TRUE(window_->saveTo(path));
    EXPECT_FALSE(window_->isWindowModified());
    window_->newProject();
    EXPECT_NE(doc()->project(), before);
    ASSERT_TRUE(window_->openFile(path, false));
    EXPECT_EQ(doc()->project(), before);
    EXPECT_EQ(doc()->filePath(), path);
}

TEST_F(WindowTest, ManeuverDockStepsShowsPhasesAndMarksARefusedStepInPlace)
{
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/scripts/pivot.json"), false));
    ManeuverDock* dock = window_->maneuverDock();
    EXPECT_GT(dock->phaseAssignmentCount(), 0) << "the next maneuver's magnet assignments are listed";
    // Edit the configuration so that the script's step cannot run: a cube in cube 2's path.
    ASSERT_EQ(doc()->addCube({1, 1, 0}), QString());
    EXPECT_TRUE(dock->stepMarkedIllegal(0));
    EXPECT_TRUE(dock->stepText(0).contains(QStringLiteral("step 1 illegal"))) << dock->stepText(0).toStdString();
    EXPECT_FALSE(dock->step());
    EXPECT_EQ(doc()->currentStep(), 0);
    doc()->undoStack()->undo();
    EXPECT_FALSE(dock->stepMarkedIllegal(0));
    EXPECT_TRUE(dock->step());
    EXPECT_EQ(doc()->currentStep(), 1);
    dock->reset();
    EXPECT_EQ(doc()->currentStep(), 0);
    EXPECT_EQ(doc()->lattice(), doc()->script().initialLattice());
}

// Not a check: with EVMC_SCREENSHOT_DIR set, saves pictures of the window for the documentation.
TEST_F(WindowTest, Screenshots)
{
    const QString dir = qEnvironmentVariable("EVMC_SCREENSHOT_DIR");
    if (dir.isEmpty()) GTEST_SKIP() << "set EVMC_SCREENSHOT_DIR to save screenshots";
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/scripts/four-cube-demo.json"), false));
    view()->setShowMagnets(true);
    view()->setAnimationSpeed(1.0);
    const core::Cube* c = doc()->lattice().find(doc()->script().steps[0].request.cube_id);
    ASSERT_TRUE(c);
    view()->setSelection({c->id});
    QTest::qWait(50);
    shot(dir + QStringLiteral("/main-window.png"));
    view()->setShowMagnets(false);
    view()->setShowRequirements(true);
    QTest::qWait(50);
    shot(dir + QStringLiteral("/occupancy.png"));
    view()->setShowMagnets(true);
    view()->setShowRequirements(false);
    window_->maneuverDock()->step();
    QTest::qWait(700);
    shot(dir + QStringLiteral("/maneuver.png"));
    // The Preview dock (environment, force law, scope) in front of the right-hand column.
    auto* preview = window_->findChild<PreviewDock*>();
    ASSERT_TRUE(preview);
    QWidget* w = preview;
    while (w && !qobject_cast<QDockWidget*>(w)) w = w->parentWidget();
    ASSERT_TRUE(w);
    static_cast<QDockWidget*>(w)->raise();
    QTest::qWait(50);
    shot(dir + QStringLiteral("/preview-dock.png"));

    // Plan to Target: the dialog over the window's right side, the target's ghost in the view.
    ASSERT_TRUE(window_->openFile(test::sourcePath("resources/shapes/chair.json"), false));
    view()->setSelection({});
    PlanDialog dialog(doc()->lattice(), window_.get());
    window_->attachPlanDialog(dialog);
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    QTest::qWait(100);
    QPixmap pix = window_->grab();
    {
        QPainter p(&pix);
        p.drawImage(view()->mapTo(window_.get(), QPoint(0, 0)), view()->grabFramebuffer());
        p.drawPixmap(window_->mapFromGlobal(dialog.mapToGlobal(QPoint(0, 0))), dialog.grab());
    }
    pix.save(dir + QStringLiteral("/plan-dialog.png"));
    dialog.close();
    view()->setTargetGhost({});
}

TEST_F(WindowTest, AnimationRunsAndEnds)
{
    load({{0, 0, 0}, {1, 0, 0}});
    view()->setAnimationSpeed(8.0);
    QSignalSpy finished(view(), &Viewport::animationFinished);
    ASSERT_TRUE(view()->runManeuver({2, core::Axis::Z, core::Direction::CCW, 0}).ok());
    EXPECT_TRUE(view()->isAnimating());
    // About half a second of animation at 8x; the limit only bounds a hang (llvmpipe on a loaded
    // machine can be many times slower than real time).
    EXPECT_TRUE(finished.wait(30000));
    EXPECT_FALSE(view()->isAnimating());
}

TEST_F(WindowTest, SettingsPersistAndReachTheViewport)
{
    SettingsDock* settings = window_->settingsDock();
    auto* ids = settings->findChildren<QCheckBox*>().at(0);
    const bool before = settings->showCubeIds();
    ids->setChecked(!before);
    settings->setAnimationSpeed(2.5);
    SettingsDock again;
    EXPECT_EQ(again.showCubeIds(), !before);
    EXPECT_DOUBLE_EQ(again.animationSpeed(), 2.5);
    auto* fidelity = settings->findChildren<QComboBox*>().at(0);
    fidelity->setCurrentIndex(fidelity->currentIndex() == 0 ? 1 : 0);
    EXPECT_EQ(view()->fidelity(), settings->fidelity());
    EXPECT_EQ(SettingsDock().fidelity(), settings->fidelity());
}

TEST_F(WindowTest, SavedFilesJoinTheRecentListAndDroppedFilesOpen)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("recent.evmc"));
    ASSERT_TRUE(window_->saveTo(path));
    EXPECT_EQ(QSettings().value(QStringLiteral("files/recent")).toStringList().value(0),
              QFileInfo(path).absoluteFilePath());

    QMimeData mime;
    mime.setUrls({QUrl::fromLocalFile(test::sourcePath("resources/shapes/chair.json"))});
    // As a drag manager delivers it: enter, then drop.
    QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &enter);
    EXPECT_TRUE(enter.isAccepted()) << "a local file is accepted";
    QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(window_.get(), &drop);
    EXPECT_TRUE(drop.isAccepted());
    EXPECT_EQ(doc()->lattice().size(), 19u)
        << "the chair has 19 cubes; " << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(WindowTest, TheViewFramesATargetGhostAndTheShownRequirements)
{
    load({{0, 0, 0}, {1, 0, 0}});
    auto inside = [&](const core::Vec3i& cell) {
        const QPointF p = view()->screenPosition(toVector(cell));
        return QRectF(QPointF(0, 0), QSizeF(view()->size())).contains(p);
    };
    const core::Vec3i far{12, 0, 7};
    ASSERT_FALSE(inside(far)) << "the test needs a cell out of sight at first";
    view()->setTargetGhost({far, {12, 1, 7}});
    EXPECT_TRUE(inside(far)) << "the ghost is brought into view";
    EXPECT_TRUE(inside({0, 0, 0}));
    view()->setTargetGhost({});
    EXPECT_TRUE(view()->targetGhost().empty());
    EXPECT_FALSE(inside(far)) << "cleared, the view frames the cubes again";
}

TEST(WindowLayout, DockSizesAndPlacesPersistAcrossStarts)
{
    test::app();
    QSettings().clear();
    QByteArray saved;
    int width = 0;
    {
        MainWindow first;
        first.setQuiet(true);
        first.resize(1100, 700); // not the default size, so that the restored one is seen
        first.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
        auto* link = first.findChild<QDockWidget*>(QStringLiteral("LinkDock"));
        auto* maneuvers = first.findChild<QDockWidget*>(QStringLiteral("ManeuversDock"));
        ASSERT_TRUE(link && maneuvers);
        // The user widens the left column and floats nothing; Ctrl+Q closes and saves the layout.
        const int fitted = maneuvers->width();
        first.resizeDocks({maneuvers}, {fitted + 60}, Qt::Horizontal);
        QTest::qWait(50);
        width = maneuvers->width();
        ASSERT_GT(width, fitted + 40) << "the column was widened";
        first.activateWindow();
        ASSERT_TRUE(QTest::qWaitForWindowActive(&first));
        QElapsedTimer quit;
        quit.start();
        QTest::keyClick(&first, Qt::Key_Q, Qt::ControlModifier);
        EXPECT_FALSE(first.isVisible()) << "Ctrl+Q closes the window";
        std::printf("Ctrl+Q to closed: %lld ms\n", static_cast<long long>(quit.elapsed()));
        saved = QSettings().value(QStringLiteral("window/state")).toByteArray();
    }
    ASSERT_FALSE(saved.isEmpty()) << "closing saves the layout";
    MainWindow second;
    second.setQuiet(true);
    second.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
    QTest::qWait(50);
    auto* maneuvers = second.findChild<QDockWidget*>(QStringLiteral("ManeuversDock"));
    ASSERT_TRUE(maneuvers);
    EXPECT_NEAR(maneuvers->width(), width, 2) << "the widened column comes back";
    EXPECT_EQ(second.dockWidgetArea(maneuvers), Qt::LeftDockWidgetArea);
    EXPECT_EQ(second.size(), QSize(1100, 700));
    QSettings().clear(); // the other tests start from the first start's layout
}

TEST_F(WindowTest, StopIsEnabledOnlyWhileSomethingRuns)
{
    load({{0, 0, 0}, {1, 0, 0}});
    clickCube(2);
    const Viewport::Arrow* a = arrow(core::Axis::Z, core::Direction::CCW);
    ASSERT_TRUE(a && a->resolution.ok());
    clickAt(a->position); // records the pivot (at speed 0: no animation)
    doc()->setCurrentStep(0);
    ManeuverDock* dock = window_->maneuverDock();
    QAction* stop = dock->transportActions().at(2);
    auto* stopButton = dock->findChild<QPushButton*>(QStringLiteral("transport:Stop"));
    EXPECT_FALSE(stop->isEnabled()) << "nothing runs";
    view()->setAnimationSpeed(1);
    QSignalSpy finished(view(), &Viewport::animationFinished);
    ASSERT_TRUE(dock->step());
    EXPECT_TRUE(view()->isAnimating());
    EXPECT_TRUE(stop->isEnabled()) << "the maneuver animates";
    ASSERT_TRUE(stopButton);
    EXPECT_TRUE(stopButton->isEnabled());
    ASSERT_TRUE(finished.wait(10000));
    EXPECT_FALSE(stop->isEnabled()) << "the animation is over";
    EXPECT_FALSE(stopButton->isEnabled());
}
