// The transmitter logic: acks and naks, the timed queue at the radio's pace, abort and all-off
// ahead of the queue, retransmissions, and the host-silence abort.
#include "evmc/protocol/command.h"
#include "evmc/protocol/frame.h"
#include "evmc/protocol/messages.h"
#include "evmc/firmware/cube/cube_controller.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

#include <gtest/gtest.h>

#include <vector>

using namespace evmc;
using namespace evmc::protocol;
using transmitter::TransmitterController;

namespace {

struct Radio : transmitter::RadioSink {
    bool send(const uint8_t* p) override
    {
        RadioCommand c[kMaxRadioCommands];
        const uint8_t n = readRadioPayload(p, kRadioPayloadBytes, c);
        packets.emplace_back(c, c + n);
        return ok;
    }
    std::vector<std::vector<RadioCommand>> packets;
    bool ok = true;
};

struct Host : transmitter::HostSink {
    void write(const uint8_t* d, uint8_t n) override
    {
        for (uint8_t i = 0; i < n; ++i)
            if (decoder.push(d[i]) == FrameDecoder::kFrameReady) frames.push_back(decoder.frame());
    }
    FrameDecoder decoder;
    std::vector<Frame> frames;
};

struct Bench {
    Radio radio;
    Host host;
    TransmitterController tx{radio, host};
    uint32_t now = 1000;
    uint8_t seq = 0;

    Bench() { tx.begin(now); }

    Frame send(uint8_t type, const std::vector<uint8_t>& payload = {}, int use_seq = -1)
    {
        const size_t before = host.frames.size();
        sendUnanswered(type, payload, use_seq);
        EXPECT_EQ(host.frames.size(), before + 1) << "one answer per frame";
        return host.frames.empty() ? Frame{} : host.frames.back();
    }
    // The frame's bytes, whatever comes back (host.frames shows it).
    void sendUnanswered(uint8_t type, const std::vector<uint8_t>& payload = {}, int use_seq = -1)
    {
        uint8_t w[kMaxWireFrame];
        const uint8_t s = use_seq >= 0 ? static_cast<uint8_t>(use_seq) : ++seq;
        const size_t n = encodeFrame(type, s, payload.data(), static_cast<uint8_t>(payload.size()), w, sizeof w);
        for (size_t i = 0; i < n; ++i) tx.onHostByte(w[i], now);
    }
    // The controller is not called for `ms` (its process was stopped, its loop blocked).
    void stall(uint32_t ms) { now += ms; }
    void advance(uint32_t ms)
    {
        for (uint32_t i = 0; i < ms; ++i) tx.tick(++now);
    }
    Frame schedule(std::vector<ScheduleEntry> e, bool last)
    {
        uint8_t p[kMaxPayload];
        const uint8_t n = writeSchedule(last ? kScheduleLastBatch : 0, e.data(), static_cast<uint8_t>(e.size()), p);
        return send(kMsgSchedule, std::vector<uint8_t>(p, p + n));
    }
};

int16_t word(uint16_t cube, uint8_t m, int8_t p)
{
    int16_t w = 0;
    EXPECT_TRUE(encodeMagnetCommand(cube, m, p, &w));
    return w;
}

bool isAllOff(const std::vector<RadioCommand>& p)
{
    DecodedWord d;
    return p.size() == 1 && decodeWord(p[0].word, &d) == kDecodeOk && d.is_control && d.control.opcode == kOpAllOff &&
           d.control.cube_id == 0;
}

bool isKeepAlive(const std::vector<RadioCommand>& p)
{
    DecodedWord d;
    return p.size() == 1 && decodeWord(p[0].word, &d) == kDecodeOk && d.is_control && d.control.opcode == kOpKeepAlive;
}

AckPayload ack(const Frame& f)
{
    AckPayload a{};
    EXPECT_EQ(f.type, kMsgAck);
    EXPECT_TRUE(readAck(f.payload, f.length, &a));
    return a;
}

uint8_t nakReason(const Frame& f)
{
    NakPayload n{};
    EXPECT_EQ(f.type, kMsgNak);
    EXPECT_TRUE(readNak(f.payload, f.length, &n));
    return n.reason;
}

// A cube fed with what the transmitter radioed: what it does, not the words decoded.
struct RecordingCube : cube::MagnetDriver {
    explicit RecordingCube(uint16_t id) : controller(*this, id) { controller.begin(0); }
    void setMagnet(uint8_t, int8_t, uint8_t) override {}
    void allOff() override {}
    size_t feed(const std::vector<std::vector<RadioCommand>>& packets, size_t from, uint32_t now)
    {
        for (size_t i = from; i < packets.size(); ++i) {
            uint8_t p[kRadioPayloadBytes];
            writeRadioPayload(packets[i].data(), static_cast<uint8_t>(packets[i].size()), p);
            controller.onRadioPayload(p, kRadioPayloadBytes, now);
        }
        return packets.size();
    }
    cube::CubeController controller;
};

} // namespace

