#include "emulator.h"

#include "evmc/protocol/frame.h"
#include "evmc/protocol/message_names.h"
#include "evmc/protocol/messages.h"

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

namespace evmc::emulator {

namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_trigger = 0;
volatile std::sig_atomic_t g_power_down = 0;

void onSignal(int sig)
{
    if (sig == SIGUSR1)
        g_trigger = 1;
    else if (sig == SIGUSR2)
        g_power_down = 1;
    else
        g_stop = 1;
}

bool makeRaw(int fd)
{
    termios t{};
    if (tcgetattr(fd, &t) != 0) return false;
    cfmakeraw(&t);
    return tcsetattr(fd, TCSANOW, &t) == 0;
}

} // namespace

class Emulator::Recorder {
public:
    explicit Recorder(std::FILE* f) : f_(f)
    {
        if (f_) std::fprintf(f_, "time_ms,cube,magnet,polarity,duty,slot\n");
    }
    ~Recorder()
    {
        if (f_) std::fclose(f_);
    }
    // slot: the transmitter's message slot while running, else -1.
    void row(std::uint32_t t, int cube, int magnet, int polarity, int duty, int slot)
    {
        if (!f_) return;
        std::fprintf(f_, "%u,%d,%d,%d,%d,%d\n", t, cube, magnet, polarity, duty, slot);
        std::fflush(f_); // a killed emulator still leaves a complete record
    }

private:
    std::FILE* f_;
};

// Records what the cube logic tells its hardware; only changes make a row.
class Emulator::Magnets : public evmc::cube::MagnetDriver {
public:
    Magnets(Recorder& r, int cube, const Emulator& e) : recorder_(r), cube_(cube), emulator_(e) {}
    void setMagnet(std::uint8_t m, std::int8_t polarity, std::uint8_t duty) override
    {
        if (m < 1 || m > 12) return;
        if (polarity == 0) duty = 0;
        if (polarity_[m - 1] == polarity && duty_[m - 1] == duty) return;
        polarity_[m - 1] = polarity;
        duty_[m - 1] = duty;
        recorder_.row(emulator_.nowMs(), cube_, m, polarity, duty, emulator_.runningSlot());
    }
    void allOff() override
    {
        for (std::uint8_t m = 1; m <= 12; ++m) setMagnet(m, 0, 0);
    }

private:
    Recorder& recorder_;
    int cube_;
    const Emulator& emulator_;
    std::int8_t polarity_[12] = {};
    std::uint8_t duty_[12] = {};
};

class Emulator::Radio : public evmc::transmitter::RadioSink {
public:
    explicit Radio(Emulator& e) : e_(e) {}
    bool send(const std::uint8_t* payload) override
    {
        const std::uint32_t t = e_.nowMs();
        if (after(t, e_.options_.radio_dies_after_ms)) {
            if (!dead_reported_) e_.event("radio-dead", "sends unconfirmed");
            dead_reported_ = true;
            return false; // as a dead nRF24L01: TX_DS never comes
        }
        if (after(t, e_.options_.radio_unheard_after_ms)) {
            if (!dead_reported_) e_.event("radio-dead", "unheard");
            dead_reported_ = true;
            return true; // the transmitter believes it sent: the cubes hear nothing
        }
        for (auto& c : e_.cubes_) c->onRadioPayload(payload, evmc::protocol::kRadioPayloadBytes, t);
        return true;
    }

private:
    static bool after(std::uint32_t t, int ms) { return ms >= 0 && t >= static_cast<std::uint32_t>(ms); }
    Emulator& e_;
    bool dead_reported_ = false;
};

class Emulator::Host : public evmc::transmitter::HostSink {
public:
    explicit Host(Emulator& e) : e_(e) {}
    void write(const std::uint8_t* data, std::uint8_t length) override
    {
        pending.append(reinterpret_cast<const char*>(data), length);
    }
    // Writes what the port takes; false on a hang-up.
    bool flush()
    {
        while (!pending.empty()) {
            const ssize_t n = ::write(e_.fd_, pending.data(), pending.size());
            if (n > 0)
                pending.erase(0, static_cast<std::size_t>(n));
            else if (n < 0 && (errno == EAGAIN || errno == EINTR))
                return true;
            else
                return false;
        }
        return true;
    }
    std::string pending;

private:
    Emulator& e_;
};

