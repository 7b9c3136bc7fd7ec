// Frames of the host <-> transmitter serial link. C++11, no standard library (avr-gcc builds it).
//
//   on the wire:  0x00 | COBS( type | seq | payload (0..64 bytes) | CRC-16 lo | CRC-16 hi ) | 0x00
//
// The CRC (crc16.h) covers type, seq and payload. The leading 0x00 flushes whatever noise a
// receiver had buffered (a Nano prints nothing, but its bootloader may see bytes after a reset); a
// receiver ignores empty frames. docs/protocol.md has the message types and examples.
#ifndef EVMC_FIRMWARE_COMMON_FRAME_H
#define EVMC_FIRMWARE_COMMON_FRAME_H

#include "evmc/protocol/cobs.h"

#include <stddef.h>
#include <stdint.h>

namespace evmc {
namespace protocol {

const uint8_t kMaxPayload = 64;
const size_t kMaxFrameBody = 2 + kMaxPayload + 2; // type, seq, payload, CRC
const size_t kMaxEncodedBody = kMaxFrameBody + kMaxFrameBody / 254 + 1;
const size_t kMaxWireFrame = kMaxEncodedBody + 2; // with both delimiters

struct Frame {
    uint8_t type;
    uint8_t seq;
    uint8_t length; // payload bytes
    uint8_t payload[kMaxPayload];
};

// Writes the whole wire frame (both delimiters) into `out`; returns its length, or 0 when the
// payload is longer than kMaxPayload or `out_cap` is too small.
size_t encodeFrame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length, uint8_t* out, size_t out_cap);

enum FrameError {
    kFrameErrorNone = 0,
    kFrameErrorTooLong = 1,  // more bytes than the longest frame before a delimiter
    kFrameErrorCobs = 2,     // the stuffing is inconsistent
    kFrameErrorTooShort = 3, // fewer than type, seq and CRC
    kFrameErrorCrc = 4       // the check value does not match
};

// Reassembles frames from a byte stream, one byte at a time, in constant memory. After any error
// it resynchronises at the next 0x00.
class FrameDecoder {
public:
    enum Result { kNeedMore = 0, kFrameReady = 1, kFrameRejected = 2 };

    FrameDecoder();
    Result push(uint8_t byte);
    // Valid after push() returned kFrameReady, until the next push().
    const Frame& frame() const { return frame_; }
    // Why the last kFrameRejected happened.
    FrameError lastError() const { return error_; }
    void reset();

private:
    Result finish();

    uint8_t buffer_[kMaxEncodedBody];
    size_t fill_;
    bool overflow_;
    FrameError error_;
    Frame frame_;
};

} // namespace protocol
} // namespace evmc

#endif
