#include "evmc/link/transmitter_link.h"

#include "link_text.h"

#include "evmc/protocol/message_names.h"

#include <algorithm>

namespace evmc::app::link {

using namespace evmc::protocol;

namespace {

QString nakReasonText(std::uint8_t r)
{
    switch (r) {
    case kNakBadFrame: return Text::tr("the frame arrived damaged");
    case kNakUnknownType: return Text::tr("unknown message type");
    case kNakBadPayload: return Text::tr("malformed payload");
    case kNakWrongState: return Text::tr("not allowed in the transmitter's present state");
    case kNakQueueFull: return Text::tr("queue full");
    case kNakRadioFault: return Text::tr("its radio does not confirm its sends (radio fault)");
    default: return Text::tr("reason %1").arg(r);
    }
}

} // namespace

TransmitterLink::TransmitterLink(std::unique_ptr<Port> port, LinkOptions options, QObject* parent)
    : QObject(parent), port_(std::move(port)), options_(options)
{
    port_->setParent(nullptr);
    tick_.setInterval(options_.tick_ms);
    connect(&tick_, &QTimer::timeout, this, &TransmitterLink::onTick);
    connect(port_.get(), &Port::readyRead, this, &TransmitterLink::onReadyRead);
    connect(port_.get(), &Port::failed, this, [this](const QString& m) { fail(Text::tr("lost the port: %1").arg(m)); });
    connect(port_.get(), &Port::notice, this, [this](const QString& m) { log(false, m); });
    connect(port_.get(), &Port::bytesWritten, this,
            [this](qint64) { stall_since_ms_ = port_->bytesToWrite() > 0 ? nowMs() : -1; });
    clock_.start();
}

TransmitterLink::~TransmitterLink()
{
    tick_.stop();
    if (state_ == State::Streaming) abortBeforeLettingGo();
    if (port_->isOpen()) port_->close();
}

void TransmitterLink::setState(State s)
{
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void TransmitterLink::log(bool outgoing, const QString& text) { emit logged(nowMs(), outgoing, text); }

void TransmitterLink::open()
{
    if (state_ == State::Connecting || state_ == State::Ready || state_ == State::Streaming) return;
    decoder_.reset();
    queue_.clear();
    in_flight_.clear();
    copies_.clear();
    phase_ = Phase::None;
    status_.reset();
    stall_since_ms_ = -1;
    if (!port_->open()) {
        state_ = State::Closed; // so that fail() reports it
        setState(State::Connecting);
        fail(port_->errorString());
        return;
    }
    setState(State::Connecting);
    connect_started_ms_ = nowMs();
    last_boot_ping_ms_ = -1;
    log(true, Text::tr("opened %1; waiting for the transmitter to answer").arg(port_->name()));
    tick_.start();
    onTick();
}

void TransmitterLink::close()
{
    const bool was_streaming = state_ == State::Streaming;
    tick_.stop();
    if (was_streaming) abortBeforeLettingGo();
    queue_.clear();
    in_flight_.clear();
    phase_ = Phase::None;
    if (port_->isOpen()) port_->close();
    if (state_ != State::Closed) log(true, Text::tr("closed %1").arg(port_->name()));
    setState(State::Closed);
    if (was_streaming) emit streamFinished(false, Text::tr("the link was closed"));
}

void TransmitterLink::fail(const QString& message)
{
    if (state_ == State::Failed || state_ == State::Closed || giving_up_) return; // one error per failure
    giving_up_ = true;
    const bool was_streaming = state_ == State::Streaming;
    const bool device_may_run = state_ == State::Ready || state_ == State::Streaming;
    tick_.stop();
    queue_.clear();
    in_flight_.clear();
    phase_ = Phase::None;
    log(false, Text::tr("error: %1").arg(message));
    if (device_may_run) abortBeforeLettingGo();
    if (port_->isOpen()) port_->close();
    giving_up_ = false;
    setState(State::Failed);
    emit errorOccurred(message);
    if (was_streaming) emit streamFinished(false, message);
}

void TransmitterLink::abortBeforeLettingGo()
{
    if (!port_->isOpen()) return;
    // What waits in the buffer is stale now; the ABORT must not queue behind it.
    port_->discardOutput();
    std::uint8_t buf[kMaxWireFrame];
    if (next_seq_ == 0) next_seq_ = 1;
    const std::uint8_t seq = next_seq_++;
    const std::size_t n = encodeFrame(kMsgAbort, seq, nullptr, 0, buf, sizeof buf);
    const QByteArray wire(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
    int written = 0;
    // The same seq each time: the transmitter applies the first copy that arrives intact and
    // answers the others as retransmissions. Not through writeWire(): a failing write here must
    // not start another failure.
    for (int i = 0; i < options_.abort_copies && port_->isOpen(); ++i) {
        if (port_->write(wire) != wire.size()) break;
        stats_.bytes_sent += wire.size();
        ++written;
        ++stats_.aborts_before_letting_go;
        port_->flushOutput(50);
    }
    if (written > 0)
        log(true, Text::tr("ABORT seq %1 written %2 times before letting go of the port (not waiting for its answer)")
                      .arg(seq)
                      .arg(written));
}

void TransmitterLink::recordCopy(std::uint8_t seq)
{
    copies_.push_back(seq);
    // Copies whose answers never come (lost on the line) must not pile up.
    while (copies_.size() > 64) copies_.pop_front();
}

void TransmitterLink::answeredCopy(std::uint8_t seq)
{
    // Answers keep the order of the copies: the ones before the answered copy lost theirs.
    const auto it = std::find(copies_.begin(), copies_.end(), seq);
    if (it != copies_.end()) copies_.erase(copies_.begin(), it + 1);
}

bool TransmitterLink::resend(InFlight& f, bool damaged)
{
    if (!writeWire(f.wire)) return false;
    ++f.tries;
    ++stats_.retransmissions;
    if (damaged) {
        ++f.damaged;
        ++stats_.resent_damaged;
    } else {
        ++f.unanswered;
        ++stats_.resent_unanswered;
    }
    f.sent_ms = nowMs();
    recordCopy(f.seq);
    log(true, damaged ? Text::tr("%1 seq %2 sent again: the transmitter got it damaged (try %3)")
                            .arg(QString::fromLatin1(messageTypeName(f.frame.type)))
                            .arg(f.seq)
                            .arg(f.tries)
                      : Text::tr("%1 seq %2 sent again: no answer (try %3)")
                            .arg(QString::fromLatin1(messageTypeName(f.frame.type)))
                            .arg(f.seq)
                            .arg(f.tries));
    return true;
}

QString TransmitterLink::unansweredText(const InFlight& f) const
{
    const QString type = QString::fromLatin1(messageTypeName(f.frame.type));
    const int bad_answers = stats_.bad_frames_received - f.bad_answers_at_first_send;
    if (f.damaged == 0 && bad_answers == 0)
        return Text::tr("the transmitter does not answer (%1 sent %2 times, no reply)").arg(type).arg(f.tries);
    return Text::tr(
               "the line to the transmitter damages data: %1 was sent %2 times; the transmitter got %3 of the copies "
               "damaged, "
               "%4 damaged answers came back, and %5 copies had no answer at all (check the cable and the baud rate)")
        .arg(type)
        .arg(f.tries)
        .arg(f.damaged)
        .arg(bad_answers)
        .arg(f.unanswered);
}

bool TransmitterLink::normalInFlight() const
{
    return std::any_of(in_flight_.begin(), in_flight_.end(),
                       [](const InFlight& f) { return f.frame.type != kMsgAbort && f.frame.type != kMsgAllOff; });
}

bool TransmitterLink::writeWire(const QByteArray& wire)
{
    if (!port_->isOpen()) return false;
    const qint64 n = port_->write(wire);
    if (n != wire.size()) {
        fail(Text::tr("cannot write to %1: %2").arg(port_->name(), port_->errorString()));
        return false;
    }
    stats_.bytes_sent += n;
    if (stall_since_ms_ < 0 && port_->bytesToWrite() > 0) stall_since_ms_ = nowMs();
    return true;
}

bool TransmitterLink::transmit(const Outgoing& o, bool urgent)
{
    std::uint8_t buf[kMaxWireFrame];
    if (next_seq_ == 0) next_seq_ = 1; // seq 0 is what a NAK for an unreadable frame carries
    const std::uint8_t seq = next_seq_;
    const std::size_t n = encodeFrame(o.type, seq, reinterpret_cast<const std::uint8_t*>(o.payload.constData()),
                                      static_cast<std::uint8_t>(o.payload.size()), buf, sizeof buf);
    const QByteArray wire(reinterpret_cast<const char*>(buf), static_cast<qsizetype>(n));
    // The cap: a frame waits (and a stall is detected in onTick) rather than piling up.
    if (port_->bytesToWrite() + wire.size() > options_.write_buffer_cap) return false;
    ++next_seq_;
    if (!writeWire(wire)) return false;
    ++stats_.frames_sent;
    InFlight f;
    f.frame = o;
    f.seq = seq;
    f.wire = wire;
    f.sent_ms = nowMs();
    f.tries = 1;
    f.bad_answers_at_first_send = stats_.bad_frames_received;
    in_flight_.push_back(f);
    recordCopy(seq);
    last_sent_ms_ = f.sent_ms;
    log(true, describe(o.type, seq, o.payload) + (urgent ? Text::tr(" (ahead of the queue)") : QString()));
    return true;
}

void TransmitterLink::enqueue(std::uint8_t type, QByteArray payload, int entries)
{
    Outgoing o;
    o.type = type;
    o.payload = std::move(payload);
    o.entries = entries;
    queue_.push_back(o);
}

void TransmitterLink::sendUrgent(std::uint8_t type)
{
    Outgoing o;
    o.type = type;
    if (!transmit(o, true) && state_ != State::Failed) queue_.push_front(o);
}

bool TransmitterLink::startStream(const LinkSchedule& schedule, bool trigger)
{
    if (state_ != State::Ready) {
        emit errorOccurred(state_ == State::Streaming ? Text::tr("a schedule is already running")
                                                      : Text::tr("the transmitter is not connected"));
        return false;
    }
    if (!schedule.ok() || schedule.entries.empty()) {
        emit errorOccurred(schedule.ok() ? Text::tr("the schedule has no commands")
                                         : schedule.errors.join(QStringLiteral("; ")));
        return false;
    }
    schedule_ = schedule;
    trigger_wanted_ = trigger;
    trigger_sent_ = false;
    next_entry_ = 0;
    seen_running_ = false;
    stats_.entries_sent = 0;
    stats_.entries_total = static_cast<int>(schedule.entries.size());
    stats_.slot = 0;
    phase_ = Phase::Clearing;
    setState(State::Streaming);
    enqueue(kMsgClear);
    pump();
    return true;
}

void TransmitterLink::trigger()
{
    if (state_ != State::Streaming || trigger_sent_) return;
    trigger_wanted_ = true;
    pump();
}

void TransmitterLink::abort()
{
    if (state_ != State::Ready && state_ != State::Streaming) return;
    queue_.clear();
    if (state_ == State::Streaming) phase_ = Phase::Aborting;
    sendUrgent(kMsgAbort);
}

void TransmitterLink::allOff()
{
    if (state_ != State::Ready && state_ != State::Streaming) return;
    sendUrgent(kMsgAllOff);
}

void TransmitterLink::onReadyRead()
{
    const QByteArray bytes = port_->readAll();
    for (char c : bytes) {
        const auto r = decoder_.push(static_cast<std::uint8_t>(c));
        if (r == FrameDecoder::kFrameReady)
            onFrame(decoder_.frame());
        else if (r == FrameDecoder::kFrameRejected) {
            ++stats_.bad_frames_received;
            log(false, Text::tr("damaged frame received (error %1), dropped").arg(decoder_.lastError()));
        }
        if (state_ == State::Failed || state_ == State::Closed) return;
    }
}

void TransmitterLink::onFrame(const Frame& f)
{
    const QByteArray payload(reinterpret_cast<const char*>(f.payload), f.length);
    log(false, describe(f.type, f.seq, payload));
    if (f.type == kMsgNak && f.seq == 0) {
        // A copy arrived damaged: the oldest one not answered yet. Send that frame again, unless
        // it has been answered since (through another copy).
        ++stats_.naks;
        if (copies_.empty()) return;
        const std::uint8_t seq = copies_.front();
        copies_.pop_front();
        const auto damaged =
            std::find_if(in_flight_.begin(), in_flight_.end(), [&](const InFlight& x) { return x.seq == seq; });
        if (damaged == in_flight_.end()) return;
        if (damaged->damaged >= options_.damaged_retries) return fail(unansweredText(*damaged));
        resend(*damaged, true);
        return;
    }
    answeredCopy(f.seq);
    auto it = std::find_if(in_flight_.begin(), in_flight_.end(), [&](const InFlight& x) { return x.seq == f.seq; });
    if (it == in_flight_.end() && state_ == State::Connecting && f.type == kMsgAck) {
        // The answer to an earlier boot ping (already replaced by a newer one) proves the
        // transmitter is up just as well.
        AckPayload a{};
        if (readAck(f.payload, f.length, &a) && a.acked_type == kMsgPing) {
            Outgoing ping;
            ping.type = kMsgPing;
            InFlight stale;
            stale.frame = ping;
            stale.seq = f.seq;
            stale.sent_ms = nowMs();
            stale.tries = 2; // no round-trip sample from it
            in_flight_.push_back(stale);
            it = in_flight_.end() - 1;
        }
    }
    if (it == in_flight_.end()) return; // a late answer to a frame already given up or answered
    const InFlight sent = *it;
    in_flight_.erase(it);

    if (f.type == kMsgAck) {
        AckPayload a{};
        if (!readAck(f.payload, f.length, &a)) return;
        ++stats_.acks;
        if (sent.tries == 1) { // Karn: only unambiguous samples
            stats_.last_round_trip_ms = static_cast<double>(nowMs() - sent.sent_ms);
            emit roundTrip(stats_.last_round_trip_ms);
        }
        switch (sent.frame.type) {
        case kMsgPing:
            if (state_ == State::Connecting) {
                in_flight_.clear();
                setState(State::Ready);
                log(false, Text::tr("transmitter answered after %1 ms").arg(nowMs() - connect_started_ms_));
                emit ready();
                enqueue(kMsgStatus);
            }
            break;
        case kMsgClear:
            if (phase_ == Phase::Clearing) phase_ = Phase::Loading;
            break;
        case kMsgSchedule: stats_.entries_sent += sent.frame.entries; break;
        case kMsgArm:
            if (phase_ == Phase::Loading) phase_ = Phase::Armed;
            break;
        case kMsgAbort:
            updateFromDevice(a.state, a.free_entries, a.flags, a.slot);
            if (phase_ == Phase::Aborting) finishStream(false, Text::tr("aborted: every magnet switched off"));
            return pump();
        default: break;
        }
        updateFromDevice(a.state, a.free_entries, a.flags, a.slot);
    } else if (f.type == kMsgNak) {
        NakPayload n{};
        if (!readNak(f.payload, f.length, &n)) return;
        ++stats_.naks;
        device_free_ = n.free_entries;
        if (n.reason == kNakQueueFull && sent.frame.type == kMsgSchedule) {
            next_entry_ -= static_cast<std::size_t>(sent.frame.entries); // sent again when there is room
        } else {
            const QString m = Text::tr("the transmitter refused %1: %2")
                                  .arg(QString::fromLatin1(messageTypeName(sent.frame.type)), nakReasonText(n.reason));
            emit errorOccurred(m);
            if (state_ == State::Streaming && phase_ != Phase::Aborting) {
                queue_.clear();
                phase_ = Phase::Aborting;
                sendUrgent(kMsgAbort);
            }
        }
    } else if (f.type == kMsgStatusReport) {
        StatusReport s{};
        if (!readStatus(f.payload, f.length, &s)) return;
        status_ = s;
        if (sent.tries == 1) {
            stats_.last_round_trip_ms = static_cast<double>(nowMs() - sent.sent_ms);
            emit roundTrip(stats_.last_round_trip_ms);
        }
        emit statusReceived(s);
        updateFromDevice(s.state, s.free_entries, s.flags, s.slot);
    }
    pump();
}

void TransmitterLink::updateFromDevice(std::uint8_t state, std::uint8_t free_entries, std::uint8_t flags,
                                       std::uint16_t slot)
{
    device_free_ = free_entries;
    device_state_ = state;
    if (state_ != State::Streaming) return;
    stats_.slot = slot;
    if (state == kStateRunning) {
        seen_running_ = true;
        if (phase_ == Phase::Loading || phase_ == Phase::Armed) phase_ = Phase::Running;
    }
    emit progress(stats_.entries_sent, stats_.entries_total, stats_.slot, schedule_.total_slots);
    if (seen_running_ && state == kStateIdle && phase_ == Phase::Running) {
        const auto due = std::count_if(schedule_.entries.begin(), schedule_.entries.end(),
                                       [&](const ScheduleEntry& e) { return e.slot < slot; });
        const int not_sent = stats_.entries_total - static_cast<int>(due);
        if (flags & kFlagFinished)
            finishStream(true,
                         Text::tr("schedule completed: %1 commands in %2 slots").arg(stats_.entries_total).arg(slot));
        else if (flags & kFlagRadioFault)
            finishStream(
                false,
                Text::tr("the transmitter's radio failed (a send was not confirmed) at slot %1: the run was stopped, "
                         "%2 of %3 commands not sent; the cubes switch off by their watchdog")
                    .arg(slot)
                    .arg(not_sent)
                    .arg(stats_.entries_total));
        else if (flags & kFlagStalled)
            finishStream(false, Text::tr("the transmitter stopped the run at slot %1: it was itself stalled for 1 s or "
                                         "more and could not hear the host; "
                                         "%2 of %3 commands not sent")
                                    .arg(slot)
                                    .arg(not_sent)
                                    .arg(stats_.entries_total));
        else if (flags & kFlagHostLost)
            finishStream(false, Text::tr("the transmitter stopped the run at slot %1: it stopped hearing the host; %2 "
                                         "of %3 commands not sent")
                                    .arg(slot)
                                    .arg(not_sent)
                                    .arg(stats_.entries_total));
        else
            finishStream(false, Text::tr("the run was stopped at the transmitter (slot %1); %2 of %3 commands not sent")
                                    .arg(slot)
                                    .arg(not_sent)
                                    .arg(stats_.entries_total));
    }
}

void TransmitterLink::finishStream(bool completed, const QString& summary)
{
    phase_ = Phase::None;
    queue_.clear();
    if (state_ == State::Streaming) setState(State::Ready);
    log(false, summary);
    emit streamFinished(completed, summary);
}

void TransmitterLink::onTick()
{
    if (!port_->isOpen()) return;
    const qint64 now = nowMs();
    if (port_->bytesToWrite() > 0) {
        if (stall_since_ms_ < 0)
            stall_since_ms_ = now;
        else if (now - stall_since_ms_ >= options_.write_stall_ms)
            return fail(Text::tr("%1 does not take data: %2 bytes waiting for %3 ms")
                            .arg(port_->name())
                            .arg(port_->bytesToWrite())
                            .arg(now - stall_since_ms_));
    } else {
        stall_since_ms_ = -1;
    }

    if (state_ == State::Connecting) {
        if (now - connect_started_ms_ >= options_.boot_wait_ms)
            return fail(Text::tr("no answer from the transmitter on %1 within %2 s")
                            .arg(port_->name())
                            .arg(options_.boot_wait_ms / 1000.0));
        // The Nano is in its bootloader for 1-2 s after the open: ping until it answers. Old pings
        // are not sent again; a new one (new seq) replaces them.
        if (last_boot_ping_ms_ < 0 || now - last_boot_ping_ms_ >= options_.boot_ping_interval_ms) {
            in_flight_.clear();
            last_boot_ping_ms_ = now;
            Outgoing p;
            p.type = kMsgPing;
            transmit(p, false);
        }
        return;
    }

    for (InFlight& f : in_flight_) {
        if (now - f.sent_ms < options_.answer_timeout_ms) continue;
        if (f.unanswered >= options_.retries) return fail(unansweredText(f));
        if (!resend(f, false)) return;
    }
    pump();
}

void TransmitterLink::pump()
{
    if (state_ != State::Ready && state_ != State::Streaming) return;
    // Urgent frames that could not be written (full buffer) go first.
    while (!queue_.empty() && (queue_.front().type == kMsgAbort || queue_.front().type == kMsgAllOff)) {
        if (!transmit(queue_.front(), true)) return;
        queue_.pop_front();
    }
    if (normalInFlight()) return;
    if (!queue_.empty()) {
        if (transmit(queue_.front(), false)) queue_.pop_front();
        return;
    }
    const qint64 now = nowMs();
    if (state_ == State::Ready) {
        if (now - last_sent_ms_ >= options_.idle_ping_interval_ms) {
            Outgoing p;
            p.type = kMsgPing;
            transmit(p, false);
        }
        return;
    }
    if (phase_ == Phase::Loading || phase_ == Phase::Armed || phase_ == Phase::Running) {
        const std::size_t remaining = schedule_.entries.size() - next_entry_;
        const std::size_t n = std::min<std::size_t>(kMaxScheduleEntries, remaining);
        if (remaining > 0 && device_free_ >= static_cast<int>(n)) {
            std::uint8_t buf[kMaxPayload];
            const bool last = next_entry_ + n == schedule_.entries.size();
            const std::uint8_t len =
                writeSchedule(last ? kScheduleLastBatch : 0, schedule_.entries.data() + next_entry_,
                              static_cast<std::uint8_t>(n), buf);
            Outgoing o;
            o.type = kMsgSchedule;
            o.payload = QByteArray(reinterpret_cast<const char*>(buf), len);
            o.entries = static_cast<int>(n);
            if (transmit(o, false)) {
                next_entry_ += n;
                device_free_ -= static_cast<int>(n);
            }
            return;
        }
        if (phase_ == Phase::Loading) {
            Outgoing o;
            o.type = kMsgArm;
            o.payload = QByteArray(1, static_cast<char>(schedule_.slot_ms));
            transmit(o, false);
            return;
        }
        if (phase_ == Phase::Armed && trigger_wanted_ && !trigger_sent_) {
            Outgoing o;
            o.type = kMsgTrigger;
            if (transmit(o, false)) trigger_sent_ = true;
            return;
        }
        // Waiting for room in the queue, the button, or the end: poll the status. The polls also
        // tell the transmitter the host is still there.
        if (now - last_sent_ms_ >= options_.poll_interval_ms) {
            Outgoing o;
            o.type = kMsgStatus;
            transmit(o, false);
        }
    }
}

QString TransmitterLink::describe(std::uint8_t type, std::uint8_t seq, const QByteArray& payload) const
{
    const auto* p = reinterpret_cast<const std::uint8_t*>(payload.constData());
    const auto len = static_cast<std::uint8_t>(payload.size());
    QString s = QStringLiteral("%1 seq %2").arg(QString::fromLatin1(messageTypeName(type))).arg(seq);
    if (type == kMsgSchedule) {
        std::uint8_t n = 0;
        if (scheduleCount(len, &n) && n > 0)
            s += QStringLiteral(" %1 entries, slots %2-%3%4")
                     .arg(n)
                     .arg(readScheduleEntry(p, 0).slot)
                     .arg(readScheduleEntry(p, static_cast<std::uint8_t>(n - 1)).slot)
                     .arg((p[0] & kScheduleLastBatch) ? QStringLiteral(", last") : QString());
    } else if (type == kMsgArm && len == 1) {
        s += QStringLiteral(" slot %1 ms").arg(p[0]);
    } else if (type == kMsgAck) {
        AckPayload a{};
        if (readAck(p, len, &a))
            s += QStringLiteral(" %1 state %2 free %3 slot %4 flags 0x%5")
                     .arg(QString::fromLatin1(messageTypeName(a.acked_type)), QString::fromLatin1(stateName(a.state)))
                     .arg(a.free_entries)
                     .arg(a.slot)
                     .arg(a.flags, 2, 16, QLatin1Char('0'));
    } else if (type == kMsgNak) {
        NakPayload n{};
        if (readNak(p, len, &n))
            s += QStringLiteral(" %1: %2").arg(QString::fromLatin1(messageTypeName(n.acked_type)),
                                               nakReasonText(n.reason));
    } else if (type == kMsgStatusReport) {
        StatusReport r{};
        if (readStatus(p, len, &r))
            s += QStringLiteral(
                     " state %1 free %2/%3 slot %4 (%5 ms) packets %6 frames ok %7 bad %8 late %9 radio failures %10")
                     .arg(QString::fromLatin1(stateName(r.state)))
                     .arg(r.free_entries)
                     .arg(r.capacity)
                     .arg(r.slot)
                     .arg(r.slot_ms)
                     .arg(r.radio_packets)
                     .arg(r.frames_ok)
                     .arg(r.frames_bad)
                     .arg(r.late_entries)
                     .arg(r.radio_failures);
    }
    return s;
}

} // namespace evmc::app::link
