#include "evmc/gui/maneuver_dock.h"

#include "evmc/text/core_text.h"
#include "evmc/gui/viewport.h"

#include <QAbstractItemModel>
#include <QAction>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QStyle>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <array>

namespace evmc::app {

namespace {

constexpr int kStepRole = Qt::UserRole + 1; // the step's index when the list was built

QString phaseTitle(int k)
{
    if (k >= 0 && k < 3) return translatedName(core::phaseName(static_cast<core::PhaseKind>(k)));
    return ManeuverDock::tr("Release");
}

QString roleText(core::MagnetRole r) { return translatedName(core::roleName(r)); }

// -1 on a spin box is "the script's value".
QDoubleSpinBox* secondsBox(QWidget* parent, double max)
{
    auto* b = new QDoubleSpinBox(parent);
    b->setRange(-0.01, max);
    b->setDecimals(2);
    b->setSingleStep(0.05);
    b->setSuffix(ManeuverDock::tr(" s"));
    b->setSpecialValueText(ManeuverDock::tr("script's"));
    return b;
}

std::optional<double> seconds(const QDoubleSpinBox* b)
{
    if (b->value() < 0) return std::nullopt;
    return b->value();
}

} // namespace

ManeuverDock::ManeuverDock(Document* document, Viewport* viewport, QWidget* parent)
    : QWidget(parent), doc_(document), viewport_(viewport)
{
    auto* layout = new QVBoxLayout(this);

    auto* builtIns = new QGroupBox(tr("Built-in scripts and shapes"), this);
    auto* grid = new QGridLayout(builtIns);
    int n = 0;
    for (const QString& path : builtInScripts() + builtInShapes()) {
        auto* b = new QPushButton(builtInTitle(path), builtIns);
        b->setObjectName(QStringLiteral("builtin:") + QFileInfo(path).baseName());
        b->setToolTip(builtInDescription(path));
        connect(b, &QPushButton::clicked, this, [this, path] { emit openBuiltIn(path); });
        grid->addWidget(b, n / 2, n % 2);
        ++n;
    }
    auto* open = new QPushButton(tr("Open script..."), builtIns);
    connect(open, &QPushButton::clicked, this, &ManeuverDock::openScriptRequested);
    grid->addWidget(open, (n + 1) / 2, 0, 1, 2);
    layout->addWidget(builtIns);

    // Two rows of three: five labelled buttons in one row would need more than a dock's width
    // in the longer languages (German at 1280x800).
    auto* transport = new QGridLayout;
    int transportCount = 0;
    auto button = [&](QStyle::StandardPixmap icon, const QString& text, const QString& tip) {
        auto* b = new QPushButton(style()->standardIcon(icon), text, this);
        b->setToolTip(tip);
        transport->addWidget(b, transportCount / 3, transportCount % 3);
        ++transportCount;
        return b;
    };
    stepButton_ = button(QStyle::SP_MediaSkipForward, tr("Step"), tr("Run the current step"));
    playButton_ = button(QStyle::SP_MediaPlay, tr("Play"), tr("Run the steps one after another"));
    pauseButton_ = button(QStyle::SP_MediaPause, tr("Pause"), tr("Stop after the current maneuver"));
    stopButton_ = button(QStyle::SP_MediaStop, tr("Stop"), tr("Stop now"));
    stopButton_->setObjectName(QStringLiteral("transport:Stop"));
    resetButton_ = button(QStyle::SP_MediaSkipBackward, tr("Start"), tr("Back to the start configuration (step 1)"));
    connect(stepButton_, &QPushButton::clicked, this, [this] { step(); });
    connect(playButton_, &QPushButton::clicked, this, &ManeuverDock::play);
    connect(pauseButton_, &QPushButton::clicked, this, &ManeuverDock::pause);
    connect(stopButton_, &QPushButton::clicked, this, &ManeuverDock::stop);
    connect(resetButton_, &QPushButton::clicked, this, &ManeuverDock::reset);
    layout->addLayout(transport);
    auto transportAction = [this](const QString& text, const QKeySequence& key, auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        transportActions_ << a;
        return a;
    };
    transportAction(tr("Ste&p"), QKeySequence(Qt::CTRL | Qt::Key_Right), [this] { step(); });
    transportAction(tr("P&lay"), QKeySequence(Qt::Key_F5), [this] { play(); });
    transportAction(tr("S&top"), QKeySequence(Qt::SHIFT | Qt::Key_F5), [this] { stop(); });
    transportAction(tr("Back to the S&tart"), QKeySequence(Qt::CTRL | Qt::Key_Home), [this] { reset(); });

    auto* form = new QFormLayout;
    speed_ = new QDoubleSpinBox(this);
    speed_->setRange(0.0, 10.0);
    speed_->setSingleStep(0.25);
    speed_->setValue(1.0);
    speed_->setSuffix(QStringLiteral(" x"));
    speed_->setSpecialValueText(tr("instant"));
    speed_->setToolTip(tr("Animation speed: 1 x is real time, 0 skips the animation"));
    connect(speed_, &QDoubleSpinBox::valueChanged, this, &ManeuverDock::speedChanged);
    form->addRow(tr("Speed:"), speed_);
    layout->addLayout(form);

    // The step actions: shortcuts work wherever the window has the focus (they are in its
    // Script menu too).
    auto action = [this](const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        connect(a, &QAction::triggered, this, slot);
        stepActions_ << a;
        return a;
    };
    record_ =
        action(tr("&Record"), QKeySequence(Qt::CTRL | Qt::Key_R),
               tr("On: a click on a green arrow adds the maneuver after the current step. Off: it only previews it"),
               [this](bool on) { emit recordingChanged(on); });
    record_->setCheckable(true);
    record_->setChecked(true);
    QAction* del = action(tr("&Delete Steps"), QKeySequence(Qt::CTRL | Qt::Key_Delete), tr("Delete the selected steps"),
                          [this] { report(doc_->deleteSteps(selectedRows())); });
    QAction* dup = action(tr("D&uplicate Steps"), QKeySequence(Qt::CTRL | Qt::Key_D),
                          tr("Copy the selected steps after the last of them"),
                          [this] { report(doc_->duplicateSteps(selectedRows())); });
    QAction* up = action(tr("Move Steps &Up"), QKeySequence(Qt::ALT | Qt::Key_Up),
                         tr("Move the selected steps one place earlier"),
                         [this] { report(doc_->moveSteps(selectedRows(), -1)); });
    QAction* down =
        action(tr("Move Steps Do&wn"), QKeySequence(Qt::ALT | Qt::Key_Down),
               tr("Move the selected steps one place later"), [this] { report(doc_->moveSteps(selectedRows(), 1)); });
    QAction* wait =
        action(tr("Insert &Wait"), QKeySequence(Qt::CTRL | Qt::Key_T), tr("Wait 0.5 s more before the selected step"),
               [this] { report(doc_->insertWait(focusStep(), 0.5)); });
    QAction* go = action(tr("&Go to Step"), QKeySequence(Qt::CTRL | Qt::Key_G),
                         tr("Show the configuration before the selected step"), [this] {
                             stop();
                             const auto sel = selectedRows();
                             if (sel.empty())
                                 report(tr("no step is selected"));
                             else
                                 doc_->setCurrentStep(*sel.begin());
                         });
    del->setObjectName(QStringLiteral("deleteSteps"));
    dup->setObjectName(QStringLiteral("duplicateSteps"));
    up->setObjectName(QStringLiteral("moveStepsUp"));
    down->setObjectName(QStringLiteral("moveStepsDown"));
    wait->setObjectName(QStringLiteral("insertWait"));
    go->setObjectName(QStringLiteral("goToStep"));
    record_->setObjectName(QStringLiteral("record"));
    addActions(stepActions_);

    layout->addWidget(new QLabel(tr("Steps:"), this));
    // Short labels on the buttons; the menu and the tooltips carry the full names.
    auto* tools = new QGridLayout;
    const QStringList labels = {tr("Record"), tr("Delete"), tr("Duplicate"), tr("Up"),
                                tr("Down"),   tr("Wait"),   tr("Go to")};
    for (int k = 0; k < int(stepActions_.size()); ++k) {
        auto* b = new QToolButton(this);
        b->setDefaultAction(stepActions_[k]);
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        b->setText(labels.value(k));
        b->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        tools->addWidget(b, k / 4, k % 4);
    }
    layout->addLayout(tools);
    steps_ = new QListWidget(this);
    steps_->setObjectName(QStringLiteral("maneuverList"));
    steps_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    steps_->setDragDropMode(QAbstractItemView::InternalMove);
    // One line per step, the whole text in its tooltip: wrapped items change height with the
    // dock's width and the bold current step, and QListView then lets them overlap.
    steps_->setWordWrap(false);
    steps_->setTextElideMode(Qt::ElideRight);
    // Items as wide as the list (their size hints ask for less), so long texts end in "...".
    steps_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    steps_->setResizeMode(QListView::Adjust);
    steps_->setDefaultDropAction(Qt::MoveAction);
    connect(steps_, &QListWidget::itemSelectionChanged, this, [this] {
        if (syncing_) return;
        doc_->setSelectedSteps(selectedRows());
    });
    connect(steps_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
        stop();
        doc_->setCurrentStep(steps_->row(item));
    });
    // After a drag the list's order goes to the document as one change (a drop of several rows
    // moves them one by one); the list is then rebuilt from the document.
    connect(steps_->model(), &QAbstractItemModel::rowsMoved, this, [this] {
        if (dropPending_) return;
        dropPending_ = true;
        QTimer::singleShot(0, this, [this] {
            dropPending_ = false;
            std::vector<int> order;
            for (int k = 0; k < steps_->count(); ++k) order.push_back(steps_->item(k)->data(kStepRole).toInt());
            // One step taken out and put back elsewhere reads as "Move step 3 to 1".
            for (int from = 0; from < int(order.size()); ++from)
                for (int to = 0; to < int(order.size()); ++to) {
                    std::vector<int> one(order.size());
                    for (int k = 0; k < int(one.size()); ++k) one[k] = k;
                    one.erase(one.begin() + from);
                    one.insert(one.begin() + to, from);
                    if (from != to && one == order) {
                        report(doc_->moveStepTo(from, to));
                        return;
                    }
                }
            const QString why = doc_->reorderSteps(order);
            if (!why.isEmpty()) rebuildList();
            report(why);
        });
    });
    layout->addWidget(steps_, 2);

