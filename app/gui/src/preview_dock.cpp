#include "evmc/gui/preview_dock.h"

#include "evmc/text/core_text.h"
#include "evmc/model/document.h"

#include "evmc/core/magnet_assignment.h"

#include "evmc/preview/force_law.h"
#include "evmc/preview/playback.h"
#include "evmc/preview/script_sim.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLocale>
#include <QTableWidget>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace evmc::app {

namespace {

constexpr double kDeg = 180 / 3.14159265358979323846;
constexpr int kSliderSteps = 1000;

QString outcomeText(preview::Outcome o) { return translatedName(preview::outcomeName(o)); }

QCustomPlot* makePlot(QWidget* parent, const QString& yLabel)
{
    auto* p = new QCustomPlot(parent);
    // Plots keep their height whatever the results above them need.
    p->setMinimumHeight(200);
    p->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::MinimumExpanding);
    p->xAxis->setLabel(PreviewDock::tr("time (s)"));
    p->yAxis->setLabel(yLabel);
    // The legend in a row of its own under the axes, so it never covers a trace; shown only once
    // there is something to name.
    // (An invisible legend left in the layout squeezes the axes, so it joins at the first run.)
    p->axisRect()->insetLayout()->take(p->legend);
    p->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    p->legend->setFont(QFont(p->font().family(), 7));
    p->legend->setVisible(false);
    p->setLocale(QLocale());
    return p;
}

// Every axis range a little wider than the data, so no trace runs along a frame.
void addMargins(QCustomPlot* p)
{
    for (QCPAxis* a : {p->xAxis, p->yAxis}) {
        const QCPRange r = a->range();
        const double m = std::max(r.size() * 0.05, 1e-3);
        a->setRange(r.lower - m, r.upper + m);
    }
}

// Light bands behind the traces for each maneuver's Launch, Travel and Catch; with `named`, the
// first maneuver's bands carry the phase's name.
void addPhaseBands(QCustomPlot* p, const preview::RunResult& r, bool named)
{
    const QColor colours[3] = {QColor(214, 39, 40, 28), QColor(31, 119, 180, 22), QColor(44, 160, 44, 28)};
    for (const preview::ManeuverResult& m : r.maneuvers) {
        std::size_t k = 0;
        while (k < m.samples.size()) {
            const core::PhaseKind phase = m.samples[k].phase;
            std::size_t e = k;
            while (e + 1 < m.samples.size() && m.samples[e + 1].phase == phase) ++e;
            const int index = static_cast<int>(phase);
            if (index >= 0 && index < 3) {
                auto* band = new QCPItemRect(p);
                band->setLayer(QStringLiteral("background"));
                band->setPen(Qt::NoPen);
                band->setBrush(colours[index]);
                band->topLeft->setTypeY(QCPItemPosition::ptAxisRectRatio);
                band->bottomRight->setTypeY(QCPItemPosition::ptAxisRectRatio);
                band->topLeft->setCoords(m.samples[k].t_s, 0);
                band->bottomRight->setCoords(m.samples[e].t_s, 1);
                band->setClipToAxisRect(true);
                if (named && &m == &r.maneuvers.front()) {
                    auto* text = new QCPItemText(p);
                    text->setLayer(QStringLiteral("background"));
                    text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
                    text->position->setCoords((m.samples[k].t_s + m.samples[e].t_s) / 2, 0.02);
                    text->setPositionAlignment(Qt::AlignTop | Qt::AlignHCenter);
                    text->setText(translatedName(core::phaseName(phase)));
                    text->setFont(QFont(p->font().family(), 7));
                    text->setColor(
                        QColor(colours[index].red(), colours[index].green(), colours[index].blue()).darker(160));
                    text->setClipToAxisRect(true);
                }
            }
            k = e + 1;
        }
    }
}

