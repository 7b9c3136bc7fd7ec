// The Link dock: the serial link to the transmitter. Port list with refresh and a typed path (a
// pty is not listed), baud, DTR; connect/disconnect (waiting out a Nano's reset); link health
// (state, ping round trip, acks, naks, errors); what the document holds as a timed schedule (the
// whole script, the current step or the selected steps; slot length configurable; it stops before
// the first illegal step and says so), with warnings about what the hardware cannot do as
// planned, each with its step; Arm, Trigger, Abort (all off ahead of the queue, then stop), Power
// down all; progress in steps and phases; a log of every frame with times, saved to a file.
// Errors show once in the dock, never as a flood of dialogs.
#pragma once

#include "evmc/link/link_schedule.h"
#include "evmc/link/port.h"
#include "evmc/link/serial_port.h"
#include "evmc/link/transmitter_link.h"

#include "evmc/model/document.h"

#include "evmc/core/script.h"

#include <QWidget>

#include <functional>
#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace evmc::app {

class LinkDock : public QWidget {
    Q_OBJECT
public:
    explicit LinkDock(Document* document, QWidget* parent = nullptr);
    ~LinkDock() override;

    using PortFactory = std::function<std::unique_ptr<link::Port>(const link::SerialSettings&)>;
    // Tests put an in-memory port here; the default opens a QSerialPort.
    void setPortFactory(PortFactory factory) { factory_ = std::move(factory); }
    void setLinkOptions(const link::LinkOptions& o) { options_ = o; }

    link::TransmitterLink* transmitterLink() { return link_.get(); }
    const link::LinkSchedule& schedule() const { return schedule_; }
    QString logText() const;
    QString lastError() const { return lastError_; }
    int errorCount() const { return errorCount_; }
    // What the hardware cannot do as planned in the schedule, each naming its step.
    QStringList warnings() const { return warnings_; }
    QString progressText() const;
    // The steps the schedule carries (0-based, first..last), or -1 when it carries none.
    int firstStep() const { return first_; }
    int lastStep() const { return last_; }
    enum class Range { WholeScript, CurrentStep, SelectedSteps };
    void setRange(Range r);

public slots:
    void refreshPorts();
    void connectPort();
    void disconnectPort();
    void arm();
    void trigger();
    void abort();
    void powerDownAll();
    bool saveLog(const QString& path);

signals:
    void linkStateChanged(evmc::app::link::TransmitterLink::State state);
    // While a schedule runs: the step executing (0-based) and how far into its maneuver the
    // transmitter is (negative: in the wait before it), from the transmitter's slot reports.
    void flightPosition(int step, double t_in_step_s);
    // The run ended: `completed`, or stopped (abort, failure) during step `step`.
    void flightEnded(bool completed, int step);

private:
    void buildUi();
    void rebuildSchedule();
    void checkSchedule();
    void onSlot(int slot);
    void startStream(bool withTrigger);
    void updateButtons();
    void showError(const QString& message);
    void appendLog(qint64 ms, bool outgoing, const QString& text);
    QString stateText() const;

    PortFactory factory_;
    link::LinkOptions options_;
    std::unique_ptr<link::TransmitterLink> link_;
    Document* doc_;
    link::LinkSchedule schedule_;
    double offset_s_ = 0; // script time of slot 0
    int first_ = -1, last_ = -1;
    int flightStep_ = -1;
    int flightPhase_ = -1;
    bool flying_ = false;
    QStringList warnings_;
    QLabel* warningsLabel_ = nullptr;
    QString lastError_;
    int errorCount_ = 0;

    QComboBox* port_ = nullptr;
    QComboBox* baud_ = nullptr;
    QCheckBox* dtr_ = nullptr;
    QPushButton* refresh_ = nullptr;
    QPushButton* connect_ = nullptr;
    QPushButton* disconnect_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* health_ = nullptr;
    QLabel* error_ = nullptr;
    QSpinBox* slotMs_ = nullptr;
    QComboBox* what_ = nullptr;
    QLabel* scheduleInfo_ = nullptr;
    QPushButton* arm_ = nullptr;
    QPushButton* trigger_ = nullptr;
    QPushButton* abort_ = nullptr;
    QPushButton* powerDown_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QPlainTextEdit* log_ = nullptr;
    QPushButton* saveLog_ = nullptr;
};

} // namespace evmc::app
