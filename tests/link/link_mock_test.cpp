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
        protocol::encodeMagnetCommand(static_cast<uint16_t>(1 + i % 4), static_cast<uint8_t>(1 + i % 12), (i % 3) - 1, &e.word);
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
    const LinkSchedule s = testSchedule(120, 1);  // 120 entries > 48 in the queue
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
    dev.reply_delay_ms = 400;  // longer than the 250 ms between boot pings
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
    EXPECT_EQ(p.write_calls, calls);  // nothing more is sent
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
    dev.drop_replies = 3;  // the answers to CLEAR and the next frames vanish
    const LinkSchedule s = testSchedule(30, 1);
    ASSERT_TRUE(link.startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return c.finished > 0; }, 5000));
    EXPECT_TRUE(c.completed);
    EXPECT_GE(link.stats().retransmissions, 3);
    EXPECT_EQ(dev.radioed.size(), s.entries.size());  // no entry queued twice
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
            const uint8_t len = static_cast<uint8_t>(rng() % 2 ? rng() % 20 : (rng() % 2 ? protocol::kAckBytes : protocol::kStatusBytes));
            for (uint8_t k = 0; k < len; ++k) payload[k] = static_cast<uint8_t>(rng());
            const uint8_t type = static_cast<uint8_t>(0x80 + rng() % 4);
            n = protocol::encodeFrame(type, static_cast<uint8_t>(rng() % 8), payload, len, w, sizeof w);
            bytes = QByteArray(reinterpret_cast<const char*>(w), static_cast<qsizetype>(n));
        }
        p.deliver(bytes);
        if (i % 500 == 0) QCoreApplication::processEvents();
    }
    // Whatever it made of that, it is in a defined state and did not write without bound.
    EXPECT_TRUE(link.state() == TransmitterLink::State::Ready || link.state() == TransmitterLink::State::Streaming ||
                link.state() == TransmitterLink::State::Failed);
    EXPECT_LT(p.written.size(), 200000);
    EXPECT_GT(link.stats().bad_frames_received, 1000);
}