    optionsBox_ = new QGroupBox(tr("Selected step"), this);
    auto* of = new QFormLayout(optionsBox_);
    pause_ = new QDoubleSpinBox(optionsBox_);
    pause_->setRange(0, 3600);
    pause_->setDecimals(2);
    pause_->setSingleStep(0.25);
    pause_->setSuffix(tr(" s"));
    of->addRow(tr("Wait before:"), pause_);
    launch_ = secondsBox(optionsBox_, 60);
    travel_ = secondsBox(optionsBox_, 60);
    catch_ = secondsBox(optionsBox_, 60);
    of->addRow(tr("Launch:"), launch_);
    of->addRow(tr("Travel:"), travel_);
    of->addRow(tr("Catch:"), catch_);
    duty_ = new QSpinBox(optionsBox_);
    duty_->setRange(-1, 255);
    duty_->setSpecialValueText(tr("script's"));
    duty_->setToolTip(tr("PWM duty of every magnet of this maneuver, 0..255"));
    of->addRow(tr("PWM duty:"), duty_);
    applyOptions_ = new QPushButton(tr("Apply"), optionsBox_);
    of->addRow(QString(), applyOptions_);
    connect(applyOptions_, &QPushButton::clicked, this, &ManeuverDock::applyOptions);
    layout->addWidget(optionsBox_);