QCPItemStraightLine* makeCursor(QCustomPlot* p)
{
    auto* line = new QCPItemStraightLine(p);
    line->setPen(QPen(Qt::darkGray, 1, Qt::DashLine));
    line->point1->setCoords(0, 0);
    line->point2->setCoords(0, 1);
    return line;
}

} // namespace

PreviewDock::PreviewDock(QWidget* parent) : QWidget(parent)
{
    environment_ = new QComboBox(this);
    environment_->addItem(tr("Microgravity"), int(preview::Environment::Microgravity));
    environment_->addItem(tr("Air table"), int(preview::Environment::AirTable));
    environment_->addItem(tr("Gravity on a table"), int(preview::Environment::Gravity));
    law_ = new QComboBox(this);
    law_->addItem(tr("The paper's mu = 874"), int(Law::PaperMu));
    law_->addItem(tr("Physical core"), int(Law::Physical));
    law_->setToolTip(tr("The paper's mu = 874 holds at every current (the force grows with I^2); the physical core "
                        "saturates, with nothing fitted (its force table takes a few seconds on the first run); a "
                        "calibrated mu(I) comes from the Forces dock"));
    scope_ = new QComboBox(this);
    scope_->addItem(tr("Current maneuver"));
    scope_->addItem(tr("Whole script"));
    speed_ = new QComboBox(this);
    for (double f : {1.0, 0.5, 0.25, 0.1})
        speed_->addItem(f == 1.0 ? tr("Real time") : tr("%1x slow motion").arg(QLocale().toString(1 / f, 'g', 3)), f);
    runButton_ = new QPushButton(tr("Run"), this);
    runButton_->setToolTip(tr("Simulate with ODE: magnet forces from the force model, switched by the phase schedule"));
    playButton_ = new QPushButton(tr("Play"), this);
    pauseButton_ = new QPushButton(tr("Pause"), this);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, kSliderSteps);
    timeLabel_ = new QLabel(this);
    status_ = new QLabel(tr("Not run yet."), this);
    status_->setWordWrap(true);
    results_ = new QTableWidget(0, 5, this);
    results_->setHorizontalHeaderLabels({tr("Step"), tr("Cube"), tr("Outcome"), tr("Swing (s)"), tr("Caught (s)")});
    results_->verticalHeader()->setVisible(false);
    results_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    results_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    results_->horizontalHeader()->setStretchLastSection(true);
    results_->setVisible(false);
    anglePlot_ = makePlot(this, tr("hinge angle (degrees)"));
    forcePlot_ = makePlot(this, tr("force (N): > 0 repels"));
    angleCursor_ = makeCursor(anglePlot_);
    forceCursor_ = makeCursor(forcePlot_);

    auto* form = new QFormLayout;
    // A long label (German) puts its field on the next row rather than widening the dock.
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    form->addRow(tr("Environment"), environment_);
    form->addRow(tr("Force law"), law_);
    form->addRow(tr("Simulate"), scope_);
    form->addRow(tr("Speed"), speed_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(runButton_);
    buttons->addWidget(playButton_);
    buttons->addWidget(pauseButton_);
    auto* scrub = new QHBoxLayout;
    scrub->addWidget(slider_, 1);
    scrub->addWidget(timeLabel_);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addLayout(scrub);
    layout->addWidget(status_);
    layout->addWidget(results_);
    layout->addWidget(anglePlot_, 1);
    layout->addWidget(forcePlot_, 1);

    timer_ = new QTimer(this);
    timer_->setInterval(30);
    connect(timer_, &QTimer::timeout, this, &PreviewDock::tick);
    connect(runButton_, &QPushButton::clicked, this, &PreviewDock::run);
    connect(playButton_, &QPushButton::clicked, this, &PreviewDock::play);
    connect(pauseButton_, &QPushButton::clicked, this, &PreviewDock::pause);
    connect(speed_, &QComboBox::currentIndexChanged, this,
            [this](int i) { speed_factor_ = speed_->itemData(i).toDouble(); });
    connect(slider_, &QSlider::sliderMoved, this, [this](int v) {
        if (!result_) return;
        const double t0 = preview::runStart(*result_), t1 = preview::runEnd(*result_);
        seek(t0 + (t1 - t0) * v / kSliderSteps);
    });
    updateButtons();
}

