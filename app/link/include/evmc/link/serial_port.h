// Port over QSerialPort. Closes on ReadError as well as ResourceError: when a pty's peer goes away
// QSerialPort can report ReadError in a tight loop and never ResourceError (facts.md section 7).
#pragma once

#include "evmc/link/port.h"

#include <QSerialPort>

namespace evmc::app::link {

struct SerialSettings {
    QString path; // a device name (ttyUSB0) or any path (/dev/pts/5, a socat link)
    qint32 baud = 115200;
    bool dtr = true; // a Nano resets when DTR rises; on a pty DTR cannot be set at all
};

class SerialPort : public Port {
    Q_OBJECT
public:
    explicit SerialPort(SerialSettings settings, QObject* parent = nullptr);
    ~SerialPort() override;

    QString name() const override { return settings_.path; }
    bool open() override;
    void close() override;
    bool isOpen() const override { return port_.isOpen(); }
    qint64 write(const QByteArray& data) override;
    qint64 bytesToWrite() const override { return port_.bytesToWrite(); }
    QByteArray readAll() override { return port_.readAll(); }
    QString errorString() const override { return error_; }
    void discardOutput() override;
    void flushOutput(int timeout_ms) override;

    // The text for a port that will not open: what to do about it (the dialout group for a
    // permission error) as well as what went wrong.
    static QString openErrorText(const QString& path, QSerialPort::SerialPortError error, const QString& qt_text);

private:
    void onError(QSerialPort::SerialPortError e);

    SerialSettings settings_;
    QSerialPort port_;
    QString error_;
    bool failed_ = false;
};

} // namespace evmc::app::link
