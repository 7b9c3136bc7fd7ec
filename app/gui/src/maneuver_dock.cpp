#include "evmc/gui/maneuver_dock.h"

#include "evmc/text/core_text.h"
#include "evmc/gui/viewport.h"

#include "evmc/core/magnet_assignment.h"

#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace evmc::app {

namespace {

QString builtInTitle(const QString& path)
{
    const auto text = readText(path);
    if (text) {
        const core::LoadResult r = core::parseScriptJson(*text, path.toStdString());
        if (r.ok() && !r.script->name.empty()) return QString::fromStdString(r.script->name);
    }
    return QFileInfo(path).baseName();
}

QString phaseTitle(int k)
{
    if (k >= 0 && k < 3) return translatedName(core::phaseName(static_cast<core::PhaseKind>(k)));
    return ManeuverDock::tr("Release");
}

QString roleText(core::MagnetRole r)
{
    switch (r) {
    case core::MagnetRole::Launch: return ManeuverDock::tr("launch");
    case core::MagnetRole::Hinge: return ManeuverDock::tr("hinge");
    case core::MagnetRole::Hold: return ManeuverDock::tr("hold");
    case core::MagnetRole::Catch: return ManeuverDock::tr("catch");
    }
    return {};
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
        b->setToolTip(path);
        connect(b, &QPushButton::clicked, this, [this, path] { emit openBuiltIn(path); });
        grid->addWidget(b, n / 2, n % 2);
        ++n;
    }
    auto* open = new QPushButton(tr("Open script..."), builtIns);
    connect(open, &QPushButton::clicked, this, &ManeuverDock::openScriptRequested);
    grid->addWidget(open, (n + 1) / 2, 0, 1, 2);
    layout->addWidget(builtIns);

    auto* transport = new QHBoxLayout;
    auto button = [&](QStyle::StandardPixmap icon, const QString& text, const QString& tip) {
        auto* b = new QPushButton(style()->standardIcon(icon), text, this);
        b->setToolTip(tip);
        transport->addWidget(b);
        return b;
    };
    stepButton_ = button(QStyle::SP_MediaSkipForward, tr("Step"), tr("Run the next maneuver"));
    playButton_ = button(QStyle::SP_MediaPlay, tr("Play"), tr("Run the maneuvers one after another"));
    pauseButton_ = button(QStyle::SP_MediaPause, tr("Pause"), tr("Stop after the current maneuver"));
    stopButton_ = button(QStyle::SP_MediaStop, tr("Stop"), tr("Stop now"));
    resetButton_ = button(QStyle::SP_MediaSkipBackward, tr("Reset"), tr("Back to the script's initial configuration"));
    connect(stepButton_, &QPushButton::clicked, this, [this] { step(); });
    connect(playButton_, &QPushButton::clicked, this, &ManeuverDock::play);
    connect(pauseButton_, &QPushButton::clicked, this, &ManeuverDock::pause);
    connect(stopButton_, &QPushButton::clicked, this, &ManeuverDock::stop);
    connect(resetButton_, &QPushButton::clicked, this, &ManeuverDock::reset);
    layout->addLayout(transport);

    auto* form = new QFormLayout;
    speed_ = new QDoubleSpinBox(this);
    speed_->setRange(0.0, 10.0);
    speed_->setSingleStep(0.25);
    speed_->setValue(1.0);
    speed_->setSuffix(QStringLiteral(" x"));
    speed_->setSpecialValueText(tr("instant"));
    speed_->setToolTip(tr("Animation speed: 1 x is real time, 0 skips the animation"));
    connect(speed_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
        viewport_->setAnimationSpeed(v);
        emit speedChanged(v);
    });
    form->addRow(tr("Speed:"), speed_);
    layout->addLayout(form);

    layout->addWidget(new QLabel(tr("Maneuvers:"), this));
    steps_ = new QListWidget(this);
    steps_->setObjectName(QStringLiteral("maneuverList"));
    connect(steps_, &QListWidget::currentRowChanged, this, &ManeuverDock::showPhases);
    layout->addWidget(steps_, 1);

    phaseTitle_ = new QLabel(this);
    phaseTitle_->setWordWrap(true);
    layout->addWidget(phaseTitle_);
    phases_ = new QTreeWidget(this);
    phases_->setObjectName(QStringLiteral("phaseTree"));
    phases_->setHeaderLabels({tr("Phase / cube"), tr("Magnet"), tr("Polarity"), tr("Duty"), tr("Role")});
    phases_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(phases_, 2);

    connect(doc_, &Document::scriptChanged, this, [this] {
        refusedStep_ = -1;
        playing_ = false;
        rebuildList();
    });
    connect(doc_, &Document::latticeChanged, this, &ManeuverDock::refreshState);
    connect(viewport_, &Viewport::animationFinished, this, [this] {
        if (playing_) continuePlaying();
    });
    rebuildList();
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

int ManeuverDock::phaseAssignmentCount() const
{
    int count = 0;
    for (int k = 0; k < phases_->topLevelItemCount(); ++k) count += phases_->topLevelItem(k)->childCount();
    return count;
}

void ManeuverDock::rebuildList()
{
    replay_ = core::replay(doc_->script());
    steps_->clear();
    const auto& steps = doc_->script().steps;
    for (int k = 0; k < int(steps.size()); ++k) {
        const auto& r = steps[k].request;
        QString text = tr("%1. cube %2 about %3 %4").arg(k + 1).arg(r.cube_id).arg(QLatin1Char(core::axisName(r.axis)))
                           .arg(QLatin1String(core::directionName(r.direction)));
        if (r.pivot_id) text += QLatin1Char(' ') + tr("on cube %1").arg(r.pivot_id);
        steps_->addItem(text);
    }
    refreshState();
}

