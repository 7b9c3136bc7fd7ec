// The Link dock: the serial link to the transmitter. Port list with refresh and a typed path (a
// pty is not listed), baud, DTR; connect/disconnect (waiting out a Nano's reset); link health
// (state, ping round trip, acks, naks, errors); the current script as a timed schedule (slot
// length configurable); Arm, Trigger (the selected maneuver or the whole script), Abort (all off
// ahead of the queue, then stop), Power down all; progress; a log of every frame with times,
// saved to a file. Errors show once in the dock, never as a flood of dialogs.
#pragma once

#include "evmc/link/link_schedule.h"
#include "evmc/link/port.h"
#include "evmc/link/serial_port.h"
#include "evmc/link/transmitter_link.h"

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
    explicit LinkDock(QWidget* parent = nullptr);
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

public slots:
    // The script whose schedule Arm and Trigger send; rebuilt when the slot length changes.
    void setScript(const evmc::core::Script& script);
    // -1: the whole script; else the 0-based maneuver that "Trigger selected" sends.
    void setSelectedStep(int step);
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

private:
    void buildUi();
    void rebuildSchedule();
    void startStream(bool withTrigger);
    void updateButtons();
    void showError(const QString& message);
    void appendLog(qint64 ms, bool outgoing, const QString& text);
    QString stateText() const;

    PortFactory factory_;
    link::LinkOptions options_;
    std::unique_ptr<link::TransmitterLink> link_;
    core::Script script_;
    bool haveScript_ = false;
    int selectedStep_ = -1;
    link::LinkSchedule schedule_;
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