TEST(Transmitter, AcksPingWithTheSameSeqAndReportsStatus)
{
    Bench b;
    const Frame f = b.send(kMsgPing);
    EXPECT_EQ(f.seq, b.seq);
    EXPECT_EQ(ack(f).state, kStateIdle);
    EXPECT_EQ(ack(f).free_entries, transmitter::kQueueCapacity);
    const Frame s = b.send(kMsgStatus);
    ASSERT_EQ(s.type, kMsgStatusReport);
    StatusReport r{};
    ASSERT_TRUE(readStatus(s.payload, s.length, &r));
    EXPECT_EQ(r.capacity, transmitter::kQueueCapacity);
    EXPECT_EQ(r.slot_ms, kDefaultSlotMs);
    EXPECT_EQ(r.frames_ok, 2);
}

TEST(Transmitter, NaksBadFramesUnknownTypesAndWrongStates)
{
    Bench b;
    uint8_t w[kMaxWireFrame];
    const size_t n = encodeFrame(kMsgPing, 9, nullptr, 0, w, sizeof w);
    w[2] ^= 0x02; // type 0x01 -> 0x03: one bit, no zero byte made
    for (size_t i = 0; i < n; ++i) b.tx.onHostByte(w[i], b.now);
    ASSERT_EQ(b.host.frames.size(), 1u);
    EXPECT_EQ(nakReason(b.host.frames[0]), kNakBadFrame);
    EXPECT_EQ(b.host.frames[0].seq, 0);
    EXPECT_EQ(nakReason(b.send(0x55)), kNakUnknownType);
    EXPECT_EQ(nakReason(b.send(kMsgTrigger)), kNakWrongState);  // not armed
    EXPECT_EQ(nakReason(b.send(kMsgArm, {2})), kNakBadPayload); // slot too short
    EXPECT_EQ(nakReason(b.send(kMsgPing, {1})), kNakBadPayload);
    EXPECT_EQ(b.tx.status().frames_bad, 1);
}

TEST(Transmitter, IdleSlotsCarryKeepAlivesAtTheRadiosPace)
{
    Bench b;
    b.advance(1000);
    // One payload per 20 ms slot (the first is the power-up all-off).
    ASSERT_GE(b.radio.packets.size(), 50u);
    ASSERT_LE(b.radio.packets.size(), 51u);
    EXPECT_TRUE(isAllOff(b.radio.packets[0]));
    for (size_t i = 1; i < b.radio.packets.size(); ++i) EXPECT_TRUE(isKeepAlive(b.radio.packets[i]));
}

