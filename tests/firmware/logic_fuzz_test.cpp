// Random but well-framed input to the transmitter and random radio payloads to the cube: no
// crash, one answer per frame, the queue within its capacity, and nothing undecodable ever goes
// out on the radio or reaches a magnet.
#include "evmc/protocol/command.h"
#include "evmc/protocol/frame.h"
#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using namespace evmc;
using namespace evmc::protocol;

namespace {

struct CheckingRadio : transmitter::RadioSink {
    bool send(const uint8_t* p) override
    {
        RadioCommand c[kMaxRadioCommands];
        const uint8_t n = readRadioPayload(p, kRadioPayloadBytes, c);
        if (n == 0) ++bad;
        for (uint8_t i = 0; i < n; ++i) {
            DecodedWord d;
            if (decodeWord(c[i].word, &d) != kDecodeOk) ++bad;
        }
        ++packets;
        return true;
    }
    long packets = 0, bad = 0;
};

struct CountingHost : transmitter::HostSink {
    void write(const uint8_t* d, uint8_t n) override
    {
        for (uint8_t i = 0; i < n; ++i) {
            const auto r = decoder.push(d[i]);
            if (r == FrameDecoder::kFrameReady) ++answers;
            if (r == FrameDecoder::kFrameRejected) ++garbled;
        }
    }
    FrameDecoder decoder;
    long answers = 0, garbled = 0;
};

// Words that are mostly valid magnet commands, sometimes anything at all.
int16_t randomWord(std::mt19937& rng)
{
    if (rng() % 4 == 0) return static_cast<int16_t>(rng());
    int16_t w = 0;
    encodeMagnetCommand(static_cast<uint16_t>(1 + rng() % 16), static_cast<uint8_t>(1 + rng() % 12),
                        static_cast<int8_t>(static_cast<int>(rng() % 3) - 1), &w);
    return w;
}

} // namespace

TEST(TransmitterFuzz, RandomFramesGetOneAnswerEachAndNeverBadRadio)
{
    std::mt19937 rng(2024);
    CheckingRadio radio;
    CountingHost host;
    transmitter::TransmitterController tx(radio, host);
    uint32_t now = 0;
    tx.begin(now);
    long frames = 0;
    for (int i = 0; i < 200000; ++i) {
        uint8_t payload[kMaxPayload];
        uint8_t type = static_cast<uint8_t>(1 + rng() % 10);
        if (rng() % 20 == 0) type = static_cast<uint8_t>(rng());
        uint8_t len = 0;
        if (type == kMsgSchedule && rng() % 2) {
            ScheduleEntry e[kMaxScheduleEntries];
            const uint8_t n = static_cast<uint8_t>(rng() % (kMaxScheduleEntries + 1));
            for (uint8_t k = 0; k < n; ++k)
                e[k] = ScheduleEntry{static_cast<uint16_t>(rng() % 400), randomWord(rng), static_cast<uint8_t>(rng())};
            len = writeSchedule(static_cast<uint8_t>(rng() % 2), e, n, payload);
        } else if (type == kMsgArm && rng() % 2) {
            payload[0] = static_cast<uint8_t>(rng());
            len = 1;
        } else if (rng() % 3 == 0) {
            len = static_cast<uint8_t>(rng() % (kMaxPayload + 1));
            for (uint8_t k = 0; k < len; ++k) payload[k] = static_cast<uint8_t>(rng());
        }
        uint8_t w[kMaxWireFrame];
        const size_t n = encodeFrame(type, static_cast<uint8_t>(rng()), payload, len, w, sizeof w);
        const long before = host.answers;
        for (size_t k = 0; k < n; ++k) tx.onHostByte(w[k], now);
        ++frames;
        ASSERT_EQ(host.answers, before + 1) << "frame " << i << " type " << int(type);
        ASSERT_LE(tx.queued(), transmitter::kQueueCapacity);
        for (int t = static_cast<int>(rng() % 30); t > 0; --t) tx.tick(++now);
    }
    EXPECT_EQ(radio.bad, 0);
    EXPECT_EQ(host.garbled, 0);
    EXPECT_GT(radio.packets, 10000);
    std::printf("%ld frames, %ld radio payloads, none malformed\n", frames, radio.packets);
}

TEST(CubeFuzz, RandomPayloadsOnlyEverSetValidMagnets)
{
    struct Strict : cube::MagnetDriver {
        void setMagnet(uint8_t m, int8_t p, uint8_t) override
        {
            if (m < 1 || m > 12 || p < -1 || p > 1) ++bad;
            ++sets;
        }
        void allOff() override {}
        long bad = 0, sets = 0;
    } magnets;
    cube::CubeController c(magnets, 5);
    c.begin(0);
    std::mt19937 rng(77);
    for (uint32_t t = 0; t < 300000; ++t) {
        uint8_t p[kRadioPayloadBytes];
        if (rng() % 2) {
            for (auto& b : p) b = static_cast<uint8_t>(rng());
        } else {
            RadioCommand cmd[kMaxRadioCommands];
            const uint8_t n = static_cast<uint8_t>(1 + rng() % kMaxRadioCommands);
            for (uint8_t k = 0; k < n; ++k) {
                cmd[k].word = rng() % 3 ? randomWord(rng) : static_cast<int16_t>((5 << 6) | (rng() & 0x3F));
                cmd[k].duty = static_cast<uint8_t>(rng());
            }
            writeRadioPayload(cmd, n, p);
        }
        c.onRadioPayload(p, static_cast<uint8_t>(rng() % 8 == 0 ? rng() % 33 : kRadioPayloadBytes), t);
        c.tick(t);
    }
    EXPECT_EQ(magnets.bad, 0);
    EXPECT_GT(magnets.sets, 1000);
}