void ManeuverDock::refreshState()
{
    const int next = doc_->nextStep();
    const auto& steps = doc_->script().steps;
    for (int k = 0; k < steps_->count(); ++k) {
        QListWidgetItem* item = steps_->item(k);
        const auto& r = steps[k].request;
        QString text = tr("%1. cube %2 about %3 %4").arg(k + 1).arg(r.cube_id).arg(QLatin1Char(core::axisName(r.axis)))
                           .arg(QLatin1String(core::directionName(r.direction)));
        if (r.pivot_id) text += QLatin1Char(' ') + tr("on cube %1").arg(r.pivot_id);
        QFont f = item->font();
        f.setBold(k == next);
        item->setFont(f);
        if (k == refusedStep_ && k == next) {
            item->setText(tr("%1  -- step %2 refused: %3").arg(text).arg(k + 1).arg(refusal_));
            item->setForeground(QColor(200, 40, 30));
            item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxCritical));
        } else {
            item->setText(text);
            item->setForeground(k < next ? palette().color(QPalette::Disabled, QPalette::Text) : palette().color(QPalette::Text));
            item->setIcon(k < next ? style()->standardIcon(QStyle::SP_DialogApplyButton) : QIcon());
        }
    }
    if (refusedStep_ != next) refusedStep_ = -1;
    stepButton_->setEnabled(next < int(steps.size()));
    playButton_->setEnabled(next < int(steps.size()) && !playing_);
    pauseButton_->setEnabled(playing_);
    if (next < steps_->count()) steps_->setCurrentRow(next);
    else showPhases(steps_->currentRow());
}

void ManeuverDock::showPhases(int row)
{
    phases_->clear();
    const auto& steps = doc_->script().steps;
    if (row < 0 || row >= int(steps.size())) {
        phaseTitle_->setText(steps.empty() ? tr("The script has no maneuvers.") : tr("Every maneuver has run."));
        emit currentManeuverChanged(std::nullopt);
        return;
    }
    // The next step is resolved on the configuration as it stands (it may have been edited); the
    // others as the script would run them from its start.
    std::optional<core::ResolvedManeuver> m;
    core::MagnetPlan plan;
    QString why;
    if (row == doc_->nextStep()) {
        const core::Resolution r = core::resolve(doc_->lattice(), steps[row].request);
        if (r.ok()) {
            m = r.maneuver;
            plan = core::assignMagnets(doc_->lattice(), *m, doc_->script().timing);
        } else why = translated(r.refusal->message());
    } else if (row < int(replay_.steps.size())) {
        m = replay_.steps[row].maneuver;
        plan = replay_.steps[row].magnets;
    } else if (row == replay_.failed_index && replay_.failure) {
        why = translated(replay_.failure->message());
    } else {
        why = tr("an earlier step is refused");
    }
    emit currentManeuverChanged(m);
    if (!m) {
        phaseTitle_->setText(tr("Step %1 is refused: %2").arg(row + 1).arg(why));
        return;
    }
    phaseTitle_->setText(tr("Step %1: %2 of cube %3 on cube %4, %5 s")
                             .arg(row + 1)
                             .arg(m->kind == core::ManeuverKind::Pivot ? tr("pivot") : tr("traversal"))
                             .arg(m->cube_id)
                             .arg(m->pivot_id)
                             .arg(plan.duration_s(), 0, 'f', 2));
    auto addAssignments = [&](QTreeWidgetItem* parent, const std::vector<core::MagnetAssignment>& list) {
        for (const auto& a : list) {
            auto* it = new QTreeWidgetItem(parent);
            it->setText(0, tr("cube %1").arg(a.cube_id));
            it->setText(1, QString::number(a.magnet_id));
            it->setText(2, a.polarity > 0 ? QStringLiteral("+1") : QString::number(a.polarity));
            it->setText(3, QString::number(a.duty));
            it->setText(4, roleText(a.role));
            if (a.polarity > 0) it->setForeground(2, QColor(200, 30, 25));
            else if (a.polarity < 0) it->setForeground(2, QColor(30, 70, 220));
        }
    };
    for (int k = 0; k < 3; ++k) {
        auto* top = new QTreeWidgetItem(phases_);
        top->setText(0, tr("%1 (%2 s)").arg(phaseTitle(k)).arg(plan.phases[k].duration_s, 0, 'f', 2));
        addAssignments(top, plan.phases[k].assignments);
    }
    auto* release = new QTreeWidgetItem(phases_);
    release->setText(0, phaseTitle(3));
    addAssignments(release, plan.release);
    phases_->expandAll();
}

bool ManeuverDock::step()
{
    const auto& steps = doc_->script().steps;
    const int next = doc_->nextStep();
    if (next >= int(steps.size())) {
        emit statusMessage(tr("The script has run to its end."));
        return false;
    }
    const core::Resolution r = viewport_->runManeuver(steps[next].request, true);
    if (!r.ok()) {
        refusedStep_ = next;
        refusal_ = translated(r.refusal->message());
        playing_ = false;
        emit statusMessage(tr("Step %1 refused: %2").arg(next + 1).arg(refusal_));
        refreshState();
        return false;
    }
    return true;
}

void ManeuverDock::continuePlaying()
{
    const auto& steps = doc_->script().steps;
    const int next = doc_->nextStep();
    if (next >= int(steps.size())) {
        playing_ = false;
        refreshState();
        return;
    }
    const double pause_ms = steps[next].pause_s * 1000.0 / std::max(0.01, speed_->value());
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
    refusedStep_ = -1;
    doc_->resetToScriptStart();
    refreshState();
}

} // namespace evmc::app