    phaseTitle_ = new QLabel(this);
    phaseTitle_->setWordWrap(true);
    layout->addWidget(phaseTitle_);
    phases_ = new QTreeWidget(this);
    phases_->setObjectName(QStringLiteral("phaseTree"));
    phases_->setHeaderLabels({tr("Phase / cube"), tr("Magnet"), tr("Polarity"), tr("Duty"), tr("Role")});
    phases_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(phases_, 2);

    connect(doc_, &Document::stepsChanged, this, &ManeuverDock::rebuildList);
    connect(doc_, &Document::scriptChanged, this, [this] { playing_ = false; });
    connect(doc_, &Document::currentStepChanged, this, &ManeuverDock::refreshState);
    connect(doc_, &Document::selectionChanged, this, [this] {
        syncSelection();
        showStep();
    });
    connect(viewport_, &Viewport::animationFinished, this, [this] {
        if (playing_)
            continuePlaying();
        else
            refreshState(); // nothing runs any more: Stop goes off
    });
    rebuildList();
}

void ManeuverDock::report(const QString& why)
{
    if (!why.isEmpty()) emit statusMessage(why);
}

std::set<int> ManeuverDock::selectedRows() const
{
    std::set<int> out;
    for (const QListWidgetItem* item : steps_->selectedItems()) out.insert(steps_->row(item));
    return out;
}

