// TransmitterLink over the in-memory port, with the real transmitter logic as the device: streams,
// backpressure, stalls, unplug, failures, lost answers, a Nano's boot time. One error per failure.
#include "wait_for.h"
#include "mock_device.h"

#include "evmc/link/mock_port.h"
#include "evmc/link/transmitter_link.h"

#include "evmc/protocol/command.h"
#include "evmc/firmware/transmitter/transmitter_controller.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <gtest/gtest.h>

#include <random>

using namespace evmc;
using namespace evmc::app::link;
using evmc::test::Device;

namespace {

int argc_ = 1;
char arg0_[] = "link_tests";
char* argv_[] = {arg0_, nullptr};

QCoreApplication& app()
{
    static QCoreApplication* a = new QCoreApplication(argc_, argv_);
    return *a;
}

using evmc::test::waitFor;

LinkSchedule testSchedule(int entries, int slots_apart)
{
    LinkSchedule s;
    s.slot_ms = 10;
    for (int i = 0; i < entries; ++i) {
        protocol::ScheduleEntry e{};
        e.slot = static_cast<uint16_t>(i * slots_apart);
        protocol::encodeMagnetCommand(static_cast<uint16_t>(1 + i % 4), static_cast<uint8_t>(1 + i % 12),
                                      static_cast<int8_t>((i % 3) - 1), &e.word);
        e.duty = 255;
        s.entries.push_back(e);
        s.total_slots = e.slot + 1;
    }
    return s;
}

struct LinkOverMockPort : ::testing::Test {
    void SetUp() override { app(); }
    LinkOptions fast()
    {
        LinkOptions o;
        o.boot_wait_ms = 1500;
        o.answer_timeout_ms = 150;
        o.write_stall_ms = 400;
        return o;
    }
};

struct Counter {
    explicit Counter(TransmitterLink& l)
    {
        QObject::connect(&l, &TransmitterLink::errorOccurred, [this](const QString& m) { errors << m; });
        QObject::connect(&l, &TransmitterLink::streamFinished, [this](bool ok, const QString&) {
            ++finished;
            completed = ok;
        });
    }
    QStringList errors;
    int finished = 0;
    bool completed = false;
};

} // namespace

TEST_F(LinkOverMockPort, StreamsAScheduleLargerThanTheQueueToTheEnd)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    const LinkSchedule s = testSchedule(120, 1); // 120 entries > 48 in the queue
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 5000));
    EXPECT_TRUE(c.completed);
    EXPECT_TRUE(c.errors.isEmpty()) << c.errors.join("; ").toStdString();
    ASSERT_EQ(dev.radioed.size(), s.entries.size());
    for (size_t i = 0; i < s.entries.size(); ++i) EXPECT_EQ(dev.radioed[i], s.entries[i].word);
    EXPECT_EQ(link.state(), TransmitterLink::State::Ready);
    EXPECT_EQ(link.stats().entries_sent, 120);
    EXPECT_GE(link.stats().last_round_trip_ms, 0);
}

TEST_F(LinkOverMockPort, WaitsOutANanoResetBeforeTheFirstAnswer)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    dev.boot_ms = 800;
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    EXPECT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 1500));
    EXPECT_TRUE(c.errors.isEmpty());
}

TEST_F(LinkOverMockPort, ConnectsWhenAnswersComeSlowerThanTheBootPings)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    dev.reply_delay_ms = 400; // longer than the 250 ms between boot pings
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    EXPECT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 1400));
    EXPECT_TRUE(c.errors.isEmpty());
}

TEST_F(LinkOverMockPort, NoAnswerIsOneError)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    waitFor([] { return false; }, 2200);
    EXPECT_EQ(link.state(), TransmitterLink::State::Failed);
    ASSERT_EQ(c.errors.size(), 1);
    EXPECT_TRUE(c.errors[0].contains("no answer"));
    EXPECT_FALSE(p.isOpen());
}

TEST_F(LinkOverMockPort, APortThatWillNotOpenIsOneError)
{
    auto port = std::make_unique<MockPort>();
    port->refuse_open = true;
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    waitFor([] { return false; }, 200);
    EXPECT_EQ(link.state(), TransmitterLink::State::Failed);
    EXPECT_EQ(c.errors.size(), 1);
}

