// The messages of the host <-> transmitter link and the radio payload to the cubes, as plain structs
// with explicit little-endian (de)serialisation. C++11, no standard library. Layouts, examples and
// timing: docs/protocol.md.
#ifndef EVMC_FIRMWARE_COMMON_MESSAGES_H
#define EVMC_FIRMWARE_COMMON_MESSAGES_H

#include "evmc/protocol/frame.h"

#include <stdint.h>

namespace evmc {
namespace protocol {

// Host -> transmitter. Every one is answered with kMsgAck or kMsgNak carrying the same seq, except
// kMsgStatus, answered by kMsgStatusReport.
enum HostMessage {
    kMsgPing = 0x01,     // no payload
    kMsgStatus = 0x02,   // no payload
    kMsgSchedule = 0x03, // flags, then ScheduleEntry x 0..12: append to the timed queue
    kMsgCommands = 0x04, // RadioCommand x 1..8: send in the next message slot, whatever the state
    kMsgArm = 0x05,      // slot length in ms (1 byte)
    kMsgTrigger = 0x06,  // no payload: slot 0 starts now (only when armed)
    kMsgAbort = 0x07,    // no payload: all-off ahead of the queue, queue emptied, back to idle
    kMsgAllOff = 0x08,   // no payload: all-off ahead of the queue; the state is kept
    kMsgClear = 0x09     // no payload: empty the queue (not while running)
};

// Transmitter -> host.
enum DeviceMessage {
    kMsgAck = 0x80,         // AckPayload
    kMsgNak = 0x81,         // NakPayload
    kMsgStatusReport = 0x82 // StatusReport
};

enum TransmitterState { kStateIdle = 0, kStateArmed = 1, kStateRunning = 2 };

enum NakReason {
    kNakBadFrame = 1, // CRC or stuffing wrong (seq is then 0: the frame's own seq is unknown)
    kNakUnknownType = 2,
    kNakBadPayload = 3, // wrong length or out-of-range field
    kNakWrongState = 4, // e.g. trigger when not armed, clear while running
    kNakQueueFull = 5,  // a schedule batch larger than the free space: nothing of it was queued
    kNakRadioFault = 6  // TRIGGER while the radio does not confirm its sends
};

// Status flags (StatusReport::flags, AckPayload::flags).
const uint8_t kFlagEndQueued = 0x01;  // the batch marked last has been queued
const uint8_t kFlagFinished = 0x02;   // the last run reached its end
const uint8_t kFlagAborted = 0x04;    // the last run was aborted (by the host or by kFlagHostLost)
const uint8_t kFlagHostLost = 0x08;   // the host went silent while running: aborted by itself
const uint8_t kFlagUnderrun = 0x10;   // the queue ran dry before the end of the schedule
const uint8_t kFlagRadioFault = 0x20; // the radio did not confirm a send while running: aborted
const uint8_t kFlagStalled = 0x40;    // the transmitter itself stalled for the host-silence time: aborted

const uint8_t kScheduleLastBatch = 0x01; // schedule flags: no more entries follow

const uint8_t kMinSlotMs = 5;
const uint8_t kDefaultSlotMs = 20; // the paper: 20 ms per radio message

// One timed command: sent in message slot `slot` (slot_ms each, counted from the trigger).
struct ScheduleEntry {
    uint16_t slot;
    int16_t word; // command.h
    uint8_t duty; // PWM 0..255
};
const uint8_t kScheduleEntryBytes = 5;
const uint8_t kMaxScheduleEntries = (kMaxPayload - 1) / kScheduleEntryBytes; // 12

struct RadioCommand {
    int16_t word;
    uint8_t duty;
};
const uint8_t kRadioCommandBytes = 3;
const uint8_t kMaxRadioCommands = 8;
// Radio payload: count (1..8), then count x (word lo, word hi, duty), zero-padded to a fixed width
// because the nRF24L01 runs with a static payload width (no auto-acknowledge, many receivers).
const uint8_t kRadioPayloadBytes = 1 + kMaxRadioCommands * kRadioCommandBytes; // 25

struct AckPayload {
    uint8_t acked_type;
    uint8_t state;
    uint8_t free_entries;
    uint8_t flags;
    uint16_t slot; // the current message slot while running
};
const uint8_t kAckBytes = 6;

struct NakPayload {
    uint8_t acked_type; // 0 when the frame was unreadable
    uint8_t reason;
    uint8_t state;
    uint8_t free_entries;
};
const uint8_t kNakBytes = 4;

struct StatusReport {
    uint8_t state;
    uint8_t flags;
    uint8_t free_entries;
    uint8_t capacity;
    uint8_t slot_ms;
    uint16_t slot;
    uint16_t radio_packets; // sent since power-up (wraps)
    uint16_t frames_ok;
    uint16_t frames_bad;     // CRC, stuffing, length
    uint16_t late_entries;   // sent after their slot (queue underrun or overflowing slot)
    uint16_t radio_failures; // sends the radio did not confirm (TX_DS)
};
const uint8_t kStatusBytes = 17;

// Little-endian helpers.
inline void putU16(uint8_t* p, uint16_t v)
{
    p[0] = static_cast<uint8_t>(v & 0xFFu);
    p[1] = static_cast<uint8_t>(v >> 8);
}
inline uint16_t getU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (static_cast<uint16_t>(p[1]) << 8)); }

// Each write function returns the number of bytes written (the caller provides the room: the
// *Bytes constants, or kMaxPayload). Each read function returns false on a wrong length.
uint8_t writeAck(const AckPayload& a, uint8_t* out);
bool readAck(const uint8_t* p, uint8_t len, AckPayload* out);
uint8_t writeNak(const NakPayload& n, uint8_t* out);
bool readNak(const uint8_t* p, uint8_t len, NakPayload* out);
uint8_t writeStatus(const StatusReport& s, uint8_t* out);
bool readStatus(const uint8_t* p, uint8_t len, StatusReport* out);

// Schedule batch: flags then entries; `count` <= kMaxScheduleEntries.
uint8_t writeSchedule(uint8_t flags, const ScheduleEntry* entries, uint8_t count, uint8_t* out);
// Validates the length; entries are read one by one with readScheduleEntry.
bool scheduleCount(uint8_t len, uint8_t* count);
ScheduleEntry readScheduleEntry(const uint8_t* payload, uint8_t index);

// Radio payload (kRadioPayloadBytes, zero padded); `count` 1..kMaxRadioCommands.
void writeRadioPayload(const RadioCommand* commands, uint8_t count, uint8_t* out);
// Returns the number of commands (0 when the payload is malformed) and fills `out`.
uint8_t readRadioPayload(const uint8_t* p, uint8_t len, RadioCommand* out);

} // namespace protocol
} // namespace evmc

#endif
