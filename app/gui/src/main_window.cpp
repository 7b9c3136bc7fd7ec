#include "evmc/gui/main_window.h"

#include "evmc/text/core_text.h"
#include "evmc/gui/maneuver_dock.h"
#include "evmc/gui/settings_dock.h"
#include "evmc/gui/viewport.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QShowEvent>
#include <QTabBar>
#include <QStatusBar>
#include <QUndoStack>

#include "evmc/gui/forces_dock.h"
#include "evmc/gui/link_dock.h"
#include "evmc/gui/plan_dialog.h"
#include "evmc/gui/preview_dock.h"

namespace evmc::app {

namespace {
constexpr int kMaxRecent = 8;
[[maybe_unused]] constexpr double kCubeEdge_m = 0.060; // an ElectroVoxel's edge: one lattice cell
const QString kProjectSuffix = QStringLiteral("evmc");

QString fileFilter()
{
    return MainWindow::tr("EVMC projects (*.evmc);;Scripts and shapes (*.json *.csv);;All files (*)");
}
} // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    setDockNestingEnabled(true);
    // The right-hand panels are tabs along the window's edge: four names side by side under a
    // column of panel width would be cut off in the longer languages.
    setTabPosition(Qt::RightDockWidgetArea, QTabWidget::East);
    viewport_ = new Viewport(&doc_, this);
    setCentralWidget(viewport_);

    maneuvers_ = new ManeuverDock(&doc_, viewport_, this);
    settings_ = new SettingsDock(this);
    createMenus();
    addPanel(QStringLiteral("ManeuversDock"), tr("Maneuvers"), maneuvers_, Qt::LeftDockWidgetArea);
    QDockWidget* settingsDock =
        addPanel(QStringLiteral("SettingsDock"), tr("Settings"), settings_, Qt::RightDockWidgetArea);
    {
        link_ = new LinkDock(&doc_, this);
        tabifyDockWidget(settingsDock,
                         addPanel(QStringLiteral("LinkDock"), tr("Link"), link_, Qt::RightDockWidgetArea));
        // The viewport follows the run: the document moves to the step executing, the view shows
        // the maneuver where the transmitter's slot reports put it.
        connect(link_, &LinkDock::flightPosition, this, [this](int step, double t_s) {
            viewport_->showFlight(step, t_s);
            doc_.setCurrentStep(step);
            statusBar()->showMessage(link_->progressText());
        });
        connect(link_, &LinkDock::flightEnded, this, [this](bool completed, int step) {
            doc_.setCurrentStep(completed ? step + 1 : step);
            viewport_->endFlight(completed);
            statusBar()->showMessage(completed ? tr("The run is complete.")
                                               : tr("The run stopped at step %1; every magnet is off.").arg(step + 1),
                                     10000);
        });
    }
    {
        auto* preview = new PreviewDock(this);
        tabifyDockWidget(settingsDock,
                         addPanel(QStringLiteral("PreviewDock"), tr("Preview"), preview, Qt::RightDockWidgetArea));
        preview->attach(&doc_);
        // The simulated poses (centre in metres, rotation as a world quaternion) drawn in the
        // viewport in cell units.
        connect(preview, &PreviewDock::posesChanged, this, [this](const std::vector<preview::CubePose>& poses) {
            std::map<int, QMatrix4x4> m;
            for (const auto& p : poses) {
                QMatrix4x4 t;
                t.translate(QVector3D(float(p.position_m.x), float(p.position_m.y), float(p.position_m.z)) /
                            float(kCubeEdge_m));
                t.rotate(QQuaternion(float(p.quaternion.w), float(p.quaternion.x), float(p.quaternion.y),
                                     float(p.quaternion.z)));
                m[p.cube_id] = t;
            }
            viewport_->setPoseOverrides(m);
        });
        connect(preview, &PreviewDock::statusMessage, this,
                [this](const QString& t) { statusBar()->showMessage(t, 8000); });
    }
    auto* forces = new ForcesDock(this);
    tabifyDockWidget(settingsDock,
                     addPanel(QStringLiteral("ForcesDock"), tr("Forces"), forces, Qt::RightDockWidgetArea));
    // The Forces dock's calibrated mu(I) becomes a force law of the preview, until it no longer holds.
    if (auto* preview = findChild<PreviewDock*>()) {
        connect(forces, &ForcesDock::calibrated, preview, &PreviewDock::setCalibratedMu);
        connect(forces, &ForcesDock::calibrationCleared, preview, &PreviewDock::clearCalibratedMu);
    }
    // The panels of the other features share the right-hand column as tabs; Settings shows first.
    settingsDock->raise();
    // The first layout leaves the viewport most of the window; the saved one replaces it below.

