#include "evmc/protocol/messages.h"

namespace evmc {
namespace protocol {

uint8_t writeAck(const AckPayload& a, uint8_t* out)
{
    out[0] = a.acked_type;
    out[1] = a.state;
    out[2] = a.free_entries;
    out[3] = a.flags;
    putU16(out + 4, a.slot);
    return kAckBytes;
}

bool readAck(const uint8_t* p, uint8_t len, AckPayload* out)
{
    if (len != kAckBytes) return false;
    out->acked_type = p[0];
    out->state = p[1];
    out->free_entries = p[2];
    out->flags = p[3];
    out->slot = getU16(p + 4);
    return true;
}

uint8_t writeNak(const NakPayload& n, uint8_t* out)
{
    out[0] = n.acked_type;
    out[1] = n.reason;
    out[2] = n.state;
    out[3] = n.free_entries;
    return kNakBytes;
}

bool readNak(const uint8_t* p, uint8_t len, NakPayload* out)
{
    if (len != kNakBytes) return false;
    out->acked_type = p[0];
    out->reason = p[1];
    out->state = p[2];
    out->free_entries = p[3];
    return true;
}

uint8_t writeStatus(const StatusReport& s, uint8_t* out)
{
    out[0] = s.state;
    out[1] = s.flags;
    out[2] = s.free_entries;
    out[3] = s.capacity;
    out[4] = s.slot_ms;
    putU16(out + 5, s.slot);
    putU16(out + 7, s.radio_packets);
    putU16(out + 9, s.frames_ok);
    putU16(out + 11, s.frames_bad);
    putU16(out + 13, s.late_entries);
    putU16(out + 15, s.radio_failures);
    return kStatusBytes;
}

bool readStatus(const uint8_t* p, uint8_t len, StatusReport* out)
{
    if (len != kStatusBytes) return false;
    out->state = p[0];
    out->flags = p[1];
    out->free_entries = p[2];
    out->capacity = p[3];
    out->slot_ms = p[4];
    out->slot = getU16(p + 5);
    out->radio_packets = getU16(p + 7);
    out->frames_ok = getU16(p + 9);
    out->frames_bad = getU16(p + 11);
    out->late_entries = getU16(p + 13);
    out->radio_failures = getU16(p + 15);
    return true;
}

uint8_t writeSchedule(uint8_t flags, const ScheduleEntry* entries, uint8_t count, uint8_t* out)
{
    if (count > kMaxScheduleEntries) count = kMaxScheduleEntries;
    out[0] = flags;
    for (uint8_t i = 0; i < count; ++i) {
        uint8_t* p = out + 1 + i * kScheduleEntryBytes;
        putU16(p, entries[i].slot);
        putU16(p + 2, static_cast<uint16_t>(entries[i].word));
        p[4] = entries[i].duty;
    }
    return static_cast<uint8_t>(1 + count * kScheduleEntryBytes);
}

bool scheduleCount(uint8_t len, uint8_t* count)
{
    if (len < 1 || (len - 1) % kScheduleEntryBytes != 0) return false;
    const uint8_t n = static_cast<uint8_t>((len - 1) / kScheduleEntryBytes);
    if (n > kMaxScheduleEntries) return false;
    *count = n;
    return true;
}

ScheduleEntry readScheduleEntry(const uint8_t* payload, uint8_t index)
{
    const uint8_t* p = payload + 1 + index * kScheduleEntryBytes;
    ScheduleEntry e;
    e.slot = getU16(p);
    e.word = static_cast<int16_t>(getU16(p + 2));
    e.duty = p[4];
    return e;
}

void writeRadioPayload(const RadioCommand* commands, uint8_t count, uint8_t* out)
{
    for (uint8_t i = 0; i < kRadioPayloadBytes; ++i) out[i] = 0;
    if (count > kMaxRadioCommands) count = kMaxRadioCommands;
    out[0] = count;
    for (uint8_t i = 0; i < count; ++i) {
        uint8_t* p = out + 1 + i * kRadioCommandBytes;
        putU16(p, static_cast<uint16_t>(commands[i].word));
        p[2] = commands[i].duty;
    }
}

uint8_t readRadioPayload(const uint8_t* p, uint8_t len, RadioCommand* out)
{
    if (len != kRadioPayloadBytes) return 0;
    const uint8_t n = p[0];
    if (n < 1 || n > kMaxRadioCommands) return 0;
    // Padding must be zero: a cheap extra check against a corrupted or foreign packet that the
    // radio's own CRC let through.
    for (uint8_t i = static_cast<uint8_t>(1 + n * kRadioCommandBytes); i < kRadioPayloadBytes; ++i)
        if (p[i] != 0) return 0;
    for (uint8_t i = 0; i < n; ++i) {
        const uint8_t* q = p + 1 + i * kRadioCommandBytes;
        out[i].word = static_cast<int16_t>(getU16(q));
        out[i].duty = q[2];
    }
    return n;
}

} // namespace protocol
} // namespace evmc
