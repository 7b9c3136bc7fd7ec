// A fault-injecting serial line for the end-to-end tests: it makes a pseudo-terminal for the host
// (a symlink to it at host_link) and forwards every byte to and from a device pty (evmc-txemu's),
// dropping, corrupting or delaying bytes in either direction as told, changeable at any time
// while the test runs. Seeded, so a failure can be replayed.
#pragma once

#include <QObject>
#include <QSocketNotifier>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <deque>
#include <memory>
#include <random>

namespace evmc::test {

struct LineFaults {
    double drop = 0;    // probability a byte is lost
    double corrupt = 0; // probability a byte has one bit flipped
    int delay_ms = 0;   // every byte arrives this late
};

struct LineCounts {
    long forwarded = 0, dropped = 0, corrupted = 0;
};

class FaultProxy : public QObject {
public:
    explicit FaultProxy(std::uint32_t seed = 1);
    ~FaultProxy() override;
    // False (and error() says why) when a pty cannot be made or the device cannot be opened.
    bool start(const QString& host_link, const QString& device_path);
    const QString& error() const { return error_; }

    LineFaults to_device, to_host;
    LineCounts to_device_counts, to_host_counts;

private:
    struct Timed {
        qint64 due_ms;
        char byte;
    };
    struct Direction {
        int from = -1, to = -1;
        std::deque<Timed> pending;
        std::unique_ptr<QSocketNotifier> notifier;
    };
    void onReadable(Direction& d, const LineFaults& f, LineCounts& c);
    void flush(Direction& d);
    qint64 nowMs() const;

    std::mt19937 rng_;
    QString error_, host_link_;
    int host_master_ = -1, host_slave_keep_ = -1, device_ = -1;
    Direction up_, down_; // host -> device, device -> host
    QTimer timer_;
};

} // namespace evmc::test
