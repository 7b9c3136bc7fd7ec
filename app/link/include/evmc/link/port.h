// The byte transport under TransmitterLink: a real serial port (SerialPort) or an in-memory one
// for tests (MockPort). The link never touches QSerialPort directly, so tests can stall writes,
// fail, and unplug at will.
#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>

namespace evmc::app::link {

class Port : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~Port() override = default;

    virtual QString name() const = 0;
    virtual bool open() = 0; // false: errorString() says why
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    virtual qint64 write(const QByteArray& data) = 0; // bytes accepted, -1 on failure
    virtual qint64 bytesToWrite() const = 0;          // accepted but not yet on the wire
    virtual QByteArray readAll() = 0;
    virtual QString errorString() const = 0;
    // For a link that is giving up: drop what waits in the output buffer (stale commands), then
    // push a last frame out, waiting at most timeout_ms for it to leave.
    virtual void discardOutput() = 0;
    virtual void flushOutput(int timeout_ms) = 0;

signals:
    void readyRead();
    void bytesWritten(qint64 bytes);
    // The port is gone (unplugged, peer closed, I/O error). Emitted once; the port is closed.
    void failed(const QString& message);
    // Something worth a line in the log that is not a failure (e.g. DTR unsupported on a pty).
    void notice(const QString& message);
};

} // namespace evmc::app::link