int ManeuverDock::focusStep() const
{
    const auto& sel = doc_->selectedSteps();
    return sel.size() == 1 ? *sel.begin() : doc_->currentStep();
}

void ManeuverDock::setSpeed(double factor)
{
    if (qFuzzyCompare(speed_->value() + 1, factor + 1)) return;
    speed_->setValue(factor);
}

QString ManeuverDock::stepText(int row) const
{
    auto* item = steps_->item(row);
    return item ? item->text() : QString();
}

bool ManeuverDock::stepMarkedIllegal(int row) const
{
    auto* item = steps_->item(row);
    return item && item->data(Qt::UserRole).toBool();
}

int ManeuverDock::phaseAssignmentCount() const
{
    int count = 0;
    for (int k = 0; k < phases_->topLevelItemCount(); ++k) count += phases_->topLevelItem(k)->childCount();
    return count;
}

void ManeuverDock::rebuildList()
{
    syncing_ = true;
    steps_->clear();
    const auto& steps = doc_->script().steps;
    for (int k = 0; k < int(steps.size()); ++k) {
        const auto& s = steps[k];
        const auto& r = s.request;
        QString text = tr("%1. %2 about %3 %4")
                           .arg(k + 1)
                           .arg(doc_->stepName(k))
                           .arg(QLatin1Char(core::axisName(r.axis)))
                           .arg(QLatin1String(core::directionName(r.direction)));
        if (const core::ReplayStep* rs = doc_->replayStep(k))
            text += QLatin1Char(' ') + tr("on cube %1").arg(rs->maneuver.pivot_id);
        if (s.pause_s > 0) text += QLatin1Char(' ') + tr("(wait %1 s)").arg(QLocale().toString(s.pause_s));
        if (!s.options.empty()) text += QLatin1Char(' ') + tr("[own timing]");
        auto* item = new QListWidgetItem(text, steps_);
        item->setToolTip(text);
        item->setSizeHint(QSize(1, steps_->fontMetrics().height() + 4));
        item->setData(kStepRole, k);
        if (const core::Refusal* why = doc_->refusal(k)) {
            item->setText(tr("%1  -- step %2 illegal: %3").arg(text).arg(k + 1).arg(translated(why->message())));
            item->setToolTip(item->text());
            item->setData(Qt::UserRole, true);
            item->setForeground(QColor(200, 40, 30));
            item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxCritical));
        }
    }
    syncing_ = false;
    syncSelection();
    refreshState();
}

void ManeuverDock::syncSelection()
{
    syncing_ = true;
    const auto& sel = doc_->selectedSteps();
    for (int k = 0; k < steps_->count(); ++k) steps_->item(k)->setSelected(sel.contains(k));
    if (!sel.empty()) steps_->scrollToItem(steps_->item(*sel.begin()));
    syncing_ = false;
}

void ManeuverDock::refreshState()
{
    const int current = doc_->currentStep();
    for (int k = 0; k < steps_->count(); ++k) {
        QListWidgetItem* item = steps_->item(k);
        QFont f = item->font();
        f.setBold(k == current);
        item->setFont(f);
        if (item->data(Qt::UserRole).toBool()) continue;
        item->setForeground(k < current ? palette().color(QPalette::Disabled, QPalette::Text)
                                        : palette().color(QPalette::Text));
        item->setIcon(k < current ? style()->standardIcon(QStyle::SP_DialogApplyButton) : QIcon());
    }
    if (current < steps_->count()) steps_->scrollToItem(steps_->item(current));
    const bool more = current < doc_->stepCount();
    stepButton_->setEnabled(more && !playing_);
    playButton_->setEnabled(more && !playing_);
    pauseButton_->setEnabled(playing_);
    stopButton_->setEnabled(playing_ || viewport_->isAnimating());
    resetButton_->setEnabled(current > 0);
    for (int k = 0; k < int(transportActions_.size()); ++k)
        transportActions_[k]->setEnabled(
            std::array{stepButton_, playButton_, stopButton_, resetButton_}[k]->isEnabled());
    showStep();
}

