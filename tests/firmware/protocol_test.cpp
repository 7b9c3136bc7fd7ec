// Round trips of the wire protocol: CRC, COBS, frames, message payloads.
#include "evmc/protocol/cobs.h"
#include "evmc/protocol/command.h"
#include "evmc/protocol/crc16.h"
#include "evmc/protocol/frame.h"
#include "evmc/protocol/messages.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace evmc::protocol;

namespace {

std::vector<Frame> decodeAll(FrameDecoder& d, const std::vector<uint8_t>& bytes, int* rejected = nullptr)
{
    std::vector<Frame> out;
    for (uint8_t b : bytes) {
        const auto r = d.push(b);
        if (r == FrameDecoder::kFrameReady) out.push_back(d.frame());
        if (r == FrameDecoder::kFrameRejected && rejected) ++*rejected;
    }
    return out;
}

std::vector<uint8_t> wire(uint8_t type, uint8_t seq, const std::vector<uint8_t>& payload)
{
    std::vector<uint8_t> w(kMaxWireFrame);
    const size_t n = encodeFrame(type, seq, payload.data(), static_cast<uint8_t>(payload.size()), w.data(), w.size());
    w.resize(n);
    return w;
}

} // namespace

TEST(Crc16, MatchesTheCcittFalseCheckValue)
{
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(crc16(text, sizeof text), 0x29B1);
    // Incremental use gives the same value.
    EXPECT_EQ(crc16Update(crc16(text, 4), text + 4, 5), 0x29B1);
}

TEST(Cobs, RoundTripsBlocksWithZerosAndLongRuns)
{
    std::mt19937 rng(7);
    for (size_t len : {0u, 1u, 2u, 253u, 254u, 255u, 256u, 600u}) {
        for (int variant = 0; variant < 4; ++variant) {
            std::vector<uint8_t> in(len);
            for (auto& b : in)
                b = variant == 0 ? 0 : variant == 1 ? 0x55 : static_cast<uint8_t>(rng() % (variant == 2 ? 4 : 256));
            std::vector<uint8_t> enc(cobsMaxEncodedSize(len));
            const size_t n = cobsEncode(in.data(), len, enc.data(), enc.size());
            ASSERT_GT(n, 0u);
            for (size_t i = 0; i < n; ++i) ASSERT_NE(enc[i], 0) << "len " << len;
            std::vector<uint8_t> dec(len + 1);
            const long m = cobsDecode(enc.data(), n, dec.data(), dec.size());
            ASSERT_EQ(m, static_cast<long>(len)) << "len " << len << " variant " << variant;
            dec.resize(len);
            EXPECT_EQ(dec, in);
        }
    }
}

TEST(Cobs, KnownEncodings)
{
    const uint8_t in[] = {0x11, 0x22, 0x00, 0x33};
    uint8_t out[8];
    ASSERT_EQ(cobsEncode(in, 4, out, sizeof out), 5u);
    EXPECT_EQ(std::vector<uint8_t>(out, out + 5), (std::vector<uint8_t>{0x03, 0x11, 0x22, 0x02, 0x33}));
    const uint8_t zero[] = {0x00};
    ASSERT_EQ(cobsEncode(zero, 1, out, sizeof out), 2u);
    EXPECT_EQ(out[0], 0x01);
    EXPECT_EQ(out[1], 0x01);
}

TEST(Cobs, RejectsTruncatedAndZeroBearingInput)
{
    uint8_t out[16];
    const uint8_t runs_past[] = {0x05, 0x11, 0x22};
    EXPECT_EQ(cobsDecode(runs_past, sizeof runs_past, out, sizeof out), -1);
    const uint8_t has_zero[] = {0x03, 0x11, 0x00};
    EXPECT_EQ(cobsDecode(has_zero, sizeof has_zero, out, sizeof out), -1);
    const uint8_t fine[] = {0x03, 0x11, 0x22};
    EXPECT_EQ(cobsDecode(fine, sizeof fine, out, 1), -1); // does not fit
}

TEST(Frame, RoundTripsEveryTypeSeqAndPayloadLength)
{
    FrameDecoder d;
    std::mt19937 rng(11);
    for (int len = 0; len <= kMaxPayload; ++len) {
        std::vector<uint8_t> payload(len);
        for (auto& b : payload) b = static_cast<uint8_t>(rng() % 3 == 0 ? 0 : rng());
        const uint8_t type = static_cast<uint8_t>(rng()), seq = static_cast<uint8_t>(len * 7);
        const auto frames = decodeAll(d, wire(type, seq, payload));
        ASSERT_EQ(frames.size(), 1u);
        EXPECT_EQ(frames[0].type, type);
        EXPECT_EQ(frames[0].seq, seq);
        ASSERT_EQ(frames[0].length, len);
        EXPECT_EQ(std::vector<uint8_t>(frames[0].payload, frames[0].payload + len), payload);
    }
}

TEST(Frame, RefusesOversizedPayloadsAndSmallBuffers)
{
    uint8_t payload[kMaxPayload + 1] = {};
    uint8_t out[kMaxWireFrame + 8];
    EXPECT_EQ(encodeFrame(1, 1, payload, kMaxPayload + 1, out, sizeof out), 0u);
    EXPECT_EQ(encodeFrame(1, 1, payload, 10, out, 12), 0u);
}

