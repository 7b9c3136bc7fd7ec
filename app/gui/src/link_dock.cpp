#include "evmc/gui/link_dock.h"

#include "evmc/model/save_file.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QVBoxLayout>

#include "evmc/text/core_text.h"

#include "evmc/protocol/command.h"

#include <map>
#include <set>

namespace evmc::app {

using link::TransmitterLink;

LinkDock::LinkDock(Document* document, QWidget* parent) : QWidget(parent), doc_(document)
{
    factory_ = [](const link::SerialSettings& s) { return std::make_unique<link::SerialPort>(s); };
    buildUi();
    refreshPorts();
    // The document recomputes its schedule once per change; the dock only picks its range.
    connect(doc_, &Document::stepsChanged, this, &LinkDock::rebuildSchedule);
    connect(doc_, &Document::startChanged, this, &LinkDock::rebuildSchedule);
    connect(doc_, &Document::currentStepChanged, this, [this] {
        if (what_->currentIndex() == 1 && !flying_) rebuildSchedule();
    });
    connect(doc_, &Document::selectionChanged, this, [this] {
        if (what_->currentIndex() == 2 && !flying_) rebuildSchedule();
    });
    rebuildSchedule();
    updateButtons();
}

LinkDock::~LinkDock() = default;

void LinkDock::buildUi()
{
    auto* top = new QVBoxLayout(this);

    auto* portBox = new QGroupBox(tr("Port"), this);
    auto* pf = new QFormLayout(portBox);
    // A long label puts its field on the next row rather than widening the dock column.
    pf->setRowWrapPolicy(QFormLayout::WrapLongRows);
    auto* portRow = new QHBoxLayout;
    port_ = new QComboBox(portBox);
    port_->setEditable(true); // a pty (socat, evmc-txemu) is not listed: type its path
    port_->setToolTip(tr("A listed serial port, or any path such as /dev/pts/5"));
    port_->setMinimumContentsLength(12); // /dev/ttyUSB0
    // Never narrower than that: the layouts' minimum is then the dock column's.
    port_->setSizePolicy(QSizePolicy::MinimumExpanding, QSizePolicy::Fixed);
    // A long port description must not widen the column: the box asks for 12 characters.
    port_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    refresh_ = new QPushButton(tr("Refresh"), portBox);
    portRow->addWidget(port_, 1);
    portRow->addWidget(refresh_);
    pf->addRow(tr("Port:"), portRow);
    baud_ = new QComboBox(portBox);
    for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 500000, 1000000}) baud_->addItem(QString::number(b), b);
    baud_->setCurrentText(QStringLiteral("115200"));
    pf->addRow(tr("Baud:"), baud_);
    dtr_ = new QCheckBox(tr("Raise DTR"), portBox);
    dtr_->setToolTip(tr("Raise DTR (resets a Nano on open)"));
    dtr_->setChecked(true);
    pf->addRow(dtr_); // the whole row: under the fields it would widen the column
    auto* connRow = new QHBoxLayout;
    connect_ = new QPushButton(tr("Connect"), portBox);
    disconnect_ = new QPushButton(tr("Disconnect"), portBox);
    connRow->addWidget(connect_);
    connRow->addWidget(disconnect_);
    pf->addRow(QString(), connRow);
    state_ = new QLabel(portBox);
    health_ = new QLabel(portBox);
    error_ = new QLabel(portBox);
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020"));
    pf->addRow(tr("State:"), state_);
    pf->addRow(tr("Health:"), health_);
    pf->addRow(QString(), error_);
    top->addWidget(portBox);

    auto* runBox = new QGroupBox(tr("Schedule"), this);
    auto* rf = new QFormLayout(runBox);
    rf->setRowWrapPolicy(QFormLayout::WrapLongRows);
    slotMs_ = new QSpinBox(runBox);
    slotMs_->setRange(protocol::kMinSlotMs, 255);
    slotMs_->setValue(protocol::kDefaultSlotMs);
    slotMs_->setSuffix(tr(" ms"));
    rf->addRow(tr("Message slot:"), slotMs_);
    what_ = new QComboBox(runBox);
    what_->addItem(tr("Whole script"));
    what_->addItem(tr("Current step"));
    what_->addItem(tr("Selected steps"));
    rf->addRow(tr("Send:"), what_);
    scheduleInfo_ = new QLabel(runBox);
    scheduleInfo_->setWordWrap(true);
    rf->addRow(scheduleInfo_);
    warningsLabel_ = new QLabel(runBox);
    warningsLabel_->setWordWrap(true);
    warningsLabel_->setStyleSheet(QStringLiteral("color: #9a6700"));
    rf->addRow(warningsLabel_);
    // Two rows of two: one row of four would set the width of the whole dock column.
    auto* runRow = new QGridLayout;
    arm_ = new QPushButton(tr("Arm"), runBox);
    arm_->setToolTip(tr("Upload and arm; the transmitter's button starts it"));
    trigger_ = new QPushButton(tr("Trigger"), runBox);
    abort_ = new QPushButton(tr("Abort"), runBox);
    abort_->setToolTip(tr("Every magnet off at once, ahead of the queue, then stop"));
    powerDown_ = new QPushButton(tr("Power down all"), runBox);
    runRow->addWidget(arm_, 0, 0);
    runRow->addWidget(trigger_, 0, 1);
    runRow->addWidget(abort_, 1, 0);
    runRow->addWidget(powerDown_, 1, 1);
    rf->addRow(runRow);
    progress_ = new QProgressBar(runBox);
    progress_->setFormat(QString());
    rf->addRow(tr("Progress:"), progress_);
    top->addWidget(runBox);

    auto* logBox = new QGroupBox(tr("Log"), this);
    auto* lv = new QVBoxLayout(logBox);
    log_ = new QPlainTextEdit(logBox);
    log_->setReadOnly(true);
    log_->setMaximumBlockCount(20000); // a long session must not grow without bound
    log_->setLineWrapMode(QPlainTextEdit::NoWrap);
    saveLog_ = new QPushButton(tr("Save log..."), logBox);
    lv->addWidget(log_);
    lv->addWidget(saveLog_, 0, Qt::AlignRight);
    top->addWidget(logBox, 1);

    connect(refresh_, &QPushButton::clicked, this, &LinkDock::refreshPorts);
    connect(connect_, &QPushButton::clicked, this, &LinkDock::connectPort);
    connect(disconnect_, &QPushButton::clicked, this, &LinkDock::disconnectPort);
    connect(arm_, &QPushButton::clicked, this, &LinkDock::arm);
    connect(trigger_, &QPushButton::clicked, this, &LinkDock::trigger);
    connect(abort_, &QPushButton::clicked, this, &LinkDock::abort);
    connect(powerDown_, &QPushButton::clicked, this, &LinkDock::powerDownAll);
    connect(slotMs_, &QSpinBox::valueChanged, this, &LinkDock::rebuildSchedule);
    connect(what_, &QComboBox::currentIndexChanged, this, &LinkDock::rebuildSchedule);
    connect(saveLog_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save the link log"),
                                                          QStringLiteral("evmc-link.log"), tr("Logs (*.log *.txt)"));
        if (!path.isEmpty() && !saveLog(path)) QMessageBox::warning(this, tr("Save failed"), lastError_);
    });
}

