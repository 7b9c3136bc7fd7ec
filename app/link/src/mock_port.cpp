#include "evmc/link/mock_port.h"

#include <QTimer>

namespace evmc::app::link {

MockPort::MockPort(QString name, QObject* parent) : Port(parent), name_(std::move(name)) {}

bool MockPort::open()
{
    if (refuse_open) {
        error_ = QStringLiteral("%1: refused").arg(name_);
        return false;
    }
    open_ = true;
    return true;
}

void MockPort::close()
{
    open_ = false;
    pending_.clear();
}

qint64 MockPort::write(const QByteArray& data)
{
    ++write_calls;
    if (!open_) {
        ++write_calls_while_closed;
        return -1;
    }
    if (fail_writes) {
        error_ = QStringLiteral("%1: write failed").arg(name_);
        return -1;
    }
    pending_ += data;
    max_pending = std::max<qint64>(max_pending, pending_.size());
    if (!stalled_) QTimer::singleShot(0, this, &MockPort::drain);
    return data.size();
}

void MockPort::drain()
{
    if (stalled_ || !open_ || pending_.isEmpty()) return;
    const QByteArray out = pending_;
    pending_.clear();
    written += out;
    emit bytesWritten(out.size());
    if (device) device(out);
}

void MockPort::discardOutput()
{
    discarded += pending_.size();
    pending_.clear();
}

void MockPort::flushOutput(int) { drain(); }

QByteArray MockPort::readAll()
{
    QByteArray r;
    r.swap(incoming_);
    return r;
}

void MockPort::deliver(const QByteArray& bytes)
{
    if (!open_) return;
    incoming_ += bytes;
    emit readyRead();
}

void MockPort::setStalled(bool stalled)
{
    stalled_ = stalled;
    if (!stalled_) QTimer::singleShot(0, this, &MockPort::drain);
}

void MockPort::unplug(const QString& message)
{
    if (!open_) return;
    open_ = false;
    pending_.clear();
    error_ = message;
    emit failed(message);
}

} // namespace evmc::app::link
