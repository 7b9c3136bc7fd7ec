#include "evmc/gui/preview_dock.h"

#include "evmc/text/core_text.h"
#include "evmc/model/document.h"

#include "evmc/preview/playback.h"
#include "evmc/preview/script_sim.h"

#include <qcustomplot.h>

#include <QComboBox>
#include <QDateTime>
#include <QFormLayout>
#include <QHBoxLayout>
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

QString outcomeText(preview::Outcome o)
{
    return translatedName(preview::outcomeName(o));
}

QCustomPlot* makePlot(QWidget* parent, const QString& yLabel)
{
    auto* p = new QCustomPlot(parent);
    p->setMinimumHeight(140);
    p->xAxis->setLabel(PreviewDock::tr("time (s)"));
    p->yAxis->setLabel(yLabel);
    p->legend->setVisible(true);
    p->legend->setFont(QFont(p->font().family(), 7));
    return p;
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
    scope_ = new QComboBox(this);
    scope_->addItem(tr("Current maneuver"));
    scope_->addItem(tr("Whole script"));
    speed_ = new QComboBox(this);
    for (double f : {1.0, 0.5, 0.25, 0.1}) speed_->addItem(f == 1.0 ? tr("Real time") : tr("%1x slow motion").arg(1 / f, 0, 'g', 3), f);
    runButton_ = new QPushButton(tr("Run"), this);
    runButton_->setToolTip(tr("Simulate with ODE: magnet forces from the force model, switched by the phase schedule"));
    playButton_ = new QPushButton(tr("Play"), this);
    pauseButton_ = new QPushButton(tr("Pause"), this);
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setRange(0, kSliderSteps);
    timeLabel_ = new QLabel(this);
    status_ = new QLabel(tr("Not run yet."), this);
    status_->setWordWrap(true);
    anglePlot_ = makePlot(this, tr("hinge angle (degrees)"));
    forcePlot_ = makePlot(this, tr("force (N): > 0 repels"));
    angleCursor_ = makeCursor(anglePlot_);
    forceCursor_ = makeCursor(forcePlot_);

    auto* form = new QFormLayout;
    form->addRow(tr("Environment"), environment_);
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
    layout->addWidget(anglePlot_, 1);
    layout->addWidget(forcePlot_, 1);

    timer_ = new QTimer(this);
    timer_->setInterval(30);
    connect(timer_, &QTimer::timeout, this, &PreviewDock::tick);
    connect(runButton_, &QPushButton::clicked, this, &PreviewDock::run);
    connect(playButton_, &QPushButton::clicked, this, &PreviewDock::play);
    connect(pauseButton_, &QPushButton::clicked, this, &PreviewDock::pause);
    connect(speed_, &QComboBox::currentIndexChanged, this, [this](int i) { speed_factor_ = speed_->itemData(i).toDouble(); });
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

void PreviewDock::setEnvironment(preview::Environment e) { environment_->setCurrentIndex(environment_->findData(int(e))); }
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
    worker_ = QThread::create([out, script, cfg, opt] { *out = preview::simulateScript(script, cfg, preview::paperForceLaw(), opt); });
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
    QStringList lines;
    for (const preview::ManeuverResult& m : r.maneuvers) {
        QString line = tr("Step %1, cube %2: %3").arg(m.step + 1).arg(m.cube_id).arg(outcomeText(m.outcome));
        if (m.ok()) line += QLatin1Char(' ') + tr("(caught after %1 s, swing %2 s)").arg(m.caught_s, 0, 'f', 2).arg(m.arrival_s, 0, 'f', 2);
        else if (m.reason) line += QStringLiteral(": ") + translated(*m.reason);
        lines << line;
    }
    if (r.error) lines << translated(*r.error);
    status_->setText(lines.join(QLatin1Char('\n')));
    emit statusMessage(lines.value(0));

    anglePlot_->clearGraphs();
    forcePlot_->clearGraphs();
    QCPGraph* angle = anglePlot_->addGraph();
    angle->setName(tr("hinge angle"));
    angle->setPen(QPen(QColor(31, 119, 180), 2));
    const QString roleNames[4] = {tr("launch"), tr("hinge"), tr("hold"), tr("catch")};
    const QColor roleColours[4] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189), QColor(255, 127, 14)};
    QCPGraph* force[4];
    for (int k = 0; k < 4; ++k) {
        force[k] = forcePlot_->addGraph();
        force[k]->setName(roleNames[k]);
        force[k]->setPen(QPen(roleColours[k], 1.5));
    }
    for (const preview::ManeuverResult& m : r.maneuvers)
        for (const preview::TelemetrySample& s : m.samples) {
            angle->addData(s.t_s, s.hinge_angle_rad * kDeg);
            double sum[4] = {0, 0, 0, 0};
            for (const preview::PairForce& p : s.pairs) sum[static_cast<int>(p.role)] += p.force_N;
            for (int k = 0; k < 4; ++k) force[k]->addData(s.t_s, sum[k]);
        }
    // Pairs that never switched on stay out of the legend.
    for (int k = 3; k >= 0; --k) {
        bool used = false;
        for (auto it = force[k]->data()->constBegin(); it != force[k]->data()->constEnd() && !used; ++it) used = it->value != 0;
        if (!used) forcePlot_->removeGraph(force[k]);
    }
    anglePlot_->rescaleAxes();
    forcePlot_->rescaleAxes();
    anglePlot_->replot();
    forcePlot_->replot();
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
    const double dt = (now - lastTickMs_) * 1e-3 * speed_factor_;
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
    QString text = tr("%1 s").arg(time_s_, 0, 'f', 2);
    if (const preview::TelemetrySample* s = preview::sampleAt(*result_, time_s_))
        text += QStringLiteral("  ") + tr("%1 deg").arg(s->hinge_angle_rad * kDeg, 0, 'f', 1);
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

QString PreviewDock::statusText() const { return status_->text(); }

} // namespace evmc::app