void LinkDock::refreshPorts()
{
    const QString typed = port_->currentText();
    port_->clear();
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        const QString desc = info.description().isEmpty() ? info.manufacturer() : info.description();
        port_->addItem(desc.isEmpty() ? info.systemLocation()
                                      : QStringLiteral("%1 (%2)").arg(info.systemLocation(), desc),
                       info.systemLocation());
    }
    port_->setCurrentText(typed.isEmpty() && port_->count() > 0 ? port_->itemText(0) : typed);
}

void LinkDock::setRange(Range r) { what_->setCurrentIndex(int(r)); }

void LinkDock::rebuildSchedule()
{
    schedule_ = {};
    first_ = last_ = -1;
    offset_s_ = 0;
    warnings_.clear();
    const int n = doc_->stepCount();
    QStringList notes;
    int a = 0, b = n - 1;
    if (what_->currentIndex() == 1)
        a = b = doc_->currentStep();
    else if (what_->currentIndex() == 2) {
        const auto& sel = doc_->selectedSteps();
        if (!sel.empty())
            a = *sel.begin(), b = *sel.rbegin();
        else
            a = 0, b = -1;
    }
    const int illegal = doc_->firstIllegalStep();
    if (n == 0)
        notes << tr("The script has no steps: record some in the viewport.");
    else if (a > b || a >= n)
        notes << (what_->currentIndex() == 2 ? tr("No step is selected.")
                                             : tr("Every step has run: go back to send one."));
    else if (illegal >= 0 && illegal <= a)
        notes << tr("Step %1 is illegal: nothing can be sent from there.").arg(illegal + 1);
    else {
        if (illegal >= 0 && illegal <= b) {
            notes << tr("Step %1 is illegal: the run stops before it.").arg(illegal + 1);
            b = illegal - 1;
        }
        first_ = a;
        last_ = b;
    }
    if (first_ < 0) {
        scheduleInfo_->setText(notes.join(QLatin1Char('\n')));
        warningsLabel_->clear();
        updateButtons();
        return;
    }
    const core::ReplayStep* firstStep = doc_->replayStep(first_);
    const core::ReplayStep* lastStep = doc_->replayStep(last_);
    // A whole script keeps its opening wait; a part starts with its first Launch.
    offset_s_ = first_ == 0 && what_->currentIndex() == 0 ? 0.0 : firstStep->start_s;
    std::vector<core::TimedCommand> commands;
    for (core::TimedCommand c : doc_->schedule().commands)
        if (c.step >= first_ && c.step <= last_) {
            c.time_s -= offset_s_;
            commands.push_back(c);
        }
    schedule_ = link::scheduleFromCommands(commands, slotMs_->value(),
                                           lastStep->start_s + lastStep->magnets.duration_s() - offset_s_);
    checkSchedule();
    if (!schedule_.ok())
        notes << schedule_.errors;
    else
        notes << tr("Steps %1 to %2: %Ln command(s) in %3 slots of %4 ms (%5 s)", "",
                    static_cast<int>(schedule_.entries.size()))
                     .arg(first_ + 1)
                     .arg(last_ + 1)
                     .arg(schedule_.total_slots)
                     .arg(schedule_.slot_ms)
                     .arg(QLocale().toString(schedule_.total_slots * schedule_.slot_ms / 1000.0, 'f', 2));
    scheduleInfo_->setText(notes.join(QLatin1Char('\n')));
    warningsLabel_->setText(warnings_.join(QLatin1Char('\n')));
    updateButtons();
}

