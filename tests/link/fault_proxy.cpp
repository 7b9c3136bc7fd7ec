#include "fault_proxy.h"

#include <QElapsedTimer>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace evmc::test {

namespace {

bool makeRaw(int fd)
{
    termios t{};
    if (tcgetattr(fd, &t) != 0) return false;
    cfmakeraw(&t);
    return tcsetattr(fd, TCSANOW, &t) == 0;
}

void nonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK); }

} // namespace

FaultProxy::FaultProxy(std::uint32_t seed) : rng_(seed)
{
    timer_.setInterval(1);
    connect(&timer_, &QTimer::timeout, this, [this] {
        flush(up_);
        flush(down_);
    });
}

FaultProxy::~FaultProxy()
{
    up_.notifier.reset();
    down_.notifier.reset();
    for (int fd : {host_master_, host_slave_keep_, device_})
        if (fd >= 0) ::close(fd);
    if (!host_link_.isEmpty()) ::unlink(host_link_.toLocal8Bit().constData());
}

qint64 FaultProxy::nowMs() const
{
    static QElapsedTimer clock = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return clock.elapsed();
}

bool FaultProxy::start(const QString& host_link, const QString& device_path)
{
    host_master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (host_master_ < 0 || grantpt(host_master_) != 0 || unlockpt(host_master_) != 0) {
        error_ = QStringLiteral("cannot make a pty: %1").arg(QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    const char* slave = ptsname(host_master_);
    // Held open so that the master never sees a hang-up between host sessions; raw so that the
    // line discipline neither echoes nor translates.
    host_slave_keep_ = ::open(slave, O_RDWR | O_NOCTTY);
    if (host_slave_keep_ < 0 || !makeRaw(host_slave_keep_)) {
        error_ = QStringLiteral("cannot set up %1").arg(QString::fromLocal8Bit(slave));
        return false;
    }
    host_link_ = host_link;
    ::unlink(host_link.toLocal8Bit().constData());
    if (::symlink(slave, host_link.toLocal8Bit().constData()) != 0) {
        error_ = QStringLiteral("cannot link %1").arg(host_link);
        return false;
    }
    device_ = ::open(device_path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY);
    if (device_ < 0 || !makeRaw(device_)) {
        error_ = QStringLiteral("cannot open %1: %2").arg(device_path, QString::fromLocal8Bit(std::strerror(errno)));
        return false;
    }
    nonBlocking(host_master_);
    nonBlocking(device_);
    up_.from = host_master_;
    up_.to = device_;
    down_.from = device_;
    down_.to = host_master_;
    up_.notifier = std::make_unique<QSocketNotifier>(host_master_, QSocketNotifier::Read);
    down_.notifier = std::make_unique<QSocketNotifier>(device_, QSocketNotifier::Read);
    connect(up_.notifier.get(), &QSocketNotifier::activated, this,
            [this] { onReadable(up_, to_device, to_device_counts); });
    connect(down_.notifier.get(), &QSocketNotifier::activated, this,
            [this] { onReadable(down_, to_host, to_host_counts); });
    timer_.start();
    return true;
}

void FaultProxy::onReadable(Direction& d, const LineFaults& f, LineCounts& c)
{
    char buf[512];
    const ssize_t n = ::read(d.from, buf, sizeof buf);
    if (n <= 0) {
        // EIO: no process has the other end open right now (a host between sessions). Not a
        // fault of the line; poll again shortly instead of spinning on the notifier.
        if (n < 0 && errno != EAGAIN && errno != EINTR) {
            d.notifier->setEnabled(false);
            QTimer::singleShot(20, this, [&d] { d.notifier->setEnabled(true); });
        }
        return;
    }
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const qint64 due = nowMs() + f.delay_ms;
    for (ssize_t i = 0; i < n; ++i) {
        char b = buf[i];
        if (f.drop > 0 && u(rng_) < f.drop) {
            ++c.dropped;
            continue;
        }
        if (f.corrupt > 0 && u(rng_) < f.corrupt) {
            b = static_cast<char>(b ^ (1 << (rng_() % 8)));
            ++c.corrupted;
        }
        ++c.forwarded;
        d.pending.push_back({due, b});
    }
    flush(d);
}

void FaultProxy::flush(Direction& d)
{
    const qint64 now = nowMs();
    char out[512];
    std::size_t k = 0;
    while (k < d.pending.size() && k < sizeof out && d.pending[k].due_ms <= now) {
        out[k] = d.pending[k].byte;
        ++k;
    }
    if (k == 0) return;
    const ssize_t w = ::write(d.to, out, k);
    if (w > 0) d.pending.erase(d.pending.begin(), d.pending.begin() + w);
}

} // namespace evmc::test