TEST_F(LinkOverMockPort, UnplugMidStreamIsOneErrorNothingMoreIsWrittenAndItReconnects)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(200, 2), true));
    waitFor([] { return false; }, 300);
    p.unplug();
    const int calls = p.write_calls;
    waitFor([] { return false; }, 600);
    EXPECT_EQ(link.state(), TransmitterLink::State::Failed);
    ASSERT_EQ(c.errors.size(), 1) << c.errors.join("; ").toStdString();
    EXPECT_TRUE(c.errors[0].contains("device removed"));
    EXPECT_EQ(c.finished, 1);
    EXPECT_FALSE(c.completed);
    EXPECT_EQ(p.write_calls, calls); // nothing more is sent
    EXPECT_EQ(p.write_calls_while_closed, 0);
    // Plugged back: open again.
    link.open();
    EXPECT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
}

TEST_F(LinkOverMockPort, AStalledPortKeepsTheBufferCappedAndFailsOnce)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    LinkOptions o = fast();
    o.write_buffer_cap = 200;
    TransmitterLink link(std::move(port), o);
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(300, 1), true));
    waitFor([] { return false; }, 100);
    p.setStalled(true);
    // Abort and all-off while stalled still respect the cap.
    link.allOff();
    link.abort();
    waitFor([&] { return link.state() == TransmitterLink::State::Failed; }, 1500);
    EXPECT_EQ(link.state(), TransmitterLink::State::Failed);
    EXPECT_LE(p.max_pending, 200);
    ASSERT_EQ(c.errors.size(), 1) << c.errors.join("; ").toStdString();
    EXPECT_TRUE(c.errors[0].contains("does not take data"));
    waitFor([] { return false; }, 300);
    EXPECT_EQ(c.errors.size(), 1);
}

TEST_F(LinkOverMockPort, AFailedWriteIsOneError)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    p.fail_writes = true;
    ASSERT_TRUE(link.startStream(testSchedule(10, 1), true));
    waitFor([] { return false; }, 300);
    EXPECT_EQ(link.state(), TransmitterLink::State::Failed);
    EXPECT_EQ(c.errors.size(), 1);
}

TEST_F(LinkOverMockPort, LostAnswersAreRetransmittedAndAppliedOnce)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    waitFor([] { return false; }, 50);
    dev.drop_replies = 3; // the answers to CLEAR and the next frames vanish
    const LinkSchedule s = testSchedule(30, 1);
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 5000));
    EXPECT_TRUE(c.completed);
    EXPECT_GE(link.stats().retransmissions, 3);
    EXPECT_EQ(dev.radioed.size(), s.entries.size()); // no entry queued twice
}

TEST_F(LinkOverMockPort, AbortGoesOutWhileAFrameIsInFlightAndStopsTheStream)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(100, 3), true));
    waitFor([] { return false; }, 200);
    const int offs = dev.all_offs;
    link.abort();
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 1000));
    EXPECT_FALSE(c.completed);
    waitFor([] { return false; }, 50);
    EXPECT_EQ(dev.all_offs, offs + 1);
    EXPECT_EQ(dev.tx.state(), protocol::kStateIdle);
    EXPECT_EQ(dev.tx.queued(), 0);
    EXPECT_LT(dev.radioed.size(), 100u);
    EXPECT_TRUE(c.errors.isEmpty());
    EXPECT_EQ(link.state(), TransmitterLink::State::Ready);
}

TEST_F(LinkOverMockPort, WithoutTriggerTheButtonStartsTheArmedSchedule)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(20, 1), false));
    ASSERT_TRUE(waitFor([&] { return dev.tx.state() == protocol::kStateArmed; }, 1000));
    waitFor([] { return false; }, 200);
    EXPECT_TRUE(dev.radioed.empty());
    dev.tx.pressTrigger(static_cast<uint32_t>(dev.clock.elapsed()));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 3000));
    EXPECT_TRUE(c.completed);
    EXPECT_EQ(dev.radioed.size(), 20u);
}