TEST(Transmitter, SendsTheScheduleInItsSlotsAfterTheTrigger)
{
    Bench b;
    b.advance(50);
    EXPECT_EQ(
        ack(b.schedule({{0, word(1, 1, 1), 255}, {0, word(2, 3, -1), 128}, {5, word(1, 1, 0), 0}}, true)).free_entries,
        transmitter::kQueueCapacity - 3);
    EXPECT_EQ(ack(b.send(kMsgArm, {25})).state, kStateArmed);
    b.advance(100);
    const size_t before = b.radio.packets.size();
    EXPECT_EQ(ack(b.send(kMsgTrigger)).state, kStateRunning);
    b.advance(1); // slot 0 goes out at once
    ASSERT_EQ(b.radio.packets.size(), before + 1);
    ASSERT_EQ(b.radio.packets[before].size(), 2u);
    EXPECT_EQ(b.radio.packets[before][0].word, word(1, 1, 1));
    EXPECT_EQ(b.radio.packets[before][1].duty, 128);
    b.advance(25 * 5);
    ASSERT_EQ(b.radio.packets.size(), before + 6);
    for (size_t i = before + 1; i < before + 5; ++i) EXPECT_TRUE(isKeepAlive(b.radio.packets[i]));
    EXPECT_EQ(b.radio.packets[before + 5][0].word, word(1, 1, 0));
    EXPECT_EQ(b.tx.state(), kStateIdle);
    EXPECT_TRUE(b.tx.status().flags & kFlagFinished);
    EXPECT_EQ(b.tx.status().late_entries, 0);
}

