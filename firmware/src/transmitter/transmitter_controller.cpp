#include "evmc/firmware/transmitter/transmitter_controller.h"

#include "evmc/protocol/command.h"

namespace evmc {
namespace transmitter {

using namespace protocol;

namespace {
bool reached(uint32_t now, uint32_t when) { return static_cast<int32_t>(now - when) >= 0; }
} // namespace

TransmitterController::TransmitterController(RadioSink& radio, HostSink& host) : radio_(radio), host_(host)
{
    begin(0);
}

void TransmitterController::begin(uint32_t now_ms)
{
    decoder_.reset();
    state_ = kStateIdle;
    flags_ = 0;
    slot_ms_ = kDefaultSlotMs;
    slot_ = 0;
    next_slot_ms_ = now_ms;
    last_host_ms_ = now_ms;
    last_seen_ms_ = now_ms;
    stale_until_ms_ = now_ms;
    stale_ = false;
    radio_ok_ = true;
    head_ = 0;
    count_ = 0;
    // Power-up of the transmitter: tell every cube to switch off, whatever it was doing.
    all_off_pending_ = true;
    immediate_count_ = 0;
    forgetAnswered();
    radio_packets_ = 0;
    frames_ok_ = 0;
    frames_bad_ = 0;
    late_entries_ = 0;
    radio_failures_ = 0;
}

StatusReport TransmitterController::status() const
{
    StatusReport s;
    s.state = state_;
    s.flags = flags_;
    s.free_entries = freeEntries();
    s.capacity = kQueueCapacity;
    s.slot_ms = slot_ms_;
    s.slot = slot_;
    s.radio_packets = radio_packets_;
    s.frames_ok = frames_ok_;
    s.frames_bad = frames_bad_;
    s.late_entries = late_entries_;
    s.radio_failures = radio_failures_;
    return s;
}

void TransmitterController::noteTime(uint32_t now_ms)
{
    const int32_t gap = static_cast<int32_t>(now_ms - last_seen_ms_);
    if (gap >= static_cast<int32_t>(kStallMs)) {
        if (state_ == kStateRunning) abort(kFlagStalled | kFlagHostLost);
        decoder_.reset(); // a frame cut by the stall
        stale_ = true;
        stale_until_ms_ = now_ms + kStaleWindowMs;
    }
    if (stale_ && reached(now_ms, stale_until_ms_)) stale_ = false;
    if (gap > 0) last_seen_ms_ = now_ms;
}

void TransmitterController::onHostByte(uint8_t byte, uint32_t now_ms)
{
    noteTime(now_ms);
    // The silence is judged before this byte counts: bytes that were buffered while this
    // controller was not running must not make a silent host look alive.
    if (state_ == kStateRunning && static_cast<uint32_t>(now_ms - last_host_ms_) >= kHostSilenceMs)
        abort(kFlagHostLost);
    const FrameDecoder::Result r = decoder_.push(byte);
    if (r == FrameDecoder::kFrameReady) {
        ++frames_ok_;
        const Frame& f = decoder_.frame();
        if (stale_ && f.type != kMsgAbort && f.type != kMsgAllOff) return; // buffered during a stall
        last_host_ms_ = now_ms;
        handleFrame(f, now_ms);
    } else if (r == FrameDecoder::kFrameRejected) {
        ++frames_bad_;
        sendNak(0, 0, kNakBadFrame);
    }
}

void TransmitterController::sendFrame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length)
{
    uint8_t wire[kMaxWireFrame];
    const size_t n = encodeFrame(type, seq, payload, length, wire, sizeof(wire));
    if (n == 0) return;
    host_.write(wire, static_cast<uint8_t>(n));
}

void TransmitterController::forgetAnswered()
{
    for (uint8_t i = 0; i < kRemembered; ++i) answered_[i].used = false;
    answered_next_ = 0;
    answering_ = -1;
}

void TransmitterController::sendAck(uint8_t type, uint8_t seq)
{
    AckPayload a;
    a.acked_type = type;
    a.state = state_;
    a.free_entries = freeEntries();
    a.flags = flags_;
    a.slot = slot_;
    uint8_t p[kAckBytes];
    writeAck(a, p);
    sendFrame(kMsgAck, seq, p, kAckBytes);
}

void TransmitterController::sendNak(uint8_t type, uint8_t seq, uint8_t reason)
{
    NakPayload n;
    n.acked_type = type;
    n.reason = reason;
    n.state = state_;
    n.free_entries = freeEntries();
    uint8_t p[kNakBytes];
    writeNak(n, p);
    if (type != 0 && answering_ >= 0) answered_[answering_].nak_reason = reason;
    sendFrame(kMsgNak, seq, p, kNakBytes);
}

void TransmitterController::sendStatus(uint8_t seq)
{
    uint8_t p[kStatusBytes];
    writeStatus(status(), p);
    sendFrame(kMsgStatusReport, seq, p, kStatusBytes);
}

void TransmitterController::clearQueue()
{
    head_ = 0;
    count_ = 0;
    flags_ = static_cast<uint8_t>(flags_ & ~kFlagEndQueued);
}

void TransmitterController::start(uint32_t now_ms)
{
    state_ = kStateRunning;
    slot_ = 0;
    next_slot_ms_ = now_ms; // slot 0 goes out at once
    last_host_ms_ = now_ms; // the silence timeout counts from the start
}

void TransmitterController::abort(uint8_t why_flags)
{
    all_off_pending_ = true;
    immediate_count_ = 0;
    clearQueue();
    if (state_ == kStateRunning) flags_ = static_cast<uint8_t>(flags_ | kFlagAborted | why_flags);
    state_ = kStateIdle;
}

void TransmitterController::handleFrame(const Frame& f, uint32_t now_ms)
{
    if (f.type == kMsgPing) forgetAnswered(); // idempotent, and how every session starts
    for (uint8_t i = 0; i < kRemembered; ++i) {
        const Answered& a = answered_[i];
        if (!a.used || a.seq != f.seq || a.type != f.type) continue;
        answering_ = -1;
        if (f.type == kMsgStatus) return sendStatus(f.seq);
        if (a.nak_reason) return sendNak(f.type, f.seq, a.nak_reason);
        return sendAck(f.type, f.seq);
    }
    answering_ = static_cast<int8_t>(answered_next_);
    answered_[answered_next_].seq = f.seq;
    answered_[answered_next_].type = f.type;
    answered_[answered_next_].nak_reason = 0;
    answered_[answered_next_].used = true;
    answered_next_ = static_cast<uint8_t>((answered_next_ + 1) % kRemembered);
    switch (f.type) {
    case kMsgPing:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        return sendAck(f.type, f.seq);
    case kMsgStatus:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        return sendStatus(f.seq);
    case kMsgSchedule: {
        uint8_t n = 0;
        if (!scheduleCount(f.length, &n)) return sendNak(f.type, f.seq, kNakBadPayload);
        if (flags_ & kFlagEndQueued) return sendNak(f.type, f.seq, kNakWrongState);
        if (n > freeEntries()) return sendNak(f.type, f.seq, kNakQueueFull);
        for (uint8_t i = 0; i < n; ++i) {
            const ScheduleEntry e = readScheduleEntry(f.payload, i);
            DecodedWord d;
            if (decodeWord(e.word, &d) != kDecodeOk) return sendNak(f.type, f.seq, kNakBadPayload);
        }
        for (uint8_t i = 0; i < n; ++i) {
            queue_[(head_ + count_) % kQueueCapacity] = readScheduleEntry(f.payload, i);
            ++count_;
        }
        if (f.payload[0] & kScheduleLastBatch) flags_ = static_cast<uint8_t>(flags_ | kFlagEndQueued);
        return sendAck(f.type, f.seq);
    }
    case kMsgCommands: {
        if (f.length == 0 || f.length % kRadioCommandBytes != 0 || f.length / kRadioCommandBytes > kMaxRadioCommands)
            return sendNak(f.type, f.seq, kNakBadPayload);
        if (immediate_count_ != 0) return sendNak(f.type, f.seq, kNakQueueFull);
        const uint8_t n = static_cast<uint8_t>(f.length / kRadioCommandBytes);
        for (uint8_t i = 0; i < n; ++i) {
            RadioCommand c;
            c.word = static_cast<int16_t>(getU16(f.payload + i * kRadioCommandBytes));
            c.duty = f.payload[i * kRadioCommandBytes + 2];
            DecodedWord d;
            if (decodeWord(c.word, &d) != kDecodeOk) return sendNak(f.type, f.seq, kNakBadPayload);
            immediate_[i] = c;
        }
        immediate_count_ = n;
        return sendAck(f.type, f.seq);
    }
    case kMsgArm:
        if (f.length != 1 || f.payload[0] < kMinSlotMs) return sendNak(f.type, f.seq, kNakBadPayload);
        if (state_ == kStateRunning) return sendNak(f.type, f.seq, kNakWrongState);
        slot_ms_ = f.payload[0];
        slot_ = 0; // the slot count of the coming run, not the last one's
        state_ = kStateArmed;
        flags_ = static_cast<uint8_t>(flags_ & kFlagEndQueued); // a new run: old outcome flags go
        return sendAck(f.type, f.seq);
    case kMsgTrigger:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        if (state_ != kStateArmed) return sendNak(f.type, f.seq, kNakWrongState);
        if (!radio_ok_) return sendNak(f.type, f.seq, kNakRadioFault);
        start(now_ms);
        return sendAck(f.type, f.seq);
    case kMsgAbort:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        abort(0);
        return sendAck(f.type, f.seq);
    case kMsgAllOff:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        all_off_pending_ = true;
        return sendAck(f.type, f.seq);
    case kMsgClear:
        if (f.length != 0) return sendNak(f.type, f.seq, kNakBadPayload);
        if (state_ == kStateRunning) return sendNak(f.type, f.seq, kNakWrongState);
        clearQueue();
        return sendAck(f.type, f.seq);
    default: return sendNak(f.type, f.seq, kNakUnknownType);
    }
}

void TransmitterController::pressTrigger(uint32_t now_ms)
{
    if (state_ == kStateArmed && radio_ok_) start(now_ms);
}

void TransmitterController::pressPowerDown()
{
    if (state_ == kStateRunning)
        abort(0);
    else
        all_off_pending_ = true;
}

void TransmitterController::emitSlot()
{
    RadioCommand commands[kMaxRadioCommands];
    uint8_t n = 0;
    if (all_off_pending_) {
        all_off_pending_ = false;
        encodeControl(kOpAllOff, 0, &commands[0].word);
        commands[0].duty = 0;
        n = 1;
    } else if (immediate_count_ > 0) {
        for (uint8_t i = 0; i < immediate_count_; ++i) commands[i] = immediate_[i];
        n = immediate_count_;
        immediate_count_ = 0;
    } else if (state_ == kStateRunning) {
        while (count_ > 0 && n < kMaxRadioCommands && queue_[head_].slot <= slot_) {
            if (queue_[head_].slot < slot_) ++late_entries_;
            commands[n].word = queue_[head_].word;
            commands[n].duty = queue_[head_].duty;
            ++n;
            head_ = static_cast<uint8_t>((head_ + 1) % kQueueCapacity);
            --count_;
        }
    }
    if (n == 0) {
        encodeControl(kOpKeepAlive, 0, &commands[0].word);
        commands[0].duty = 0;
        n = 1;
    }
    uint8_t payload[kRadioPayloadBytes];
    writeRadioPayload(commands, n, payload);
    radio_ok_ = radio_.send(payload);
    if (radio_ok_) {
        ++radio_packets_;
    } else {
        ++radio_failures_;
        // What this slot carried never went out: the run cannot go on as scheduled.
        if (state_ == kStateRunning) abort(kFlagRadioFault);
    }

    if (state_ == kStateRunning) {
        ++slot_;
        if (count_ == 0) {
            if (flags_ & kFlagEndQueued) {
                state_ = kStateIdle;
                flags_ = static_cast<uint8_t>((flags_ & ~kFlagEndQueued) | kFlagFinished);
            } else {
                flags_ = static_cast<uint8_t>(flags_ | kFlagUnderrun);
            }
        }
    }
}

void TransmitterController::tick(uint32_t now_ms)
{
    noteTime(now_ms);
    if (state_ == kStateRunning && static_cast<uint32_t>(now_ms - last_host_ms_) >= kHostSilenceMs)
        abort(kFlagHostLost);
    if (!reached(now_ms, next_slot_ms_)) return;
    emitSlot();
    next_slot_ms_ += slot_ms_;
    // After a stall (a long radio send, a busy host link) resume the pace instead of bursting.
    if (reached(now_ms, next_slot_ms_)) next_slot_ms_ = now_ms + slot_ms_;
}

} // namespace transmitter
} // namespace evmc
