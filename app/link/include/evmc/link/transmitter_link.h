// The host side of the transmitter protocol (docs/protocol.md) over a Port: connects (waiting out
// a Nano's reset), keeps the link's health (ping round trip, acks, naks, errors), streams a
// schedule at the pace the transmitter's queue allows, and sends abort and all-off ahead of
// everything else.
//
// One frame at a time is in flight (stop-and-wait), except abort and all-off, which go at once.
// A frame without an answer is sent again (same seq, so the transmitter applies it once) up to
// `retries` times, then the link fails. A copy the transmitter reports damaged (NAK of seq 0) is
// sent again at once, and only that one: answers come in the order the copies went out, so the
// NAK belongs to the oldest copy not answered yet. Every failure is reported once through
// errorOccurred(); before the port closes, ABORT goes out a few times (best effort: the line may
// be what failed), so that a transmitter that still hears us stops at once instead of after its
// 1 s of host silence. Nothing more is written until open() is called again. The write buffer is
// capped: frames wait rather than pile up behind a port that does not drain.
#pragma once

#include "evmc/link/link_schedule.h"
#include "evmc/link/port.h"

#include "evmc/protocol/frame.h"
#include "evmc/protocol/messages.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace evmc::app::link {

struct LinkOptions {
    int answer_timeout_ms = 300; // an ack later than this: send again
    int retries = 3;             // sends again of a frame without an answer
    int damaged_retries =
        20; // sends again of a frame the transmitter reported damaged (long frames at 1 % bad bytes: half of them)
    int abort_copies = 3;    // ABORTs written before a failing or closing link lets go
    int boot_wait_ms = 4000; // opening a Nano resets it: 1-2 s of bootloader
    int boot_ping_interval_ms = 250;
    int poll_interval_ms = 100;       // status while a schedule runs (feeds the transmitter's host-silence timer)
    int idle_ping_interval_ms = 1000; // link health when nothing else is sent
    qint64 write_buffer_cap = 1024;   // bytes accepted by the port but not yet written
    int write_stall_ms = 1500;        // a buffer that does not drain this long is a failure
    int tick_ms = 25;                 // the housekeeping timer (runs only while open)
};

struct LinkStats {
    int frames_sent = 0;
    int retransmissions = 0;
    int resent_damaged = 0;           // of them: the transmitter reported the copy damaged
    int resent_unanswered = 0;        // of them: no answer within the answer timeout
    int aborts_before_letting_go = 0; // ABORT copies written by a failing or closing link
    int acks = 0;
    int naks = 0;
    int bad_frames_received = 0;
    qint64 bytes_sent = 0;
    double last_round_trip_ms = -1;
    int entries_sent = 0; // schedule entries acknowledged by the transmitter
    int entries_total = 0;
    int slot = 0; // the transmitter's current slot while running
};

class TransmitterLink : public QObject {
    Q_OBJECT
public:
    enum class State { Closed, Connecting, Ready, Streaming, Failed };
    Q_ENUM(State)

    explicit TransmitterLink(std::unique_ptr<Port> port, LinkOptions options = {}, QObject* parent = nullptr);
    ~TransmitterLink() override;

    Port& port() { return *port_; }
    State state() const { return state_; }
    const LinkStats& stats() const { return stats_; }
    const std::optional<evmc::protocol::StatusReport>& lastStatus() const { return status_; }
    // The monotonic clock (ms) at the time 0 of logged(): to place the log beside other records.
    qint64 clockReferenceMs() const { return clock_.msecsSinceReference(); }

    void open();  // Connecting, then Ready once the transmitter answers
    void close(); // Closed; no error

    // Uploads the schedule (as much as fits), arms with its slot length and, with `trigger`,
    // starts it; otherwise the transmitter's button starts it. Keeps feeding until the end.
    // False (and an error) when not Ready or the schedule has errors or no entries.
    bool startStream(const LinkSchedule& schedule, bool trigger);
    void trigger(); // starts an armed stream
    void abort();   // all-off ahead of the queue, queue emptied, stream stopped
    void allOff();  // all-off ahead of the queue (the "power down all" button)

signals:
    void stateChanged(evmc::app::link::TransmitterLink::State state);
    void ready();
    void errorOccurred(const QString& message);
    void logged(qint64 ms, bool outgoing, const QString& text); // every frame, both ways
    void progress(int entries_sent, int entries_total, int slot, int total_slots);
    void streamFinished(bool completed, const QString& summary);
    void statusReceived(const evmc::protocol::StatusReport& status);
    void roundTrip(double ms);

private:
    struct Outgoing {
        std::uint8_t type = 0;
        QByteArray payload;
        int entries = 0; // schedule entries in it
    };
    struct InFlight {
        Outgoing frame;
        std::uint8_t seq = 0;
        QByteArray wire;
        qint64 sent_ms = 0;
        int tries = 0;
        int damaged = 0;                   // copies the transmitter reported damaged
        int unanswered = 0;                // answer timeouts
        int bad_answers_at_first_send = 0; // stats_.bad_frames_received then
    };
    enum class Phase { None, Clearing, Loading, Armed, Running, Aborting };

    void setState(State s);
    void fail(const QString& message);
    void onReadyRead();
    void onFrame(const evmc::protocol::Frame& f);
    void onTick();
    void pump();
    bool transmit(const Outgoing& o, bool urgent);
    bool resend(InFlight& f, bool damaged); // false: the link failed (f is gone)
    void recordCopy(std::uint8_t seq);
    void answeredCopy(std::uint8_t seq);
    void abortBeforeLettingGo();
    QString unansweredText(const InFlight& f) const;
    bool writeWire(const QByteArray& wire);
    void enqueue(std::uint8_t type, QByteArray payload = {}, int entries = 0);
    void sendUrgent(std::uint8_t type);
    void updateFromDevice(std::uint8_t state, std::uint8_t free_entries, std::uint8_t flags, std::uint16_t slot);
    void finishStream(bool completed, const QString& summary);
    bool normalInFlight() const;
    qint64 nowMs() const { return clock_.elapsed(); }
    QString describe(std::uint8_t type, std::uint8_t seq, const QByteArray& payload) const;
    void log(bool outgoing, const QString& text);

    std::unique_ptr<Port> port_;
    LinkOptions options_;
    State state_ = State::Closed;
    QTimer tick_;
    QElapsedTimer clock_;
    evmc::protocol::FrameDecoder decoder_;
    std::uint8_t next_seq_ = 1;
    std::deque<Outgoing> queue_;
    std::vector<InFlight> in_flight_;
    std::deque<std::uint8_t> copies_; // the seq of every copy written and not answered yet, oldest first
    bool giving_up_ = false;
    qint64 connect_started_ms_ = 0;
    qint64 last_boot_ping_ms_ = -1;
    qint64 last_sent_ms_ = 0;
    qint64 stall_since_ms_ = -1;
    LinkStats stats_;
    std::optional<evmc::protocol::StatusReport> status_;

    // Streaming.
    Phase phase_ = Phase::None;
    LinkSchedule schedule_;
    bool trigger_wanted_ = false;
    bool trigger_sent_ = false;
    std::size_t next_entry_ = 0;
    int device_free_ = 0;
    std::uint8_t device_state_ = evmc::protocol::kStateIdle;
    bool seen_running_ = false;
};

} // namespace evmc::app::link