TEST(Transmitter, AbortGoesAheadOfTheQueueWithinOneSlot)
{
    Bench b;
    std::vector<ScheduleEntry> e;
    for (uint16_t s = 0; s < 12; ++s) e.push_back({s, word(1, static_cast<uint8_t>(s % 12 + 1), 1), 255});
    b.schedule(e, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(65); // slots 0..3 sent
    const size_t before = b.radio.packets.size();
    EXPECT_EQ(ack(b.send(kMsgAbort)).state, kStateIdle);
    EXPECT_EQ(b.tx.queued(), 0);
    b.advance(20);
    ASSERT_EQ(b.radio.packets.size(), before + 1);
    EXPECT_TRUE(isAllOff(b.radio.packets[before]));
    b.advance(200);
    for (size_t i = before + 1; i < b.radio.packets.size(); ++i) EXPECT_TRUE(isKeepAlive(b.radio.packets[i]));
    EXPECT_TRUE(b.tx.status().flags & kFlagAborted);
}

TEST(Transmitter, AllOffGoesFirstAndKeepsTheState)
{
    Bench b;
    b.schedule({{0, word(1, 1, 1), 255}, {1, word(1, 2, 1), 255}}, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.send(kMsgAllOff);
    b.advance(1);
    EXPECT_TRUE(isAllOff(b.radio.packets.back()));
    EXPECT_EQ(b.tx.state(), kStateRunning);
    b.advance(20);
    EXPECT_EQ(b.radio.packets.back().size(), 2u); // both entries, now late
    EXPECT_EQ(b.tx.status().late_entries, 1);
}

TEST(Transmitter, MoreThanEightCommandsInASlotSpillIntoTheNext)
{
    Bench b;
    b.advance(25); // past the power-up all-off
    std::vector<ScheduleEntry> e;
    for (uint8_t m = 1; m <= 11; ++m) e.push_back({0, word(4, m, 1), 255});
    b.schedule(e, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(21);
    ASSERT_GE(b.radio.packets.size(), 2u);
    EXPECT_EQ(b.radio.packets[b.radio.packets.size() - 2].size(), 8u);
    EXPECT_EQ(b.radio.packets.back().size(), 3u);
    EXPECT_EQ(b.tx.status().late_entries, 3);
}

TEST(Transmitter, RefusesABatchLargerThanTheFreeSpaceWhole)
{
    Bench b;
    std::vector<ScheduleEntry> e(kMaxScheduleEntries, ScheduleEntry{0, word(1, 1, 1), 255});
    for (int i = 0; i < 4; ++i) EXPECT_EQ(b.schedule(e, false).type, kMsgAck); // 48 = capacity
    const Frame f = b.schedule({{0, word(1, 1, 1), 255}}, false);
    EXPECT_EQ(nakReason(f), kNakQueueFull);
    EXPECT_EQ(b.tx.queued(), transmitter::kQueueCapacity);
    // Bad words are refused before anything is queued.
    EXPECT_EQ(ack(b.send(kMsgClear)).free_entries, transmitter::kQueueCapacity);
    uint8_t p[kMaxPayload];
    ScheduleEntry bad[2] = {{0, word(1, 1, 1), 255}, {0, static_cast<int16_t>(0x0002), 255}};
    const uint8_t n = writeSchedule(0, bad, 2, p);
    EXPECT_EQ(nakReason(b.send(kMsgSchedule, std::vector<uint8_t>(p, p + n))), kNakBadPayload);
    EXPECT_EQ(b.tx.queued(), 0);
}

TEST(Transmitter, ARetransmittedFrameIsAnsweredAgainButAppliedOnce)
{
    Bench b;
    uint8_t p[kMaxPayload];
    ScheduleEntry e[1] = {{0, word(1, 1, 1), 255}};
    const uint8_t n = writeSchedule(0, e, 1, p);
    const Frame a1 = b.send(kMsgSchedule, std::vector<uint8_t>(p, p + n), 77);
    const Frame a2 = b.send(kMsgSchedule, std::vector<uint8_t>(p, p + n), 77); // the ack got lost
    EXPECT_EQ(a2.seq, 77);
    EXPECT_EQ(ack(a1).free_entries, ack(a2).free_entries);
    EXPECT_EQ(b.tx.queued(), 1);
}

// docs/protocol.md, section 3: "A running schedule is stopped by the transmitter itself (all off)
// when no valid frame has come from the host for 1 s." The documented literal, not the code's
// constant: raising the constant must fail here.
const uint32_t kDocumentedHostSilenceMs = 1000;
const uint32_t kDocumentedSlotMs = 20; // the default message slot (the paper's 20 ms)

TEST(Transmitter, AbortsByItselfWhenTheHostGoesSilentWhileRunning)
{
    Bench b;
    b.schedule({{0, word(1, 1, 1), 255}, {200, word(1, 1, 0), 0}}, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(kDocumentedHostSilenceMs - 10);
    EXPECT_EQ(b.tx.state(), kStateRunning);
    const size_t before = b.radio.packets.size();
    b.advance(30);
    EXPECT_EQ(b.tx.state(), kStateIdle);
    EXPECT_TRUE(b.tx.status().flags & kFlagHostLost);
    b.advance(20); // the all-off goes in the next slot
    int all_off = 0;
    for (size_t i = before; i < b.radio.packets.size(); ++i) all_off += isAllOff(b.radio.packets[i]);
    EXPECT_EQ(all_off, 1);
}

TEST(Transmitter, ButtonsTriggerAndPowerDown)
{
    Bench b;
    b.tx.pressTrigger(b.now); // not armed: nothing
    EXPECT_EQ(b.tx.state(), kStateIdle);
    b.schedule({{0, word(1, 1, 1), 255}, {100, word(1, 1, 0), 0}}, true);
    b.send(kMsgArm, {20});
    b.tx.pressTrigger(b.now);
    EXPECT_EQ(b.tx.state(), kStateRunning);
    b.advance(40);
    b.tx.pressPowerDown();
    EXPECT_EQ(b.tx.state(), kStateIdle);
    b.advance(20);
    EXPECT_TRUE(isAllOff(b.radio.packets.back()));
}

TEST(Transmitter, ImmediateCommandsGoInTheNextSlotAndRadioFailuresAreCounted)
{
    Bench b;
    b.advance(30);
    std::vector<uint8_t> p;
    const int16_t w = word(9, 5, -1);
    p.push_back(static_cast<uint8_t>(w & 0xFF));
    p.push_back(static_cast<uint8_t>((w >> 8) & 0xFF));
    p.push_back(77);
    EXPECT_EQ(b.send(kMsgCommands, p).type, kMsgAck);
    b.radio.ok = false;
    b.advance(20);
    ASSERT_EQ(b.radio.packets.back().size(), 1u);
    EXPECT_EQ(b.radio.packets.back()[0].word, w);
    EXPECT_EQ(b.radio.packets.back()[0].duty, 77);
    EXPECT_GE(b.tx.status().radio_failures, 1);
}

TEST(Transmitter, AnOlderFrameSentAgainPastANewerOneIsStillAppliedOnce)
{
    Bench b;
    uint8_t p[kMaxPayload];
    ScheduleEntry e[1] = {{0, word(1, 1, 1), 255}};
    const uint8_t n = writeSchedule(0, e, 1, p);
    const std::vector<uint8_t> batch(p, p + n);
    b.send(kMsgSchedule, batch, 10);
    b.send(kMsgStatus, {}, 11); // another frame went past it
    b.send(kMsgAllOff, {}, 12);
    const Frame again = b.send(kMsgSchedule, batch, 10); // its ACK was lost: sent again
    EXPECT_EQ(again.type, kMsgAck);
    EXPECT_EQ(again.seq, 10);
    EXPECT_EQ(b.tx.queued(), 1);
}

TEST(Transmitter, ARetransmissionGetsTheSameVerdict)
{
    Bench b;
    std::vector<ScheduleEntry> e(kMaxScheduleEntries, ScheduleEntry{0, word(1, 1, 1), 255});
    for (int i = 0; i < 4; ++i) b.schedule(e, false); // full
    uint8_t p[kMaxPayload];
    const uint8_t n = writeSchedule(0, e.data(), 1, p);
    const std::vector<uint8_t> one(p, p + n);
    EXPECT_EQ(nakReason(b.send(kMsgSchedule, one, 40)), kNakQueueFull);
    EXPECT_EQ(nakReason(b.send(kMsgSchedule, one, 40)), kNakQueueFull); // NAK again, not an ACK
}

TEST(Transmitter, ANewSessionNumberingFromOneIsNotTakenForRetransmissions)
{
    Bench b;
    uint8_t p[kMaxPayload];
    ScheduleEntry e[1] = {{0, word(1, 1, 1), 255}};
    const uint8_t n = writeSchedule(0, e, 1, p);
    const std::vector<uint8_t> batch(p, p + n);
    b.send(kMsgPing, {}, 1);
    b.send(kMsgSchedule, batch, 2);
    EXPECT_EQ(b.tx.queued(), 1);
    // The host program restarts (no reset of the transmitter) and numbers from 1 again.
    b.send(kMsgPing, {}, 1);
    b.send(kMsgSchedule, batch, 2);
    EXPECT_EQ(b.tx.queued(), 2);
}

TEST(Transmitter, TheHostSilenceLimitIsTheDocumentedOneSecond)
{
    Bench b;
    b.schedule({{0, word(1, 1, 1), 255}, {400, word(1, 1, 0), 0}}, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    // A frame just inside the second keeps the run going; the silence counts from it.
    b.advance(kDocumentedHostSilenceMs - 1);
    EXPECT_EQ(b.tx.state(), kStateRunning);
    b.send(kMsgStatus);
    b.advance(kDocumentedHostSilenceMs - 1); // just inside
    EXPECT_EQ(b.tx.state(), kStateRunning);
    b.advance(2); // just outside
    EXPECT_EQ(b.tx.state(), kStateIdle);
    EXPECT_TRUE(b.tx.status().flags & kFlagHostLost);
}

TEST(Transmitter, AbortReachesTheCubesWithinOneSlot)
{
    // The worst case: ABORT arrives just after a slot went out. The all-off is the next payload,
    // ahead of the entries due in that slot, and a cube fed by this radio is off by then.
    Bench b;
    RecordingCube cube(1);
    std::vector<ScheduleEntry> e;
    for (uint16_t s = 0; s < 40; ++s) e.push_back({s, word(1, static_cast<uint8_t>(s % 12 + 1), 1), 255});
    b.schedule(std::vector<ScheduleEntry>(e.begin(), e.begin() + 12), false);
    b.send(kMsgArm, {static_cast<uint8_t>(kDocumentedSlotMs)});
    b.send(kMsgTrigger);
    b.advance(1); // slot 0
    size_t fed = cube.feed(b.radio.packets, 0, b.now);
    b.advance(kDocumentedSlotMs * 3 - 1);
    fed = cube.feed(b.radio.packets, fed, b.now);
    ASSERT_TRUE(cube.controller.anyOn());
    const size_t before = b.radio.packets.size();
    const uint32_t abort_at = b.now;
    b.send(kMsgAbort);
    b.advance(kDocumentedSlotMs - 1); // just inside the slot: nothing new has gone out yet
    EXPECT_EQ(b.radio.packets.size(), before);
    b.advance(1); // one slot after the abort
    ASSERT_EQ(b.radio.packets.size(), before + 1);
    EXPECT_TRUE(isAllOff(b.radio.packets[before]));
    cube.feed(b.radio.packets, fed, b.now);
    EXPECT_FALSE(cube.controller.anyOn());
    EXPECT_LE(b.now - abort_at, kDocumentedSlotMs);
}

TEST(Transmitter, AStallOfTheHostSilenceTimeStopsTheRunAndIgnoresTheFramesBufferedMeanwhile)
{
    Bench b;
    std::vector<ScheduleEntry> e;
    for (uint16_t s = 0; s < 12; ++s)
        e.push_back({static_cast<uint16_t>(s * 10), word(1, static_cast<uint8_t>(s % 12 + 1), 1), 255});
    b.schedule(e, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(100);
    const size_t frames = b.host.frames.size();
    b.stall(2000); // SIGSTOP for 2 s; the host's polls wait in the serial buffer
    b.sendUnanswered(kMsgStatus);
    b.sendUnanswered(kMsgTrigger);
    EXPECT_EQ(b.host.frames.size(), frames) << "stale frames are not answered";
    EXPECT_EQ(b.tx.state(), kStateIdle);
    EXPECT_TRUE(b.tx.status().flags & kFlagStalled);
    EXPECT_TRUE(b.tx.status().flags & kFlagAborted);
    const size_t before = b.radio.packets.size();
    b.advance(200);
    ASSERT_GT(b.radio.packets.size(), before);
    EXPECT_TRUE(isAllOff(b.radio.packets[before]));
    for (size_t i = before + 1; i < b.radio.packets.size(); ++i)
        EXPECT_TRUE(isKeepAlive(b.radio.packets[i])) << "no magnet command after the stall";
    // Past the stale window, the host is heard again.
    EXPECT_EQ(b.send(kMsgStatus).type, kMsgStatusReport);
}

TEST(Transmitter, AbortIsAppliedEvenWhenItWasBufferedDuringAStall)
{
    Bench b;
    b.send(kMsgAllOff);
    b.advance(100);
    b.stall(1500);
    b.send(kMsgAbort); // ABORT only ever switches off: applied and answered
    EXPECT_EQ(b.tx.state(), kStateIdle);
}

TEST(Transmitter, AStallJustShorterThanTheHostSilenceTimeKeepsTheRun)
{
    Bench b;
    b.schedule({{0, word(1, 1, 1), 255}, {400, word(1, 1, 0), 0}}, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(50);
    b.send(kMsgStatus);
    b.stall(kDocumentedHostSilenceMs - 100);
    EXPECT_EQ(b.send(kMsgStatus).type, kMsgStatusReport);
    EXPECT_EQ(b.tx.state(), kStateRunning);
    EXPECT_FALSE(b.tx.status().flags & kFlagStalled);
}

TEST(Transmitter, ARadioThatDoesNotConfirmASendStopsTheRunAndRefusesATrigger)
{
    Bench b;
    std::vector<ScheduleEntry> e;
    for (uint16_t s = 0; s < 12; ++s)
        e.push_back({static_cast<uint16_t>(s * 5), word(1, static_cast<uint8_t>(s % 12 + 1), 1), 255});
    b.schedule(e, true);
    b.send(kMsgArm, {20});
    b.send(kMsgTrigger);
    b.advance(50);
    b.radio.ok = false;
    b.advance(20);
    EXPECT_EQ(b.tx.state(), kStateIdle);
    EXPECT_TRUE(b.tx.status().flags & kFlagRadioFault);
    EXPECT_TRUE(b.tx.status().flags & kFlagAborted);
    EXPECT_GE(b.tx.status().radio_failures, 1);
    // Armed again while the radio still fails: the trigger (message or button) is refused.
    b.schedule({{0, word(1, 1, 1), 255}}, true);
    b.send(kMsgArm, {20});
    EXPECT_EQ(nakReason(b.send(kMsgTrigger)), kNakRadioFault);
    b.tx.pressTrigger(b.now);
    EXPECT_EQ(b.tx.state(), kStateArmed);
    // Back: the next confirmed keep-alive clears it.
    b.radio.ok = true;
    b.advance(20);
    EXPECT_EQ(ack(b.send(kMsgTrigger)).state, kStateRunning);
}