PreviewDock::~PreviewDock()
{
    if (worker_) {
        worker_->wait();
        delete worker_;
    }
}

void PreviewDock::attach(Document* doc)
{
    // Reads the document's script and current step when it runs; keeps no copy.
    doc_ = doc;
    connect(doc, &Document::stepsChanged, this, &PreviewDock::updateButtons);
    connect(doc, &Document::currentStepChanged, this, &PreviewDock::updateButtons);
    updateButtons();
}

void PreviewDock::setScript(const core::Script& script, int currentStep)
{
    script_ = script;
    currentStep_ = currentStep;
    updateButtons();
}

const core::Script& PreviewDock::script() const { return doc_ ? doc_->script() : script_; }
int PreviewDock::currentStep() const { return doc_ ? doc_->currentStep() : currentStep_; }

void PreviewDock::setEnvironment(preview::Environment e)
{
    environment_->setCurrentIndex(environment_->findData(int(e)));
}
void PreviewDock::setLaw(Law l)
{
    const int i = law_->findData(int(l));
    if (i >= 0) law_->setCurrentIndex(i);
}
PreviewDock::Law PreviewDock::law() const { return static_cast<Law>(law_->currentData().toInt()); }
void PreviewDock::setCalibratedMu(const physics::MuModel& mu)
{
    calibrated_ = mu;
    if (law_->findData(int(Law::Calibrated)) < 0) law_->addItem(tr("Calibrated mu(I)"), int(Law::Calibrated));
}
void PreviewDock::clearCalibratedMu()
{
    const int i = law_->findData(int(Law::Calibrated));
    if (i < 0) return;
    const bool chosen = law_->currentIndex() == i;
    law_->removeItem(i);
    if (chosen) {
        setLaw(Law::PaperMu);
        status_->setText(tr("New measurements were loaded: calibrate again in the Forces dock to use mu(I); "
                            "the paper's mu is chosen until then"));
    }
}
void PreviewDock::setWholeScript(bool whole) { scope_->setCurrentIndex(whole ? 1 : 0); }
void PreviewDock::setSpeed(double f)
{
    speed_factor_ = f;
    const int i = speed_->findData(f);
    if (i >= 0) speed_->setCurrentIndex(i);
}

void PreviewDock::run()
{
    if (worker_ || script().steps.empty()) return;
    pause();
    preview::SimConfig cfg;
    cfg.environment = static_cast<preview::Environment>(environment_->currentData().toInt());
    preview::RunOptions opt;
    if (scope_->currentIndex() == 0)
        opt.only_step = std::clamp(currentStep(), 0, static_cast<int>(script().steps.size()) - 1);
    auto out = std::make_shared<preview::RunResult>();
    pending_ = out;
    const core::Script script = this->script(); // the worker thread needs its own
    const Law l = law();
    const physics::MuModel mu = calibrated_;
    worker_ = QThread::create([out, script, cfg, opt, l, mu] {
        const preview::ForceLaw force = l == Law::Physical     ? preview::physicalForceLaw()
                                        : l == Law::Calibrated ? preview::fittedForceLaw(mu)
                                                               : preview::paperForceLaw();
        *out = preview::simulateScript(script, cfg, force, opt);
    });
    connect(worker_, &QThread::finished, this, &PreviewDock::onWorkerDone);
    status_->setText(tr("Simulating..."));
    updateButtons();
    worker_->start();
}

void PreviewDock::onWorkerDone()
{
    worker_->deleteLater();
    worker_ = nullptr;
    result_ = pending_;
    pending_.reset();
    showResult();
    seek(preview::runStart(*result_));
    updateButtons();
    emit runFinished(result_->ok());
}