void LinkDock::checkSchedule()
{
    // Cube IDs the 16-bit word cannot carry make the schedule unsendable.
    std::set<int> reported;
    for (const core::TimedCommand& c : schedule_.commands)
        if ((c.assignment.cube_id < 1 || c.assignment.cube_id > protocol::kMaxCubeId) &&
            reported.insert(c.assignment.cube_id).second)
            schedule_.errors << tr("Step %1: cube %2 is beyond the 16-bit command word (IDs 1 to %3)")
                                    .arg(c.step + 1)
                                    .arg(c.assignment.cube_id)
                                    .arg(protocol::kMaxCubeId);
    // One radio message per slot carries kMaxRadioCommands; the rest go in the following slots.
    std::map<int, int> perSlot;
    for (const auto& e : schedule_.entries) ++perSlot[e.slot];
    std::set<int> warnedSlots;
    for (std::size_t i = 0; i < schedule_.entries.size(); ++i) {
        const auto& e = schedule_.entries[i];
        const auto& c = schedule_.commands[i];
        const int count = perSlot[e.slot];
        if (count > protocol::kMaxRadioCommands && warnedSlots.insert(e.slot).second)
            warnings_ << tr("Step %1, %2: slot %3 has %4 commands; one radio message carries %5, so %n spill(s) into "
                            "the next slot (%6 ms late)",
                            "", count - protocol::kMaxRadioCommands)
                             .arg(c.step + 1)
                             .arg(c.release ? tr("release") : translatedName(core::phaseName(c.phase)))
                             .arg(e.slot)
                             .arg(count)
                             .arg(protocol::kMaxRadioCommands)
                             .arg(schedule_.slot_ms * ((count - 1) / protocol::kMaxRadioCommands));
        if (c.assignment.polarity != 0 && e.duty == 0)
            warnings_ << tr("Step %1: cube %2 magnet %3 is switched on at PWM duty 0: the cube leaves it off")
                             .arg(c.step + 1)
                             .arg(c.assignment.cube_id)
                             .arg(c.assignment.magnet_id);
        else if (c.assignment.duty < 0 || c.assignment.duty > 255)
            warnings_ << tr("Step %1: PWM duty %2 is outside the transmitter's 0 to 255; it is sent as %3")
                             .arg(c.step + 1)
                             .arg(c.assignment.duty)
                             .arg(e.duty);
    }
}

