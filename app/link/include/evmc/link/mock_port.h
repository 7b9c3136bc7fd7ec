// An in-memory Port for tests: records what is written, delivers bytes, and can stall writes,
// refuse to open, fail writes, or unplug. A "device" callback sees every byte that goes out.
#pragma once

#include "evmc/link/port.h"

#include <functional>

namespace evmc::app::link {

class MockPort : public Port {
    Q_OBJECT
public:
    explicit MockPort(QString name = QStringLiteral("mock"), QObject* parent = nullptr);

    QString name() const override { return name_; }
    bool open() override;
    void close() override;
    bool isOpen() const override { return open_; }
    qint64 write(const QByteArray& data) override;
    qint64 bytesToWrite() const override { return pending_.size(); }
    QByteArray readAll() override;
    QString errorString() const override { return error_; }
    void discardOutput() override;
    void flushOutput(int timeout_ms) override;

    // Test controls.
    void deliver(const QByteArray& bytes); // as if the device sent them
    void setStalled(bool stalled);         // writes pile up in bytesToWrite()
    void unplug(const QString& message = QStringLiteral("mock: device removed"));
    bool refuse_open = false;
    bool fail_writes = false;
    std::function<void(const QByteArray&)> device; // sees the bytes once they leave the buffer

    QByteArray written;     // everything that left the buffer
    qint64 max_pending = 0; // the largest bytesToWrite() ever seen
    int write_calls = 0;
    int write_calls_while_closed = 0;
    qint64 discarded = 0; // bytes dropped by discardOutput()

private:
    void drain();

    QString name_;
    QString error_;
    bool open_ = false;
    bool stalled_ = false;
    QByteArray pending_;
    QByteArray incoming_;
};

} // namespace evmc::app::link