void PreviewDock::showResult()
{
    const preview::RunResult& r = *result_;
    const QLocale locale;
    auto seconds = [&](double t) { return t >= 0 ? locale.toString(t, 'f', 2) : QStringLiteral("-"); };
    QStringList lines;
    results_->setRowCount(int(r.maneuvers.size()));
    int caught = 0;
    for (int row = 0; row < int(r.maneuvers.size()); ++row) {
        const preview::ManeuverResult& m = r.maneuvers[row];
        caught += m.ok() ? 1 : 0;
        QString outcome = outcomeText(m.outcome);
        if (!m.ok() && m.reason) outcome += QStringLiteral(": ") + translated(*m.reason);
        const QString cells[5] = {locale.toString(m.step + 1), locale.toString(m.cube_id), outcome,
                                  seconds(m.arrival_s), seconds(m.caught_s)};
        for (int c = 0; c < 5; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 2) item->setToolTip(outcome);
            if (c != 2) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            results_->setItem(row, c, item);
        }
        lines << tr("Step %1, cube %2: %3").arg(locale.toString(m.step + 1), locale.toString(m.cube_id), outcome);
    }
    results_->setVisible(!r.maneuvers.empty());
    // As tall as its rows (up to five), so the plots below keep the rest.
    const int rows = std::min(5, results_->rowCount());
    results_->setFixedHeight(results_->horizontalHeader()->sizeHint().height() +
                             rows * results_->verticalHeader()->defaultSectionSize() + 2 * results_->frameWidth());
    QString summary = tr("Caught: %1 of %2.").arg(locale.toString(caught), locale.toString(int(r.maneuvers.size())));
    if (r.error) summary += QLatin1Char(' ') + translated(*r.error);
    status_->setText(summary);
    statusLines_ = lines;
    emit statusMessage(lines.value(0, summary));

    anglePlot_->clearGraphs();
    forcePlot_->clearGraphs();
    anglePlot_->clearItems();
    forcePlot_->clearItems();
    angleCursor_ = makeCursor(anglePlot_);
    forceCursor_ = makeCursor(forcePlot_);
    // One trace per maneuver on the run's clock, a gap (NaN) between maneuvers rather than a
    // vertical jump joining them.
    QCPGraph* angle = anglePlot_->addGraph();
    angle->setName(tr("hinge angle"));
    angle->setPen(QPen(QColor(31, 119, 180), 2));
    const QColor roleColours[4] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189),
                                   QColor(255, 127, 14)};
    QCPGraph* force[4];
    for (int k = 0; k < 4; ++k) {
        force[k] = forcePlot_->addGraph();
        force[k]->setName(translatedName(core::roleName(static_cast<core::MagnetRole>(k))));
        force[k]->setPen(QPen(roleColours[k], 1.5));
    }
    double lastT = 0;
    for (const preview::ManeuverResult& m : r.maneuvers) {
        if (m.samples.empty()) continue;
        if (angle->dataCount() > 0) {
            // At the previous maneuver's last time: added after its last point, before the next.
            angle->addData(lastT, qQNaN());
            for (QCPGraph* g : force) g->addData(lastT, qQNaN());
        }
        lastT = m.samples.back().t_s;
        for (const preview::TelemetrySample& s : m.samples) {
            angle->addData(s.t_s, s.hinge_angle_rad * kDeg);
            double sum[4] = {0, 0, 0, 0};
            for (const preview::PairForce& p : s.pairs) sum[static_cast<int>(p.role)] += p.force_N;
            for (int k = 0; k < 4; ++k) force[k]->addData(s.t_s, sum[k]);
        }
    }
    // Pairs that never switched on stay out of the legend.
    for (int k = 3; k >= 0; --k) {
        bool used = false;
        for (auto it = force[k]->data()->constBegin(); it != force[k]->data()->constEnd() && !used; ++it)
            used = !std::isnan(it->value) && it->value != 0;
        if (!used) forcePlot_->removeGraph(force[k]);
    }
    for (QCustomPlot* p : {anglePlot_, forcePlot_}) {
        // Adaptive sampling would drop the NaN points that make the gaps.
        for (int k = 0; k < p->graphCount(); ++k) p->graph(k)->setAdaptiveSampling(false);
        if (!p->plotLayout()->hasElement(1, 0)) {
            p->plotLayout()->addElement(1, 0, p->legend);
            p->plotLayout()->setRowStretchFactor(1, 0.001);
        }
        p->legend->setVisible(p->graphCount() > 0);
        p->rescaleAxes();
        addMargins(p);
        addPhaseBands(p, r, p == anglePlot_);
        p->replot();
    }
}