QString LinkDock::progressText() const
{
    if (flightStep_ < 0) return {};
    const QString phase = flightPhase_ < 0   ? tr("waiting")
                          : flightPhase_ > 2 ? tr("release")
                                             : translatedName(core::phaseName(core::PhaseKind(flightPhase_)));
    return tr("step %1 of %2, %3").arg(flightStep_ + 1).arg(doc_->stepCount()).arg(phase);
}

void LinkDock::onSlot(int slot)
{
    if (!flying_ || first_ < 0) return;
    const double t = slot * schedule_.slot_ms / 1000.0 + offset_s_;
    int step = last_;
    double in = 0;
    for (int k = first_; k <= last_; ++k) {
        const core::ReplayStep* s = doc_->replayStep(k);
        if (!s) break;
        step = k;
        in = t - s->start_s;
        if (t < s->start_s + s->magnets.duration_s()) break;
    }
    const core::ReplayStep* s = doc_->replayStep(step);
    int phase = -1;
    if (s && in >= 0) {
        double end = 0;
        phase = 3;
        for (int p = 0; p < 3; ++p)
            if (in < (end += s->magnets.phases[p].duration_s)) {
                phase = p;
                break;
            }
    }
    flightStep_ = step;
    flightPhase_ = phase;
    progress_->setFormat(progressText());
    emit flightPosition(step, in);
}

void LinkDock::connectPort()
{
    // A listed port carries its device path; anything typed is taken as a path.
    const int listed = port_->findText(port_->currentText());
    const QString path = listed >= 0 && !port_->itemData(listed).toString().isEmpty()
                             ? port_->itemData(listed).toString()
                             : port_->currentText().trimmed();
    if (path.isEmpty()) {
        showError(tr("Type or pick a port first."));
        return;
    }
    link::SerialSettings s;
    s.path = path;
    s.baud = baud_->currentData().toInt() > 0 ? baud_->currentData().toInt() : baud_->currentText().toInt();
    s.dtr = dtr_->isChecked();
    link_ = std::make_unique<TransmitterLink>(factory_(s), options_);
    error_->clear();
    connect(link_.get(), &TransmitterLink::logged, this, &LinkDock::appendLog);
    connect(link_.get(), &TransmitterLink::errorOccurred, this, &LinkDock::showError);
    connect(link_.get(), &TransmitterLink::stateChanged, this, [this](TransmitterLink::State st) {
        updateButtons();
        emit linkStateChanged(st);
    });
    connect(link_.get(), &TransmitterLink::roundTrip, this, [this](double) { updateButtons(); });
    connect(link_.get(), &TransmitterLink::progress, this, [this](int, int, int slot, int total) {
        progress_->setRange(0, std::max(1, total));
        progress_->setValue(std::min(slot, std::max(1, total)));
        onSlot(slot);
    });
    connect(link_.get(), &TransmitterLink::streamFinished, this, [this](bool completed, const QString&) {
        if (completed) progress_->setValue(progress_->maximum());
        if (flying_) {
            flying_ = false;
            progress_->setFormat(completed ? tr("steps %1 to %2 done").arg(first_ + 1).arg(last_ + 1)
                                           : tr("stopped at %1").arg(progressText()));
            emit flightEnded(completed, completed ? last_ : flightStep_);
            rebuildSchedule();
        }
        updateButtons();
    });
    link_->open();
    updateButtons();
}