Emulator::Emulator(Options options) : options_(std::move(options)), start_(std::chrono::steady_clock::now()) {}

Emulator::~Emulator()
{
    if (events_) std::fclose(events_);
    if (fd_ >= 0) ::close(fd_);
    if (keep_slave_fd_ >= 0) ::close(keep_slave_fd_);
    if (!options_.pty_link.empty()) ::unlink(options_.pty_link.c_str());
}

int Emulator::runningSlot() const
{
    // During a radio send the controller is still on the slot it is serving.
    return transmitter_ && transmitter_->state() == evmc::protocol::kStateRunning ? transmitter_->slot() : -1;
}

std::uint32_t Emulator::nowMs() const
{
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start_).count());
}

void Emulator::event(const char* what, const std::string& detail)
{
    if (!events_) return;
    std::fprintf(events_, "%u,%s,%s\n", nowMs(), what, detail.c_str());
    std::fflush(events_);
}

bool Emulator::openPort()
{
    if (options_.create_pty) {
        fd_ = posix_openpt(O_RDWR | O_NOCTTY);
        if (fd_ < 0 || grantpt(fd_) != 0 || unlockpt(fd_) != 0) {
            std::fprintf(stderr, "evmc-txemu: cannot create a pseudo-terminal: %s\n", std::strerror(errno));
            return false;
        }
        const char* slave = ptsname(fd_);
        keep_slave_fd_ = ::open(slave, O_RDWR | O_NOCTTY);
        if (keep_slave_fd_ >= 0) makeRaw(keep_slave_fd_);
        if (!options_.pty_link.empty()) {
            ::unlink(options_.pty_link.c_str());
            if (::symlink(slave, options_.pty_link.c_str()) != 0) {
                std::fprintf(stderr, "evmc-txemu: cannot link %s to %s: %s\n", options_.pty_link.c_str(), slave,
                             std::strerror(errno));
                return false;
            }
        }
        std::printf("%s\n", slave);
        std::fflush(stdout);
    } else {
        fd_ = ::open(options_.port.c_str(), O_RDWR | O_NOCTTY);
        if (fd_ < 0) {
            std::fprintf(stderr, "evmc-txemu: cannot open %s: %s\n", options_.port.c_str(), std::strerror(errno));
            return false;
        }
        if (!makeRaw(fd_)) {
            std::fprintf(stderr, "evmc-txemu: %s is not a terminal: %s\n", options_.port.c_str(), std::strerror(errno));
            return false;
        }
    }
    const int flags = fcntl(fd_, F_GETFL);
    fcntl(fd_, F_SETFL, flags | O_NONBLOCK);
    return true;
}

