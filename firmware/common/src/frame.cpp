#include "evmc/protocol/frame.h"

#include "evmc/protocol/crc16.h"

namespace evmc {
namespace protocol {

size_t encodeFrame(uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t length, uint8_t* out, size_t out_cap)
{
    if (length > kMaxPayload) return 0;
    uint8_t body[kMaxFrameBody];
    body[0] = type;
    body[1] = seq;
    for (uint8_t i = 0; i < length; ++i) body[2 + i] = payload[i];
    const uint16_t crc = crc16(body, 2u + length);
    body[2 + length] = static_cast<uint8_t>(crc & 0xFFu);
    body[3 + length] = static_cast<uint8_t>(crc >> 8);
    const size_t body_len = 4u + length;
    if (out_cap < cobsMaxEncodedSize(body_len) + 2) return 0;
    out[0] = 0;
    const size_t n = cobsEncode(body, body_len, out + 1, out_cap - 2);
    if (n == 0) return 0;
    out[1 + n] = 0;
    return n + 2;
}

FrameDecoder::FrameDecoder() { reset(); }

void FrameDecoder::reset()
{
    fill_ = 0;
    overflow_ = false;
    error_ = kFrameErrorNone;
    frame_.type = 0;
    frame_.seq = 0;
    frame_.length = 0;
}

FrameDecoder::Result FrameDecoder::push(uint8_t byte)
{
    if (byte != 0) {
        if (fill_ < sizeof(buffer_))
            buffer_[fill_++] = byte;
        else
            overflow_ = true;
        return kNeedMore;
    }
    return finish();
}

FrameDecoder::Result FrameDecoder::finish()
{
    const size_t n = fill_;
    const bool overflow = overflow_;
    fill_ = 0;
    overflow_ = false;
    if (overflow) {
        error_ = kFrameErrorTooLong;
        return kFrameRejected;
    }
    if (n == 0) return kNeedMore; // back-to-back delimiters
    uint8_t body[kMaxFrameBody];
    const long len = cobsDecode(buffer_, n, body, sizeof(body));
    if (len < 0) {
        error_ = kFrameErrorCobs;
        return kFrameRejected;
    }
    if (len < 4) {
        error_ = kFrameErrorTooShort;
        return kFrameRejected;
    }
    const size_t payload_len = static_cast<size_t>(len) - 4u;
    const uint16_t want = static_cast<uint16_t>(body[len - 2] | (static_cast<uint16_t>(body[len - 1]) << 8));
    if (crc16(body, static_cast<size_t>(len) - 2u) != want) {
        error_ = kFrameErrorCrc;
        return kFrameRejected;
    }
    frame_.type = body[0];
    frame_.seq = body[1];
    frame_.length = static_cast<uint8_t>(payload_len);
    for (size_t i = 0; i < payload_len; ++i) frame_.payload[i] = body[2 + i];
    error_ = kFrameErrorNone;
    return kFrameReady;
}

} // namespace protocol
} // namespace evmc