TEST_F(LinkOverMockPort, RandomBytesAndFramesFromTheDeviceNeverCrashTheLink)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    // Answer the first ping by hand (the link numbers from 1).
    uint8_t w[protocol::kMaxWireFrame];
    uint8_t ack[protocol::kAckBytes];
    protocol::writeAck(protocol::AckPayload{protocol::kMsgPing, protocol::kStateIdle, 48, 0, 0}, ack);
    size_t n = protocol::encodeFrame(protocol::kMsgAck, 1, ack, sizeof ack, w, sizeof w);
    p.deliver(QByteArray(reinterpret_cast<const char*>(w), static_cast<qsizetype>(n)));
    ASSERT_EQ(link.state(), TransmitterLink::State::Ready);
    std::mt19937 rng(31);
    for (int i = 0; i < 20000; ++i) {
        QByteArray bytes;
        if (rng() % 3 == 0) {
            for (int k = static_cast<int>(rng() % 90); k > 0; --k) bytes.append(static_cast<char>(rng()));
        } else {
            uint8_t payload[protocol::kMaxPayload];
            const uint8_t len = static_cast<uint8_t>(
                rng() % 2 ? rng() % 20 : (rng() % 2 ? protocol::kAckBytes : protocol::kStatusBytes));
            for (uint8_t k = 0; k < len; ++k) payload[k] = static_cast<uint8_t>(rng());
            const uint8_t type = static_cast<uint8_t>(0x80 + rng() % 4);
            n = protocol::encodeFrame(type, static_cast<uint8_t>(rng() % 8), payload, len, w, sizeof w);
            bytes = QByteArray(reinterpret_cast<const char*>(w), static_cast<qsizetype>(n));
        }
        p.deliver(bytes);
        if (i % 500 == 0) QCoreApplication::processEvents();
    }
    // Whatever it made of that, it is in a state possible here (no stream was started: Ready, or
    // Failed with one error, e.g. a frame reported damaged too often) and did not write without bound.
    const auto st = link.state();
    EXPECT_TRUE(st == TransmitterLink::State::Ready || st == TransmitterLink::State::Failed);
    if (st == TransmitterLink::State::Failed) {
        EXPECT_EQ(c.errors.size(), 1) << c.errors.join("; ").toStdString();
    }
    EXPECT_EQ(c.finished, 0);
    EXPECT_LT(p.written.size(), 200000);
    EXPECT_GT(link.stats().bad_frames_received, 1000);
}

// Answers later than the answer timeout: every frame is sent again before its first answer comes,
// and both answers arrive, the second while the next frame is in flight. Matched by sequence
// number, each entry is queued once, in order; matched to the oldest frame in flight, the late
// duplicate answers would be taken for the next frames' and the stream would go wrong.
TEST_F(LinkOverMockPort, AnswersLaterThanTheTimeoutAreMatchedBySequenceNumber)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    dev.reply_delay_ms = 200;
    LinkOptions o = fast();
    ASSERT_EQ(o.answer_timeout_ms, 150);
    TransmitterLink link(std::move(port), o);
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    const LinkSchedule s = testSchedule(120, 3);
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 20000));
    EXPECT_TRUE(c.completed);
    EXPECT_TRUE(c.errors.isEmpty()) << c.errors.join("; ").toStdString();
    EXPECT_GT(link.stats().resent_unanswered, 10) << "the answers must really come after the timeout";
    ASSERT_EQ(dev.radioed.size(), s.entries.size()) << "every entry exactly once";
    for (size_t i = 0; i < s.entries.size(); ++i) EXPECT_EQ(dev.radioed[i], s.entries[i].word) << "entry " << i;
}

TEST_F(LinkOverMockPort, ADamagedCopyIsSentAgainAloneAtOnce)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    uint8_t w[protocol::kMaxWireFrame];
    auto deliver = [&](uint8_t type, uint8_t seq, const uint8_t* payload, uint8_t len) {
        const size_t n = protocol::encodeFrame(type, seq, payload, len, w, sizeof w);
        p.deliver(QByteArray(reinterpret_cast<const char*>(w), static_cast<qsizetype>(n)));
    };
    uint8_t ack[protocol::kAckBytes];
    protocol::writeAck(protocol::AckPayload{protocol::kMsgPing, protocol::kStateIdle, 48, 0, 0}, ack);
    deliver(protocol::kMsgAck, 1, ack, sizeof ack); // the boot ping, seq 1
    ASSERT_EQ(link.state(), TransmitterLink::State::Ready);
    link.allOff(); // seq 3, at once past the STATUS (seq 2) the link sends once Ready
    link.allOff(); // seq 4
    waitFor([] { return false; }, 20);
    uint8_t status[protocol::kStatusBytes];
    protocol::writeStatus(protocol::StatusReport{}, status);
    deliver(protocol::kMsgStatusReport, 2, status, sizeof status);
    const qsizetype before = p.written.size();
    // The transmitter got the next copy, seq 3, damaged.
    uint8_t nak[protocol::kNakBytes];
    protocol::writeNak(protocol::NakPayload{0, protocol::kNakBadFrame, protocol::kStateIdle, 48}, nak);
    deliver(protocol::kMsgNak, 0, nak, sizeof nak);
    waitFor([] { return false; }, 20);
    protocol::FrameDecoder d;
    std::vector<std::pair<uint8_t, uint8_t>> resent; // type, seq
    for (qsizetype i = before; i < p.written.size(); ++i)
        if (d.push(static_cast<uint8_t>(p.written[i])) == protocol::FrameDecoder::kFrameReady)
            resent.emplace_back(d.frame().type, d.frame().seq);
    ASSERT_EQ(resent.size(), 1u) << "the damaged copy alone, not everything in flight";
    EXPECT_EQ(resent[0].first, protocol::kMsgAllOff);
    EXPECT_EQ(resent[0].second, 3);
    EXPECT_EQ(link.stats().resent_damaged, 1);
    EXPECT_TRUE(c.errors.isEmpty());
}