void PreviewDock::showEvent(QShowEvent* e)
{
    // A dock raised from behind its tab was laid out at the size it had while hidden.
    anglePlot_->replot();
    forcePlot_->replot();
    QWidget::showEvent(e);
}

void PreviewDock::play()
{
    if (!result_) return;
    if (time_s_ >= preview::runEnd(*result_) - 1e-9) seek(preview::runStart(*result_));
    playing_ = true;
    lastTickMs_ = QDateTime::currentMSecsSinceEpoch();
    timer_->start();
    updateButtons();
}

void PreviewDock::pause()
{
    playing_ = false;
    timer_->stop();
    updateButtons();
}

void PreviewDock::tick()
{
    if (!result_) return;
    const qint64 now = QDateTime::currentMSecsSinceEpoch();
    const double dt = static_cast<double>(now - lastTickMs_) * 1e-3 * speed_factor_;
    lastTickMs_ = now;
    const double end = preview::runEnd(*result_);
    seek(std::min(end, time_s_ + dt));
    if (time_s_ >= end) pause();
}

void PreviewDock::seek(double t)
{
    if (!result_) return;
    const double t0 = preview::runStart(*result_), t1 = preview::runEnd(*result_);
    time_s_ = std::clamp(t, t0, t1);
    if (!slider_->isSliderDown()) {
        const QSignalBlocker block(slider_);
        slider_->setValue(t1 > t0 ? static_cast<int>(std::lround((time_s_ - t0) / (t1 - t0) * kSliderSteps)) : 0);
    }
    const QLocale locale;
    QString text = tr("%1 s").arg(locale.toString(time_s_, 'f', 2));
    if (const preview::TelemetrySample* s = preview::sampleAt(*result_, time_s_))
        text += QStringLiteral("  ") + tr("%1 deg").arg(locale.toString(s->hinge_angle_rad * kDeg, 'f', 1));
    timeLabel_->setText(text);
    updateCursor();
    emit posesChanged(preview::posesAt(*result_, time_s_));
}

void PreviewDock::updateCursor()
{
    for (QCPItemStraightLine* line : {angleCursor_, forceCursor_}) {
        line->point1->setCoords(time_s_, 0);
        line->point2->setCoords(time_s_, 1);
    }
    anglePlot_->replot(QCustomPlot::rpQueuedReplot);
    forcePlot_->replot(QCustomPlot::rpQueuedReplot);
}

void PreviewDock::updateButtons()
{
    runButton_->setEnabled(!worker_ && !script().steps.empty());
    playButton_->setEnabled(result_ && !playing_);
    pauseButton_->setEnabled(playing_);
    slider_->setEnabled(result_ != nullptr);
}

int PreviewDock::anglePointCount() const { return anglePlot_->graphCount() ? anglePlot_->graph(0)->dataCount() : 0; }

int PreviewDock::forcePointCount() const
{
    int n = 0;
    for (int k = 0; k < forcePlot_->graphCount(); ++k) n += forcePlot_->graph(k)->dataCount();
    return n;
}

QString PreviewDock::statusText() const
{
    return (QStringList{status_->text()} + statusLines_).join(QLatin1Char('\n'));
}

} // namespace evmc::app