int Emulator::run()
{
    std::FILE* record = nullptr;
    if (!options_.record_path.empty()) {
        record = std::fopen(options_.record_path.c_str(), "w");
        if (!record) {
            std::fprintf(stderr, "evmc-txemu: cannot write %s: %s\n", options_.record_path.c_str(),
                         std::strerror(errno));
            return 2;
        }
    }
    if (!options_.events_path.empty()) {
        events_ = std::fopen(options_.events_path.c_str(), "w");
        if (!events_) {
            std::fprintf(stderr, "evmc-txemu: cannot write %s: %s\n", options_.events_path.c_str(),
                         std::strerror(errno));
            return 2;
        }
        std::fprintf(events_, "time_ms,event,detail\n");
        // The monotonic clock at time 0, so that a test can place the host's own times (its
        // QElapsedTimer runs on the same clock) on this file's.
        const auto since_boot =
            std::chrono::duration_cast<std::chrono::milliseconds>(start_.time_since_epoch()).count();
        std::fprintf(events_, "0,clock,monotonic %lld\n", static_cast<long long>(since_boot));
        std::fflush(events_);
    }
    recorder_ = std::make_unique<Recorder>(record);
    if (!openPort()) return 3;

    for (int id : options_.cube_ids) {
        magnets_.push_back(std::make_unique<Magnets>(*recorder_, id, *this));
        cubes_.push_back(std::make_unique<evmc::cube::CubeController>(
            *magnets_.back(), static_cast<std::uint16_t>(id), static_cast<std::uint16_t>(options_.watchdog_ms)));
        cubes_.back()->begin(nowMs());
    }
    radio_ = std::make_unique<Radio>(*this);
    host_ = std::make_unique<Host>(*this);
    transmitter_ = std::make_unique<evmc::transmitter::TransmitterController>(*radio_, *host_);
    transmitter_->begin(nowMs());

    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    for (int s : {SIGTERM, SIGINT, SIGUSR1, SIGUSR2}) sigaction(s, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);

    std::uint8_t last_state = transmitter_->state();
    std::vector<std::uint16_t> trips(cubes_.size(), 0);
    evmc::protocol::FrameDecoder spy; // decodes the host's frames a second time, for the events log
    int code = 0;
    while (!g_stop) {
        if (options_.duration_s > 0 && nowMs() >= static_cast<std::uint32_t>(options_.duration_s * 1000)) break;
        const std::uint32_t now = nowMs();
        int timeout = static_cast<int>(static_cast<std::int32_t>(transmitter_->nextSlotMs() - now));
        if (timeout < 0) timeout = 0;
        if (timeout > 50) timeout = 50;
        pollfd p{fd_, static_cast<short>(POLLIN | (host_->pending.empty() ? 0 : POLLOUT)), 0};
        const int r = ::poll(&p, 1, timeout);
        if (r < 0 && errno != EINTR) break;
        // A loaded machine can leave this process unscheduled for longer than a slot: report it,
        // so that a test can tell the emulator's lateness from a protocol error.
        const int late_ms =
            static_cast<int>(static_cast<std::int32_t>(nowMs() - (now + static_cast<std::uint32_t>(timeout))));
        if (late_ms > 10) event("stall", std::to_string(late_ms) + " ms late");
        if (g_trigger) {
            g_trigger = 0;
            event("button", "trigger");
            transmitter_->pressTrigger(nowMs());
        }
        if (g_power_down) {
            g_power_down = 0;
            event("button", "power-down");
            transmitter_->pressPowerDown();
        }
        if (r > 0 && (p.revents & POLLIN)) {
            std::uint8_t buf[256];
            const ssize_t n = ::read(fd_, buf, sizeof buf);
            if (n > 0) {
                for (ssize_t i = 0; i < n; ++i) {
                    if (spy.push(buf[i]) == evmc::protocol::FrameDecoder::kFrameReady)
                        event("frame", std::string(evmc::protocol::messageTypeName(spy.frame().type)) + " seq " +
                                           std::to_string(spy.frame().seq));
                    transmitter_->onHostByte(buf[i], nowMs());
                }
            } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
                event("hangup", "");
                break;
            }
        } else if (r > 0 && (p.revents & (POLLHUP | POLLERR))) {
            event("hangup", "");
            break;
        }
        const std::uint32_t t = nowMs();
        transmitter_->tick(t);
        for (std::size_t i = 0; i < cubes_.size(); ++i) {
            cubes_[i]->tick(t);
            if (cubes_[i]->watchdogTrips() != trips[i]) {
                trips[i] = cubes_[i]->watchdogTrips();
                event("watchdog", "cube " + std::to_string(cubes_[i]->id()));
            }
        }
        if (transmitter_->state() != last_state) {
            last_state = transmitter_->state();
            event("state", evmc::protocol::stateName(last_state));
        }
        if (!host_->flush()) {
            event("hangup", "write");
            break;
        }
    }
    return code;
}

} // namespace evmc::emulator