void ManeuverDock::showStep()
{
    phases_->clear();
    const int k = focusStep();
    const bool valid = k >= 0 && k < doc_->stepCount();
    optionsBox_->setEnabled(valid);
    optionsBox_->setTitle(valid ? tr("Step %1").arg(k + 1) : tr("Selected step"));
    if (valid) {
        const core::ScriptStep& s = doc_->script().steps[k];
        pause_->setValue(s.pause_s);
        launch_->setValue(s.options.launch_s.value_or(-0.01));
        travel_->setValue(s.options.travel_s.value_or(-0.01));
        catch_->setValue(s.options.catch_s.value_or(-0.01));
        duty_->setValue(s.options.duty.value_or(-1));
    }
    if (!valid) {
        phaseTitle_->setText(doc_->stepCount() == 0
                                 ? tr("The script has no maneuvers: with Record on, click a green arrow.")
                                 : tr("Every step has run."));
        return;
    }
    const core::ReplayStep* rs = doc_->replayStep(k);
    if (!rs) {
        const core::Refusal* why = doc_->refusal(k);
        phaseTitle_->setText(tr("Step %1 is illegal: %2").arg(k + 1).arg(why ? translated(why->message()) : QString()));
        return;
    }
    const core::ResolvedManeuver& m = rs->maneuver;
    const core::MagnetPlan& plan = rs->magnets;
    phaseTitle_->setText(tr("Step %1: %2 of cube %3 on cube %4, %5 s")
                             .arg(k + 1)
                             .arg(translatedName(core::kindName(m.kind)))
                             .arg(m.cube_id)
                             .arg(m.pivot_id)
                             .arg(QLocale().toString(plan.duration_s(), 'f', 2)));
    auto addAssignments = [&](QTreeWidgetItem* parent, const std::vector<core::MagnetAssignment>& list) {
        for (const auto& a : list) {
            auto* it = new QTreeWidgetItem(parent);
            it->setText(0, tr("cube %1").arg(a.cube_id));
            it->setText(1, QString::number(a.magnet_id));
            it->setText(2, a.polarity > 0 ? QStringLiteral("+1") : QString::number(a.polarity));
            it->setText(3, QString::number(a.duty));
            it->setText(4, roleText(a.role));
            if (a.polarity > 0)
                it->setForeground(2, QColor(200, 30, 25));
            else if (a.polarity < 0)
                it->setForeground(2, QColor(30, 70, 220));
        }
    };
    for (int p = 0; p < 3; ++p) {
        auto* top = new QTreeWidgetItem(phases_);
        top->setText(0, tr("%1 (%2 s)").arg(phaseTitle(p)).arg(QLocale().toString(plan.phases[p].duration_s, 'f', 2)));
        addAssignments(top, plan.phases[p].assignments);
    }
    auto* release = new QTreeWidgetItem(phases_);
    release->setText(0, phaseTitle(3));
    addAssignments(release, plan.release);
    phases_->expandAll();
}

void ManeuverDock::applyOptions()
{
    core::StepOptions o;
    o.launch_s = seconds(launch_);
    o.travel_s = seconds(travel_);
    o.catch_s = seconds(catch_);
    if (duty_->value() >= 0) o.duty = duty_->value();
    report(doc_->setStepOptions(focusStep(), pause_->value(), o));
}

bool ManeuverDock::step()
{
    const int k = doc_->currentStep();
    if (k >= doc_->stepCount()) {
        emit statusMessage(tr("The script has run to its end."));
        playing_ = false;
        refreshState();
        return false;
    }
    if (const core::Refusal* why = doc_->refusal(k)) {
        playing_ = false;
        emit statusMessage(
            tr("Stopped before step %1, which is illegal: %2").arg(k + 1).arg(translated(why->message())));
        refreshState();
        return false;
    }
    doc_->setCurrentStep(k + 1, true);
    return true;
}

void ManeuverDock::continuePlaying()
{
    const int k = doc_->currentStep();
    if (k >= doc_->stepCount()) {
        playing_ = false;
        refreshState();
        return;
    }
    const double pause_ms = doc_->script().steps[k].pause_s * 1000.0 / std::max(0.01, speed_->value());
    QTimer::singleShot(int(speed_->value() > 0 ? pause_ms : 0), this, [this] {
        if (playing_ && !viewport_->isAnimating() && !step()) {
            playing_ = false;
            refreshState();
        }
    });
}

void ManeuverDock::play()
{
    playing_ = true;
    refreshState();
    if (!viewport_->isAnimating()) continuePlaying();
}

void ManeuverDock::pause()
{
    playing_ = false;
    refreshState();
}

void ManeuverDock::stop()
{
    playing_ = false;
    viewport_->finishAnimation();
    refreshState();
}

void ManeuverDock::reset()
{
    stop();
    doc_->setCurrentStep(0);
}

} // namespace evmc::app