void LinkDock::disconnectPort()
{
    if (link_) link_->close();
    updateButtons();
}

void LinkDock::startStream(bool withTrigger)
{
    if (!link_ || link_->state() != TransmitterLink::State::Ready) return;
    progress_->setRange(0, std::max(1, schedule_.total_slots));
    progress_->setValue(0);
    if (!link_->startStream(schedule_, withTrigger)) {
        updateButtons();
        return;
    }
    flying_ = true;
    flightStep_ = first_;
    flightPhase_ = -1;
    progress_->setFormat(progressText());
    emit flightPosition(first_, -1.0);
    updateButtons();
}

void LinkDock::arm() { startStream(false); }

void LinkDock::trigger()
{
    if (!link_) return;
    if (link_->state() == TransmitterLink::State::Streaming)
        link_->trigger();
    else
        startStream(true);
}

void LinkDock::abort()
{
    if (link_) link_->abort();
}

void LinkDock::powerDownAll()
{
    if (!link_) return;
    // Power down while running stops the run too: nothing may switch a magnet back on.
    if (link_->state() == TransmitterLink::State::Streaming)
        link_->abort();
    else
        link_->allOff();
}

void LinkDock::showError(const QString& message)
{
    ++errorCount_;
    lastError_ = message;
    error_->setText(message);
    updateButtons();
}

void LinkDock::appendLog(qint64 ms, bool outgoing, const QString& text)
{
    log_->appendPlainText(QStringLiteral("%1 %2 %3")
                              .arg(static_cast<double>(ms) / 1000.0, 9, 'f', 3)
                              .arg(outgoing ? QStringLiteral(">") : QStringLiteral("<"), text));
}

QString LinkDock::logText() const { return log_->toPlainText(); }

bool LinkDock::saveLog(const QString& path)
{
    const QString error = saveFile(path, log_->toPlainText().toUtf8() + '\n');
    if (!error.isEmpty()) showError(tr("Cannot save the log: %1").arg(error));
    return error.isEmpty();
}

QString LinkDock::stateText() const
{
    if (!link_) return tr("not connected");
    switch (link_->state()) {
    case TransmitterLink::State::Closed: return tr("not connected");
    case TransmitterLink::State::Connecting: return tr("waiting for the transmitter...");
    case TransmitterLink::State::Ready: return tr("connected");
    case TransmitterLink::State::Streaming: return tr("streaming");
    case TransmitterLink::State::Failed: return tr("failed (connect again)");
    }
    return {};
}

void LinkDock::updateButtons()
{
    const auto st = link_ ? link_->state() : TransmitterLink::State::Closed;
    const bool open = st == TransmitterLink::State::Connecting || st == TransmitterLink::State::Ready ||
                      st == TransmitterLink::State::Streaming;
    const bool ready = st == TransmitterLink::State::Ready;
    const bool streaming = st == TransmitterLink::State::Streaming;
    const bool sendable = schedule_.ok() && !schedule_.entries.empty();
    connect_->setEnabled(!open);
    disconnect_->setEnabled(open);
    port_->setEnabled(!open);
    baud_->setEnabled(!open);
    dtr_->setEnabled(!open);
    arm_->setEnabled(ready && sendable);
    trigger_->setEnabled((ready && sendable) || streaming);
    abort_->setEnabled(ready || streaming);
    powerDown_->setEnabled(ready || streaming);
    slotMs_->setEnabled(!streaming);
    what_->setEnabled(!streaming);
    state_->setText(stateText());
    if (link_) {
        const link::LinkStats& s = link_->stats();
        health_->setText(tr("round trip %1; acknowledged %2, refused %3, sent again %4, errors %5")
                             .arg(s.last_round_trip_ms >= 0
                                      ? tr("%1 ms").arg(QLocale().toString(s.last_round_trip_ms, 'f', 0))
                                      : tr("-"))
                             .arg(s.acks)
                             .arg(s.naks)
                             .arg(s.retransmissions)
                             .arg(errorCount_));
    } else {
        health_->setText(tr("-"));
    }
}

} // namespace evmc::app