    viewport_->setFidelity(settings_->fidelity());
    viewport_->setShowCubeIds(settings_->showCubeIds());
    viewport_->setShowMagnets(settings_->showMagnets());
    viewport_->setShowRequirements(settings_->showRequirements());
    viewport_->setAnimationSpeed(settings_->animationSpeed());
    maneuvers_->setSpeed(settings_->animationSpeed());
    connect(maneuvers_, &ManeuverDock::speedChanged, viewport_, &Viewport::setAnimationSpeed);
    connect(maneuvers_, &ManeuverDock::recordingChanged, viewport_, &Viewport::setRecording);
    connect(settings_, &SettingsDock::fidelityChanged, viewport_, &Viewport::setFidelity);
    connect(settings_, &SettingsDock::showCubeIdsChanged, viewport_, &Viewport::setShowCubeIds);
    connect(settings_, &SettingsDock::showMagnetsChanged, viewport_, &Viewport::setShowMagnets);
    connect(settings_, &SettingsDock::showRequirementsChanged, viewport_, &Viewport::setShowRequirements);
    connect(settings_, &SettingsDock::animationSpeedChanged, maneuvers_, &ManeuverDock::setSpeed);
    connect(maneuvers_, &ManeuverDock::speedChanged, settings_, &SettingsDock::setAnimationSpeed);
    connect(settings_, &SettingsDock::languageChanged, this, [this] {
        statusBar()->showMessage(tr("The new language applies from the next start."), 5000);
        if (quiet_) return;
        // Every text is set once, when the widgets are made: a new language needs a new start.
        if (QMessageBox::question(this, tr("Language"), tr("Restart EVMC now in the new language?")) !=
                QMessageBox::Yes ||
            !maybeSave())
            return;
        if (QProcess::startDetached(QCoreApplication::applicationFilePath(), {})) {
            restarting_ = true;
            close();
        }
    });
    connect(maneuvers_, &ManeuverDock::openBuiltIn, this, [this](const QString& path) {
        if (openFile(path)) doc_.setFilePath(QString()); // a built-in is saved under a new name
    });
    connect(maneuvers_, &ManeuverDock::openScriptRequested, this, &MainWindow::open);
    connect(maneuvers_, &ManeuverDock::statusMessage, this,
            [this](const QString& t) { statusBar()->showMessage(t, 8000); });
    connect(viewport_, &Viewport::statusMessage, this, [this](const QString& t) { statusBar()->showMessage(t, 8000); });
    connect(viewport_, &Viewport::startEditRefused, this, [this] {
        if (quiet_) return;
        const auto answer = QMessageBox::question(
            this, tr("Edit the start"),
            tr("Cubes are added, removed and moved in the start configuration, before step 1; the view shows the "
               "configuration before step %1.\n\nMake this configuration the new start? The steps before it leave the "
               "script (Undo brings them back).")
                .arg(doc_.currentStep() + 1),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
        if (answer == QMessageBox::Yes) doc_.makeCurrentTheStart();
    });
    connect(&doc_, &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(&doc_, &Document::fileChanged, this, &MainWindow::updateTitle);

    resize(1280, 800);
    QSettings s;
    restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
    // Without a saved layout the dock columns get their width once the window has its size.
    // (Sizing them before restoreState too: a restored layout keeps its dock widths only then.)
    fitDockColumns();
    // A layout saved in another language has columns sized for its texts: fit them again.
    layoutLanguage_ = SettingsDock::savedLanguage(); // the language this run shows
    fitColumnsOnShow_ = !restoreState(s.value(QStringLiteral("window/state")).toByteArray()) ||
                        s.value(QStringLiteral("window/language")).toString() != layoutLanguage_;
    statusBar()->showMessage(tr("Ready. Open a project or pick a built-in script in the Maneuvers dock."));
    // The first start shows a built-in script, something to turn and fly at once; later starts
    // begin with a new project.
    const bool firstStart = !s.contains(QStringLiteral("window/state"));
    if (firstStart && openFile(QStringLiteral(":/scripts/four-cube-demo.json"), false))
        doc_.setFilePath(QString());
    else
        newProject();
}

QDockWidget* MainWindow::addPanel(const QString& objectName, const QString& title, QWidget* panel,
                                  Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    auto* scroll = new QScrollArea(dock);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // A box is never squeezed below its text: the panels' minimum sizes then set the column's
    // width (see the constructor) and nothing is cut off.
    for (QComboBox* box : panel->findChildren<QComboBox*>()) {
        box->setSizePolicy(QSizePolicy::MinimumExpanding, box->sizePolicy().verticalPolicy());
        if (!box->isEditable()) box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    }
    scroll->setWidget(panel);
    dock->setWidget(scroll);
    addDockWidget(area, dock);
    panelsMenu_->addAction(dock->toggleViewAction());
    // A panel added after the window state was restored gets its saved place back.
    restoreDockWidget(dock);
    return dock;
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&New"), QKeySequence::New, this, &MainWindow::newProject);
    file->addAction(tr("&Open..."), QKeySequence::Open, this, &MainWindow::open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
    file->addAction(tr("Save &As..."), QKeySequence::SaveAs, this, &MainWindow::saveAs);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    quit->setMenuRole(QAction::QuitRole);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    auto* modes = new QActionGroup(this);
    auto mode = [&](const QString& text, const QKeySequence& key, Viewport::Mode m) {
        QAction* a = edit->addAction(text);
        a->setCheckable(true);
        a->setShortcut(key);
        a->setChecked(m == Viewport::Mode::Maneuver);
        modes->addAction(a);
        connect(a, &QAction::triggered, this, [this, m] { viewport_->setMode(m); });
    };
    mode(tr("&Maneuver Mode (select, then click an arrow)"), QKeySequence(Qt::Key_M), Viewport::Mode::Maneuver);
    mode(tr("&Add Cubes (click a face)"), QKeySequence(Qt::Key_A), Viewport::Mode::AddCubes);
    mode(tr("Remo&ve Cubes (click a cube)"), QKeySequence(Qt::Key_R), Viewport::Mode::RemoveCubes);
    edit->addSeparator();
    edit->addAction(tr("&Delete Selection"), QKeySequence::Delete, viewport_, &Viewport::removeSelection);
    edit->addAction(tr("Select &None"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), this,
                    [this] { viewport_->setSelection({}); });

    edit->addSeparator();
    edit->addAction(tr("&Plan to Target..."), QKeySequence(Qt::CTRL | Qt::Key_P), this, [this] {
        PlanDialog dialog(doc_.lattice(), this);
        attachPlanDialog(dialog);
        const int answer = dialog.exec();
        viewport_->setTargetGhost({});
        if (answer != QDialog::Accepted || !dialog.result()) return;
        // The plan becomes the project's script, starting from the configuration as it stands.
        const int n = int(dialog.result()->steps.size());
        doc_.replaceScript(*dialog.result(), tr("Plan of %n maneuver(s)", nullptr, n));
        statusBar()->showMessage(tr("Planned %n maneuver(s)", nullptr, n), 8000);
    });

    QMenu* scriptMenu = menuBar()->addMenu(tr("&Script"));
    scriptMenu->addAction(maneuvers_->recordAction());
    scriptMenu->addSeparator();
    for (QAction* a : maneuvers_->stepActions())
        if (a != maneuvers_->recordAction()) scriptMenu->addAction(a);
    scriptMenu->addSeparator();
    scriptMenu->addActions(maneuvers_->transportActions());
    scriptMenu->addSeparator();
    scriptMenu->addAction(tr("Make This Configuration the &Start"), this, [this] {
        const QString why = doc_.makeCurrentTheStart();
        statusBar()->showMessage(why.isEmpty() ? tr("The configuration shown is the new start.") : why, 8000);
    });
    scriptMenu->addAction(tr("&Export Script..."), QKeySequence(Qt::CTRL | Qt::Key_E), this, &MainWindow::exportScript);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->addAction(tr("&Fit to View"), QKeySequence(Qt::Key_F), viewport_, &Viewport::fitToView);
    viewMenu_->addSeparator();
    panelsMenu_ = viewMenu_->addMenu(tr("&Panels"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About EVMC"), this, &MainWindow::about)->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt)->setMenuRole(QAction::AboutQtRole);
}

void MainWindow::showError(const QString& title, const QString& text)
{
    statusBar()->showMessage(text, 15000);
    if (!quiet_) QMessageBox::warning(this, title, text);
}

void MainWindow::updateTitle()
{
    const QString name = doc_.filePath().isEmpty() ? tr("Untitled") : QFileInfo(doc_.filePath()).fileName();
    setWindowTitle(tr("%1[*] - EVMC").arg(name));
    setWindowModified(doc_.isModified());
}

bool MainWindow::maybeSave()
{
    if (!doc_.isModified() || quiet_) return true;
    const auto answer =
        QMessageBox::warning(this, tr("Unsaved changes"), tr("The project has unsaved changes. Save them first?"),
                             QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void MainWindow::newProject()
{
    if (!maybeSave()) return;
    Project p;
    core::Cube c;
    c.id = 1;
    p.configuration.add(c);
    p.script.cubes = p.configuration.cubes();
    p.script.name = tr("Untitled").toStdString();
    doc_.reset(p, QString());
}

void MainWindow::open()
{
    if (!maybeSave()) return;
    const QString dir = QSettings().value(QStringLiteral("files/lastDir")).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open"), dir, fileFilter());
    if (!path.isEmpty()) openFile(path, false);
}

bool MainWindow::openFile(const QString& path, bool ask)
{
    if (ask && !maybeSave()) return false;
    const ProjectLoad r = loadProjectOrScript(path);
    if (!r.ok()) {
        QStringList lines;
        for (const auto& d : r.errors) lines << translated(d);
        showError(tr("Cannot open %1").arg(QFileInfo(path).fileName()), lines.join(QLatin1Char('\n')));
        return false;
    }
    const bool isProject = path.endsWith(QLatin1Char('.') + kProjectSuffix, Qt::CaseInsensitive);
    // A script or shape becomes a new project: saving asks for a project file name.
    doc_.reset(*r.project, isProject ? path : QString());
    if (!doc_.loadNote().isEmpty()) {
        statusBar()->showMessage(doc_.loadNote(), 15000);
        return true;
    }
    if (!path.startsWith(QLatin1Char(':'))) {
        addRecent(path);
        QSettings().setValue(QStringLiteral("files/lastDir"), QFileInfo(path).absolutePath());
    }
    statusBar()->showMessage(
        tr("Opened %1: %Ln cube(s)", nullptr, int(doc_.lattice().size())).arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::save()
{
    if (doc_.filePath().isEmpty()) return saveAs();
    return saveTo(doc_.filePath());
}

bool MainWindow::saveAs()
{
    QString path =
        QFileDialog::getSaveFileName(this, tr("Save As"), QSettings().value(QStringLiteral("files/lastDir")).toString(),
                                     tr("EVMC projects (*.evmc)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + kProjectSuffix;
    return saveTo(path);
}

bool MainWindow::saveTo(const QString& path)
{
    const QString error = saveProject(doc_.project(), path);
    if (!error.isEmpty()) {
        showError(tr("Save failed"), error);
        return false;
    }
    doc_.setFilePath(path);
    doc_.markSaved();
    addRecent(path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

bool MainWindow::exportScript()
{
    QSettings s;
    const QString dir = s.value(QStringLiteral("files/lastDir")).toString();
    QString path = QFileDialog::getSaveFileName(this, tr("Export Script"), dir, tr("Scripts (*.json)"));
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".json");
    return exportScriptTo(path);
}

bool MainWindow::exportScriptTo(const QString& path)
{
    const QString error = app::exportScript(doc_.script(), path);
    if (!error.isEmpty()) {
        showError(tr("Export failed"), error);
        return false;
    }
    QString note;
    if (doc_.firstIllegalStep() >= 0)
        note = QLatin1Char(' ') + tr("(step %1 is illegal: run-script stops there)").arg(doc_.firstIllegalStep() + 1);
    statusBar()->showMessage(tr("Exported %1").arg(QFileInfo(path).fileName()) + note, 8000);
    return true;
}

void MainWindow::addRecent(const QString& path)
{
    QSettings s;
    QStringList list = s.value(QStringLiteral("files/recent")).toStringList();
    const QString abs = QFileInfo(path).absoluteFilePath();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > kMaxRecent) list.removeLast();
    s.setValue(QStringLiteral("files/recent"), list);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    const QStringList list = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (int k = 0; k < list.size(); ++k) {
        const QString path = list[k];
        recentMenu_
            ->addAction(QStringLiteral("&%1 %2").arg(k + 1).arg(QFileInfo(path).fileName()), this,
                        [this, path] { openFile(path); })
            ->setToolTip(path);
    }
    recentMenu_->setEnabled(!list.isEmpty());
}

void MainWindow::about()
{
    QMessageBox::about(
        this, tr("About EVMC"),
        tr("<h3>EVMC %1</h3><p>ElectroVoxel Mission Control: design lattices of ElectroVoxel cubes, "
           "script their pivots and traversals, see every electromagnet each phase switches, and "
           "stream the commands to the cubes.</p><p>After Nisser et al., <i>ElectroVoxel: "
           "Electromagnetically Actuated Pivoting for Scalable Modular Self-Reconfigurable Robots</i> (ICRA 2022).</p>")
            .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::attachPlanDialog(PlanDialog& dialog)
{
    // The target's cells stand in the viewport as a ghost while the dialog is open; the dialog
    // sits at the window's right edge so they stay in sight.
    connect(&dialog, &PlanDialog::targetPlaced, viewport_, &Viewport::setTargetGhost);
    dialog.placeTarget();
    dialog.adjustSize();
    dialog.move(mapToGlobal(QPoint(width() - dialog.width() - 24, menuBar()->height() + 24)));
}

void MainWindow::fitDockColumns()
{
    // Each dock column as wide as its widest panel needs: the panels' forms put a field under its
    // label when a row is too long, so the minimum size is enough, and a narrower column would
    // need a horizontal scroll bar and cut controls off.
    auto columnWidth = [this](Qt::DockWidgetArea area) {
        int w = 0;
        for (QDockWidget* d : findChildren<QDockWidget*>())
            if (auto* scroll = qobject_cast<QScrollArea*>(d->widget());
                scroll && scroll->widget() && dockWidgetArea(d) == area)
                w = std::max(w, scroll->widget()->minimumSizeHint().width() +
                                    scroll->verticalScrollBar()->sizeHint().width() + 2 * scroll->frameWidth() +
                                    12); // the dock's own margins
        // The tabs along the edge take their share of the column (Qt lays them out inside it).
        int tabs = 0;
        for (QTabBar* bar : findChildren<QTabBar*>())
            if (area == Qt::RightDockWidgetArea && bar->shape() == QTabBar::RoundedEast && bar->count() > 0)
                tabs = std::max(tabs, bar->sizeHint().width());
        return w + tabs;
    };
    QDockWidget* maneuverDock = findChild<QDockWidget*>(QStringLiteral("ManeuversDock"));
    QDockWidget* settingsDock = findChild<QDockWidget*>(QStringLiteral("SettingsDock"));
    if (!maneuverDock || !settingsDock) return;
    resizeDocks({maneuverDock, settingsDock},
                {columnWidth(Qt::LeftDockWidgetArea), columnWidth(Qt::RightDockWidgetArea)}, Qt::Horizontal);
}

void MainWindow::showEvent(QShowEvent* e)
{
    QMainWindow::showEvent(e);
    if (fitColumnsOnShow_) {
        fitColumnsOnShow_ = false;
        fitDockColumns();
    }
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    if (!restarting_ && !maybeSave()) {
        e->ignore();
        return;
    }
    QSettings s;
    s.setValue(QStringLiteral("window/geometry"), saveGeometry());
    s.setValue(QStringLiteral("window/state"), saveState());
    s.setValue(QStringLiteral("window/language"), layoutLanguage_); // what the columns were sized for
    e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
    if (e->mimeData()->hasUrls() && !e->mimeData()->urls().isEmpty() && e->mimeData()->urls().first().isLocalFile())
        e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e)
{
    const QString path = e->mimeData()->urls().first().toLocalFile();
    e->acceptProposedAction();
    openFile(path);
}

} // namespace evmc::app