TEST_F(LinkOverMockPort, CorruptedBytesToTheTransmitterAreRecoveredAndEveryEntryQueuedOnce)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    dev.corrupt_to_device = 0.01;
    const LinkSchedule s = testSchedule(120, 2);
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 20000));
    EXPECT_TRUE(c.completed);
    EXPECT_TRUE(c.errors.isEmpty()) << c.errors.join("; ").toStdString();
    EXPECT_GT(dev.corrupted, 5);
    EXPECT_GT(link.stats().resent_damaged, 0);
    EXPECT_LE(link.stats().resent_damaged, link.stats().naks)
        << "one frame sent again per damaged copy, not everything in flight";
    ASSERT_EQ(dev.radioed.size(), s.entries.size());
    for (size_t i = 0; i < s.entries.size(); ++i) EXPECT_EQ(dev.radioed[i], s.entries[i].word) << "entry " << i;
}

TEST_F(LinkOverMockPort, AFailingLinkWritesAbortBeforeItLetsGoAndNothingSwitchesOnAfter)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    size_t radioed_at_decision = 0;
    QObject::connect(&link, &TransmitterLink::errorOccurred, [&] { radioed_at_decision = dev.radioed.size(); });
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(300, 2), true));
    ASSERT_TRUE(waitFor([&] { return dev.tx.state() == protocol::kStateRunning; }, 2000));
    waitFor([] { return false; }, 200);
    dev.drop_replies = 1 << 30; // the answers vanish; the transmitter still hears the host
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Failed; }, 3000));
    ASSERT_EQ(c.errors.size(), 1);
    EXPECT_TRUE(c.errors[0].contains("no reply")) << c.errors[0].toStdString();
    waitFor([] { return false; }, 300);
    EXPECT_EQ(dev.tx.state(), protocol::kStateIdle) << "the ABORT did not arrive";
    EXPECT_TRUE(dev.tx.status().flags & protocol::kFlagAborted);
    EXPECT_FALSE(dev.tx.status().flags & protocol::kFlagHostLost) << "stopped by the ABORT, not by the silence";
    EXPECT_EQ(dev.radioed.size(), radioed_at_decision) << "magnet commands went out after the host gave up";
}

TEST_F(LinkOverMockPort, ClosingMidStreamStopsTheTransmitter)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    Counter c(link);
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    ASSERT_TRUE(link.startStream(testSchedule(300, 2), true));
    ASSERT_TRUE(waitFor([&] { return dev.tx.state() == protocol::kStateRunning; }, 2000));
    link.close();
    const size_t radioed = dev.radioed.size();
    waitFor([] { return false; }, 200);
    EXPECT_EQ(dev.tx.state(), protocol::kStateIdle);
    EXPECT_EQ(dev.radioed.size(), radioed);
    EXPECT_EQ(c.finished, 1);
    EXPECT_FALSE(c.completed);
}

TEST_F(LinkOverMockPort, ARadioFaultAtTheTransmitterFailsTheStreamAndSaysSo)
{
    auto port = std::make_unique<MockPort>();
    MockPort& p = *port;
    Device dev(p);
    TransmitterLink link(std::move(port), fast());
    QString summary;
    Counter c(link);
    QObject::connect(&link, &TransmitterLink::streamFinished, [&](bool, const QString& m) { summary = m; });
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 2000));
    const LinkSchedule s = testSchedule(100, 3);
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return dev.tx.state() == protocol::kStateRunning; }, 2000));
    waitFor([] { return false; }, 300);
    dev.radio_ok = false;
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 3000));
    EXPECT_FALSE(c.completed);
    EXPECT_TRUE(summary.contains("radio failed")) << summary.toStdString();
    EXPECT_TRUE(summary.contains("commands not sent")) << summary.toStdString();
    EXPECT_LT(dev.radioed.size(), s.entries.size());
}
