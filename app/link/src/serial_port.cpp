#include "evmc/link/serial_port.h"

#include "link_text.h"

#include <grp.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace evmc::app::link {

SerialPort::SerialPort(SerialSettings settings, QObject* parent) : Port(parent), settings_(std::move(settings))
{
    connect(&port_, &QSerialPort::readyRead, this, &Port::readyRead);
    connect(&port_, &QSerialPort::bytesWritten, this, &Port::bytesWritten);
    connect(&port_, &QSerialPort::errorOccurred, this, &SerialPort::onError);
}

SerialPort::~SerialPort() { port_.close(); }

bool SerialPort::open()
{
    failed_ = false;
    port_.setPortName(settings_.path);
    port_.setBaudRate(settings_.baud);
    port_.setDataBits(QSerialPort::Data8);
    port_.setParity(QSerialPort::NoParity);
    port_.setStopBits(QSerialPort::OneStop);
    port_.setFlowControl(QSerialPort::NoFlowControl);
    if (!port_.open(QIODevice::ReadWrite)) {
        error_ = openErrorText(settings_.path, port_.error(), port_.errorString());
        return false;
    }
    // DTR: raising it resets a Nano (its bootloader then runs for 1-2 s); a pty has no modem
    // lines and refuses the ioctl, which is not an error for us.
    if (!port_.setDataTerminalReady(settings_.dtr)) {
        emit notice(
            Text::tr("%1: DTR cannot be set (%2); carrying on without it").arg(settings_.path, port_.errorString()));
        port_.clearError();
    }
    return true;
}

QString SerialPort::openErrorText(const QString& path, QSerialPort::SerialPortError error, const QString& qt_text)
{
    if (error != QSerialPort::PermissionError) return Text::tr("cannot open %1: %2").arg(path, qt_text);
    // Qt reports both "access denied" and "in use" as a permission error: tell them apart.
    const QByteArray native = path.toLocal8Bit();
    if (::access(native.constData(), R_OK | W_OK) != 0 && errno == EACCES) {
        // Serial devices belong to the group "dialout" on Debian and Ubuntu; say which group this
        // one has when it is another.
        QString group_name = QStringLiteral("dialout");
        struct stat st {};
        if (::stat(native.constData(), &st) == 0 && st.st_gid != 0)
            if (const struct group* g = ::getgrgid(st.st_gid)) group_name = QString::fromLocal8Bit(g->gr_name);
        return Text::tr("cannot open %1: permission denied. Add your user to the group '%2' "
                        "(sudo usermod -aG %2 $USER), then log out and in again")
            .arg(path, group_name);
    }
    return Text::tr("cannot open %1: %2 (is it open in another program, such as a serial monitor?)").arg(path, qt_text);
}

void SerialPort::discardOutput()
{
    if (port_.isOpen()) port_.clear(QSerialPort::Output);
}

void SerialPort::flushOutput(int timeout_ms)
{
    if (port_.isOpen() && port_.bytesToWrite() > 0) port_.waitForBytesWritten(timeout_ms);
}

void SerialPort::close()
{
    if (port_.isOpen()) port_.close();
}

qint64 SerialPort::write(const QByteArray& data)
{
    if (!port_.isOpen()) return -1;
    return port_.write(data);
}

void SerialPort::onError(QSerialPort::SerialPortError e)
{
    switch (e) {
    case QSerialPort::NoError:
    case QSerialPort::TimeoutError:
    case QSerialPort::UnsupportedOperationError: // DTR on a pty
    case QSerialPort::OpenError:                 // reported by open() itself
    case QSerialPort::NotOpenError: return;
    default: break;
    }
    if (failed_ || !port_.isOpen()) return;
    failed_ = true;
    // QSerialPort's own text for a vanished pty is "Inappropriate ioctl for device": say what
    // happened first, keep its text for the details.
    error_ =
        e == QSerialPort::ResourceError || e == QSerialPort::ReadError || e == QSerialPort::WriteError
            ? Text::tr("%1 went away (unplugged, or its other end closed): %2").arg(settings_.path, port_.errorString())
            : Text::tr("%1: %2").arg(settings_.path, port_.errorString());
    // Close first: a ReadError on a dead pty repeats for as long as the descriptor stays open.
    port_.close();
    emit failed(error_);
}

} // namespace evmc::app::link
