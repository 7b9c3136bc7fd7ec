// The transmitter's logic: frames from the host in, acks/naks/status back, one radio payload per
// message slot out. C++11, no standard library; the AVR image and the emulator run exactly this.
//
// States: idle --ARM--> armed --TRIGGER or the button--> running --end of schedule--> idle.
// Every message slot (slot_ms, 20 ms by default) sends exactly one radio payload, chosen in this
// order: a pending all-off (ABORT, ALL_OFF, the power-down button), then immediate commands
// (COMMANDS), then, while running, the queued entries due by this slot (at most 8), else a
// keep-alive that feeds the cubes' watchdogs. A running schedule aborts by itself when the host
// has been silent for kHostSilenceMs, when the radio does not confirm a send (the entries of that
// slot are lost, so the maneuver cannot go on), and when the transmitter itself was stalled (not
// called) for kHostSilenceMs: it could not have heard the host, and the cubes' watchdogs have
// switched them off meanwhile, so resuming would start magnets mid-maneuver. The frames that
// arrive in the first kStaleWindowMs after such a stall were buffered while it stalled, possibly
// from a host that has given up since: they are ignored, except ABORT and ALL_OFF (which only
// ever switch off).
#ifndef EVMC_FIRMWARE_TRANSMITTER_TRANSMITTER_CONTROLLER_H
#define EVMC_FIRMWARE_TRANSMITTER_TRANSMITTER_CONTROLLER_H

#include "evmc/protocol/frame.h"
#include "evmc/protocol/messages.h"

#include <stdint.h>

namespace evmc {
namespace transmitter {

class RadioSink {
public:
    // One payload of protocol::kRadioPayloadBytes to every cube; false when the radio failed.
    virtual bool send(const uint8_t* payload) = 0;

protected:
    ~RadioSink() {}
};

class HostSink {
public:
    virtual void write(const uint8_t* data, uint8_t length) = 0;

protected:
    ~HostSink() {}
};

const uint8_t kQueueCapacity = 48; // 240 bytes of the ATmega328P's 2 KB
const uint16_t kHostSilenceMs = 1000;
const uint16_t kStallMs = kHostSilenceMs;
const uint8_t kStaleWindowMs = 50;

class TransmitterController {
public:
    TransmitterController(RadioSink& radio, HostSink& host);

    void begin(uint32_t now_ms);
    void onHostByte(uint8_t byte, uint32_t now_ms);
    void pressTrigger(uint32_t now_ms); // the trigger button: as TRIGGER, when armed
    void pressPowerDown();              // the second button: abort if running, then all off
    void tick(uint32_t now_ms);         // call at least once per millisecond

    uint8_t state() const { return state_; }
    uint8_t queued() const { return count_; }
    uint16_t slot() const { return slot_; }
    uint8_t slotMs() const { return slot_ms_; }
    // When tick() next has work: the next slot boundary (the host-silence check is coarser).
    uint32_t nextSlotMs() const { return next_slot_ms_; }
    protocol::StatusReport status() const;

private:
    void handleFrame(const protocol::Frame& f, uint32_t now_ms);
    void sendAck(uint8_t type, uint8_t seq);
    void sendNak(uint8_t type, uint8_t seq, uint8_t reason);
    void sendStatus(uint8_t seq);
    void sendFrame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length);
    void forgetAnswered();
    void start(uint32_t now_ms);
    void abort(uint8_t why_flags);  // kFlagHostLost, kFlagRadioFault, kFlagStalled or 0
    void noteTime(uint32_t now_ms); // detects a stall of this controller
    void emitSlot();
    void clearQueue();
    uint8_t freeEntries() const { return static_cast<uint8_t>(kQueueCapacity - count_); }

    RadioSink& radio_;
    HostSink& host_;
    protocol::FrameDecoder decoder_;

    uint8_t state_;
    uint8_t flags_;
    uint8_t slot_ms_;
    uint16_t slot_; // the slot the next emitSlot() serves while running
    uint32_t next_slot_ms_;
    uint32_t last_host_ms_;
    uint32_t last_seen_ms_;   // the last call of tick() or onHostByte()
    uint32_t stale_until_ms_; // after a stall: frames before this are stale
    bool stale_;
    bool radio_ok_; // the last send was confirmed

    protocol::ScheduleEntry queue_[kQueueCapacity];
    uint8_t head_;
    uint8_t count_;

    bool all_off_pending_;
    protocol::RadioCommand immediate_[protocol::kMaxRadioCommands];
    uint8_t immediate_count_;

    // The last frames answered: a retransmission (same seq and type as one of them) gets the same
    // verdict again (ACK, or NAK with the same reason; with the present state) without being
    // applied twice. Four cover an urgent frame sent past a normal one in flight. A PING, which
    // every session starts with, forgets them, so a new host session numbering from 1 again is
    // never taken for retransmissions of the last one.
    struct Answered {
        uint8_t seq;
        uint8_t type;
        uint8_t nak_reason; // 0: acknowledged
        bool used;
    };
    static const uint8_t kRemembered = 4;
    Answered answered_[kRemembered];
    uint8_t answered_next_;
    int8_t answering_; // the entry of the frame being handled, -1 none

    uint16_t radio_packets_;
    uint16_t frames_ok_;
    uint16_t frames_bad_;
    uint16_t late_entries_;
    uint16_t radio_failures_;
};

} // namespace transmitter
} // namespace evmc

#endif