TEST(Frame, ResynchronisesAfterGarbageAndReportsWhy)
{
    FrameDecoder d;
    int rejected = 0;
    EXPECT_TRUE(decodeAll(d, {0x05, 0x01, 0x02, 0x00}, &rejected).empty()); // a code byte running past the end
    EXPECT_EQ(rejected, 1);
    EXPECT_EQ(d.lastError(), kFrameErrorCobs);
    std::vector<uint8_t> bytes = {0x05, 0x01, 0x02}; // a broken frame without its tail
    const auto good = wire(kMsgPing, 42, {});
    bytes.insert(bytes.end(), good.begin(), good.end());
    rejected = 0;
    const auto frames = decodeAll(d, bytes, &rejected);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].seq, 42);
    EXPECT_EQ(rejected, 1);

    // A flipped payload bit: CRC error, then the next frame is fine.
    auto bad = wire(kMsgArm, 3, {20});
    bad[3] ^= 0x04;
    rejected = 0;
    std::vector<uint8_t> two = bad;
    two.insert(two.end(), good.begin(), good.end());
    EXPECT_EQ(decodeAll(d, two, &rejected).size(), 1u);
    EXPECT_EQ(rejected, 1);

    // Longer than any frame: rejected as too long, not overflowing.
    std::vector<uint8_t> longer(500, 0x42);
    longer.push_back(0);
    rejected = 0;
    EXPECT_TRUE(decodeAll(d, longer, &rejected).empty());
    EXPECT_EQ(rejected, 1);
    EXPECT_EQ(d.lastError(), kFrameErrorTooLong);
}

TEST(Messages, AckNakStatusRoundTrip)
{
    AckPayload a{kMsgSchedule, kStateRunning, 17, kFlagEndQueued, 0xBEEF};
    uint8_t buf[kMaxPayload];
    ASSERT_EQ(writeAck(a, buf), kAckBytes);
    AckPayload a2{};
    ASSERT_TRUE(readAck(buf, kAckBytes, &a2));
    EXPECT_EQ(a2.acked_type, a.acked_type);
    EXPECT_EQ(a2.free_entries, 17);
    EXPECT_EQ(a2.slot, 0xBEEF);
    EXPECT_FALSE(readAck(buf, kAckBytes - 1, &a2));

    NakPayload n{kMsgTrigger, kNakWrongState, kStateIdle, 48};
    ASSERT_EQ(writeNak(n, buf), kNakBytes);
    NakPayload n2{};
    ASSERT_TRUE(readNak(buf, kNakBytes, &n2));
    EXPECT_EQ(n2.reason, kNakWrongState);

    StatusReport s{kStateArmed, kFlagFinished, 3, 48, 20, 1234, 65535, 7, 8, 9, 10};
    ASSERT_EQ(writeStatus(s, buf), kStatusBytes);
    StatusReport s2{};
    ASSERT_TRUE(readStatus(buf, kStatusBytes, &s2));
    EXPECT_EQ(s2.slot, 1234);
    EXPECT_EQ(s2.radio_packets, 65535);
    EXPECT_EQ(s2.late_entries, 9);
    EXPECT_EQ(s2.radio_failures, 10);
}

TEST(Messages, ScheduleBatchRoundTripsAndChecksLength)
{
    ScheduleEntry e[kMaxScheduleEntries];
    for (uint8_t i = 0; i < kMaxScheduleEntries; ++i) {
        int16_t w = 0;
        ASSERT_TRUE(
            encodeMagnetCommand(static_cast<uint16_t>(i + 1), static_cast<uint8_t>(i % 12 + 1), i % 2 ? 1 : -1, &w));
        e[i] = ScheduleEntry{static_cast<uint16_t>(i * 300), w, static_cast<uint8_t>(i * 20)};
    }
    uint8_t buf[kMaxPayload];
    const uint8_t len = writeSchedule(kScheduleLastBatch, e, kMaxScheduleEntries, buf);
    EXPECT_EQ(len, 61);
    uint8_t count = 0;
    ASSERT_TRUE(scheduleCount(len, &count));
    ASSERT_EQ(count, kMaxScheduleEntries);
    for (uint8_t i = 0; i < count; ++i) {
        const ScheduleEntry r = readScheduleEntry(buf, i);
        EXPECT_EQ(r.slot, e[i].slot);
        EXPECT_EQ(r.word, e[i].word);
        EXPECT_EQ(r.duty, e[i].duty);
    }
    EXPECT_FALSE(scheduleCount(0, &count));
    EXPECT_FALSE(scheduleCount(7, &count));
    EXPECT_TRUE(scheduleCount(1, &count));
    EXPECT_EQ(count, 0);
}

TEST(Messages, RadioPayloadRoundTripsAndRejectsNoise)
{
    RadioCommand c[3] = {
        {static_cast<int16_t>(0x00AF), 255}, {static_cast<int16_t>(0x8000), 0}, {static_cast<int16_t>(0x1234), 9}};
    uint8_t p[kRadioPayloadBytes];
    writeRadioPayload(c, 3, p);
    RadioCommand r[kMaxRadioCommands];
    ASSERT_EQ(readRadioPayload(p, kRadioPayloadBytes, r), 3);
    EXPECT_EQ(r[0].word, c[0].word);
    EXPECT_EQ(r[1].word, c[1].word);
    EXPECT_EQ(r[2].duty, 9);
    EXPECT_EQ(readRadioPayload(p, kRadioPayloadBytes - 1, r), 0); // wrong width
    p[20] = 1;                                                    // padding not zero
    EXPECT_EQ(readRadioPayload(p, kRadioPayloadBytes, r), 0);
    p[20] = 0;
    p[0] = 9; // count too large
    EXPECT_EQ(readRadioPayload(p, kRadioPayloadBytes, r), 0);
    p[0] = 0;
    EXPECT_EQ(readRadioPayload(p, kRadioPayloadBytes, r), 0);
}
