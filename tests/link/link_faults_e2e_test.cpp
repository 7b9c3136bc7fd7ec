// Link failures end to end: `evmc stream` (or the app's TransmitterLink) -> a fault-injecting
// proxy (dropped, corrupted, delayed bytes) -> evmc-txemu (the transmitter and cube firmware
// logic), and a transmitter stalled by SIGSTOP. In every case no magnet may switch on after the
// host decided to stop, and the exit code and message must say what happened.
//
// Times: evmc-txemu writes the monotonic clock at its time 0 into its events file, `evmc stream`
// the same into its log, so the host's decision lands on the magnet record's time axis.
#include "fault_proxy.h"
#include "timeline.h"
#include "wait_for.h"

#include "evmc/link/link_schedule.h"
#include "evmc/link/serial_port.h"
#include "evmc/link/transmitter_link.h"

#include "evmc/core/script.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <csignal>

using namespace evmc;
using namespace evmc::app::link;
using namespace evmc::test;

namespace {

int argc_ = 1;
char arg0_[] = "link_e2e_tests";
char* argv_[] = {arg0_, nullptr};

qint64 monotonicNowMs()
{
    QElapsedTimer t;
    t.start();
    return t.msecsSinceReference();
}

QString readAll(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

// The ptys and the proxy add a little transit between the host's decision and the transmitter
// hearing the ABORT (0-1 ms measured on a loaded 2-core machine; the tests print it), plus any
// time the emulator reports it was descheduled.
const int kTransitMs = 5;

class LinkFaults : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        if (!QCoreApplication::instance()) new QCoreApplication(argc_, argv_);
    }

    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }

    void TearDown() override
    {
        if (emulator_.state() != QProcess::NotRunning) ::kill(static_cast<pid_t>(emulator_.processId()), SIGCONT);
        if (HasFailure()) {
            std::printf("emulator events:\n%s\nmagnet record:\n%s\nlink log:\n%s\nstderr:\n%s\n",
                        qPrintable(readAll(path("events.csv"))), qPrintable(readAll(path("record.csv"))),
                        qPrintable(readAll(path("link.log"))), qPrintable(err_));
        }
        for (QProcess* p : {&evmc_, &emulator_}) {
            if (p->state() == QProcess::NotRunning) continue;
            p->terminate();
            if (!p->waitForFinished(2000)) p->kill();
            p->waitForFinished(1000);
        }
    }

    QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

    void startRig(QStringList emulator_args = {}, std::uint32_t seed = 1)
    {
        emulator_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        emulator_.start(QStringLiteral(EVMC_TXEMU),
                        QStringList{QStringLiteral("--pty"), QStringLiteral("--link"), path("emu"),
                                    QStringLiteral("--cubes"), QStringLiteral("8"), QStringLiteral("--record"),
                                    path("record.csv"), QStringLiteral("--events"), path("events.csv")} +
                            emulator_args);
        ASSERT_TRUE(emulator_.waitForStarted(2000));
        ASSERT_TRUE(
            waitFor([&] { return QFileInfo::exists(path("emu")) && QFileInfo(path("events.csv")).size() > 0; }, 3000))
            << "the emulator did not start";
        proxy_ = std::make_unique<FaultProxy>(seed);
        ASSERT_TRUE(proxy_->start(path("host"), path("emu"))) << proxy_->error().toStdString();
    }

    // `evmc stream` on the proxy's host end; returns at once (the test's event loop runs the proxy).
    void startStream(const char* script, QStringList extra = {})
    {
        evmc_.start(QStringLiteral(EVMC_CLI),
                    QStringList{QStringLiteral("stream"), QStringLiteral("--port"), path("host"),
                                QStringLiteral("--script"),
                                QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/") + QString::fromLatin1(script),
                                QStringLiteral("--trigger"), QStringLiteral("--log"), path("link.log")} +
                        extra);
        ASSERT_TRUE(evmc_.waitForStarted(3000));
    }

    void waitForStream(int timeout_ms = 20000)
    {
        ASSERT_TRUE(waitFor([&] { return evmc_.state() == QProcess::NotRunning; }, timeout_ms))
            << "evmc stream did not end";
        out_ = QString::fromUtf8(evmc_.readAllStandardOutput());
        err_ = QString::fromUtf8(evmc_.readAllStandardError());
        waitFor([] { return false; }, 300); // the emulator's last rows
    }

    // Emulator time of the first "running" state: the run has started.
    bool running() const
    {
        return eventTime(path("events.csv"), QStringLiteral("state"), QStringLiteral("running")) >= 0;
    }

    qint64 emulatorStartMonotonicMs() const
    {
        const QRegularExpression re(QStringLiteral("^0,clock,monotonic (\\d+)$"), QRegularExpression::MultilineOption);
        const auto m = re.match(readAll(path("events.csv")));
        return m.hasMatch() ? m.captured(1).toLongLong() : -1;
    }

    qint64 toEmulatorMs(qint64 monotonic_ms) const { return monotonic_ms - emulatorStartMonotonicMs(); }

    // When `evmc stream` decided to give up (its "error:" log line), on the emulator's clock.
    qint64 hostDecisionEmulatorMs() const
    {
        const QString log = readAll(path("link.log"));
        const auto ref = QRegularExpression(QStringLiteral("at (\\d+) ms of the monotonic clock")).match(log);
        const auto err =
            QRegularExpression(QStringLiteral("^\\s*([0-9.]+) < error:"), QRegularExpression::MultilineOption)
                .match(log);
        if (!ref.hasMatch() || !err.hasMatch()) return -1;
        return toEmulatorMs(ref.captured(1).toLongLong() + std::llround(err.captured(1).toDouble() * 1000));
    }

    // Magnets switched on (any polarity) later than t_ms on the emulator's clock.
    int magnetsSwitchedOnAfter(qint64 t_ms) const
    {
        const auto rec = readRecord(path("record.csv"));
        int n = 0;
        for (const auto& c : rec.value_or(std::vector<MagnetChange>{}))
            if (c.t_ms > t_ms && c.polarity != 0) ++n;
        return n;
    }

    int magnetsOnAtTheEnd() const
    {
        int n = 0;
        for (const auto& [key, c] :
             stateAt(readRecord(path("record.csv")).value_or(std::vector<MagnetChange>{}), 1 << 30))
            n += c.polarity != 0;
        return n;
    }

    int stallMs() const
    {
        int total = 0;
        for (const QString& line : readAll(path("events.csv")).split(QLatin1Char('\n'))) {
            const QStringList c = line.split(QLatin1Char(','));
            if (c.size() >= 3 && c[1] == QLatin1String("stall")) total += c[2].split(QLatin1Char(' ')).value(0).toInt();
        }
        return total;
    }

    // The host gave up: ABORT must have reached the transmitter, and nothing switched on after.
    void expectNothingOnAfterTheHostsDecision()
    {
        const qint64 decision = hostDecisionEmulatorMs();
        ASSERT_GE(decision, 0) << "no decision in the link log";
        const int late = magnetsSwitchedOnAfter(decision + kTransitMs + stallMs());
        EXPECT_EQ(late, 0) << late << " magnets switched on after the host decided to stop (at " << decision << " ms)";
        EXPECT_EQ(magnetsOnAtTheEnd(), 0);
        const int abort_ms = eventTime(path("events.csv"), QStringLiteral("frame"), QStringLiteral("ABORT"));
        std::printf("host decided at %lld ms (emulator clock); its ABORT arrived %s\n",
                    static_cast<long long>(decision),
                    abort_ms < 0 ? "never" : qPrintable(QStringLiteral("%1 ms later").arg(abort_ms - decision)));
    }

    QTemporaryDir dir_;
    QProcess emulator_, evmc_;
    std::unique_ptr<FaultProxy> proxy_;
    QString out_, err_;
};

LinkSchedule scheduleOf(const char* script)
{
    const auto r = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/" + script);
    EXPECT_TRUE(r.ok());
    return buildLinkSchedule(*r.script, 20);
}

} // namespace

TEST_F(LinkFaults, LostAnswersEndInAbortNoMagnetAfterTheHostGivesUp)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    ASSERT_NO_FATAL_FAILURE(startStream("four-cube-demo.json"));
    ASSERT_TRUE(waitFor([&] { return running(); }, 5000));
    waitFor([] { return false; }, 500);
    proxy_->to_host.drop = 1.0; // the transmitter hears the host, the host hears nothing
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    EXPECT_EQ(evmc_.exitCode(), 3) << out_.toStdString();
    EXPECT_TRUE(err_.contains(QStringLiteral("does not answer"))) << err_.toStdString();
    EXPECT_GE(eventTime(path("events.csv"), QStringLiteral("frame"), QStringLiteral("ABORT")), 0)
        << "the host let go without ABORT";
    EXPECT_TRUE(err_.contains(QStringLiteral("wrote ABORT 3 times"))) << err_.toStdString();
    expectNothingOnAfterTheHostsDecision();
}

TEST_F(LinkFaults, LostFramesToTheTransmitterStopItBeforeTheHostGivesUp)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    ASSERT_NO_FATAL_FAILURE(startStream("four-cube-demo.json"));
    ASSERT_TRUE(waitFor([&] { return running(); }, 5000));
    waitFor([] { return false; }, 500);
    proxy_->to_device.drop = 1.0; // nothing the host sends arrives, not even its ABORT
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    EXPECT_EQ(evmc_.exitCode(), 3);
    EXPECT_TRUE(err_.contains(QStringLiteral("does not answer"))) << err_.toStdString();
    // The host gives up after 4 x 300 ms without an answer; the transmitter's own 1 s of host
    // silence has stopped the run before that.
    const int running_ms = eventTime(path("events.csv"), QStringLiteral("state"), QStringLiteral("running"));
    int stopped_ms = -1;
    for (const QString& line : readAll(path("events.csv")).split(QLatin1Char('\n')))
        if (line.endsWith(QLatin1String(",state,idle")) && line.section(QLatin1Char(','), 0, 0).toInt() > running_ms)
            stopped_ms = line.section(QLatin1Char(','), 0, 0).toInt();
    ASSERT_GT(stopped_ms, running_ms) << "the transmitter never stopped the run";
    EXPECT_LE(stopped_ms, hostDecisionEmulatorMs()) << "the transmitter must stop by itself before the host gives up";
    expectNothingOnAfterTheHostsDecision();
}

TEST_F(LinkFaults, OnePercentCorruptedBytesAreRecoveredOrNamedNeverNoReply)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}, 13));
    proxy_->to_device.corrupt = 0.01;
    proxy_->to_host.corrupt = 0.01;
    ASSERT_NO_FATAL_FAILURE(startStream("four-cube-demo.json"));
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    std::printf("%ld bytes corrupted to the transmitter, %ld to the host; exit %d\n%s%s",
                proxy_->to_device_counts.corrupted, proxy_->to_host_counts.corrupted, evmc_.exitCode(),
                qPrintable(out_.section(QLatin1Char('\n'), -3)), qPrintable(err_));
    EXPECT_GT(proxy_->to_device_counts.corrupted + proxy_->to_host_counts.corrupted, 5)
        << "the test must corrupt something";
    EXPECT_FALSE(err_.contains(QStringLiteral("no reply"))) << err_.toStdString();
    if (evmc_.exitCode() == 0) {
        EXPECT_TRUE(out_.contains(QStringLiteral("schedule completed")));
        // Every change the script makes, once, in its slot: resends never applied twice.
        const auto want = byMagnet(expectedChanges(scheduleOf("four-cube-demo.json")));
        const auto got = byMagnet(readRecord(path("record.csv")).value_or(std::vector<MagnetChange>{}));
        ASSERT_EQ(got.size(), want.size());
        for (const auto& [key, changes] : want) {
            ASSERT_EQ(got.at(key).size(), changes.size()) << "cube " << key.first << " magnet " << key.second;
            for (size_t i = 0; i < changes.size(); ++i) EXPECT_EQ(got.at(key)[i].polarity, changes[i].polarity);
        }
    } else {
        EXPECT_EQ(evmc_.exitCode(), 3);
        EXPECT_TRUE(err_.contains(QStringLiteral("damages data"))) << err_.toStdString();
        expectNothingOnAfterTheHostsDecision();
    }
    EXPECT_TRUE(out_.contains(QStringLiteral("reported damaged by the transmitter")));
}

TEST_F(LinkFaults, AnswersLaterThanTheTimeoutStillDeliverEveryCommandOnce)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    // 2 x 200 ms = a 400 ms round trip against the host's 300 ms answer timeout.
    proxy_->to_device.delay_ms = 200;
    proxy_->to_host.delay_ms = 200;
    ASSERT_NO_FATAL_FAILURE(startStream("pivot.json"));
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    EXPECT_EQ(evmc_.exitCode(), 0) << err_.toStdString();
    EXPECT_TRUE(out_.contains(QStringLiteral("schedule completed"))) << out_.toStdString();
    const auto want = byMagnet(expectedChanges(scheduleOf("pivot.json")));
    const auto got = byMagnet(readRecord(path("record.csv")).value_or(std::vector<MagnetChange>{}));
    ASSERT_EQ(got.size(), want.size());
    for (const auto& [key, changes] : want) {
        ASSERT_EQ(got.at(key).size(), changes.size()) << "cube " << key.first << " magnet " << key.second;
        for (size_t i = 0; i < changes.size(); ++i) {
            EXPECT_EQ(got.at(key)[i].polarity, changes[i].polarity);
            EXPECT_EQ(got.at(key)[i].slot, changes[i].slot);
        }
    }
}

TEST_F(LinkFaults, AStalledTransmitterIsGivenUpOnAndDoesNotResumeWhenItWakes)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    ASSERT_NO_FATAL_FAILURE(startStream("four-cube-demo.json"));
    ASSERT_TRUE(waitFor([&] { return running(); }, 5000));
    waitFor([] { return false; }, 500);
    ::kill(static_cast<pid_t>(emulator_.processId()), SIGSTOP);
    waitFor([] { return false; }, 2000);
    const qint64 woke = toEmulatorMs(monotonicNowMs());
    ::kill(static_cast<pid_t>(emulator_.processId()), SIGCONT);
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    EXPECT_EQ(evmc_.exitCode(), 3);
    EXPECT_TRUE(err_.contains(QStringLiteral("does not answer"))) << err_.toStdString();
    expectNothingOnAfterTheHostsDecision();
    EXPECT_EQ(magnetsSwitchedOnAfter(woke), 0) << "the run resumed after the stall";
}

TEST_F(LinkFaults, AStalledTransmitterStopsTheRunItselfWhileThePatientHostWaits)
{
    // A host that would wait 10 x 300 ms: still there when the transmitter wakes, its polls
    // buffered. The transmitter must not take them for live traffic and resume.
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    SerialSettings s;
    s.path = path("host");
    LinkOptions o;
    o.retries = 10;
    TransmitterLink link(std::make_unique<SerialPort>(s), o);
    int finished = 0;
    bool completed = true;
    QString summary;
    QObject::connect(&link, &TransmitterLink::streamFinished, [&](bool ok, const QString& m) {
        ++finished;
        completed = ok;
        summary = m;
    });
    link.open();
    ASSERT_TRUE(waitFor([&] { return link.state() == TransmitterLink::State::Ready; }, 3000));
    ASSERT_TRUE(link.startStream(scheduleOf("four-cube-demo.json"), true));
    ASSERT_TRUE(waitFor([&] { return running(); }, 5000));
    waitFor([] { return false; }, 500);
    ::kill(static_cast<pid_t>(emulator_.processId()), SIGSTOP);
    waitFor([] { return false; }, 2000);
    const qint64 woke = toEmulatorMs(monotonicNowMs());
    ::kill(static_cast<pid_t>(emulator_.processId()), SIGCONT);
    ASSERT_TRUE(waitFor([&] { return finished > 0; }, 5000)) << "the stream never ended";
    waitFor([] { return false; }, 300);
    EXPECT_FALSE(completed);
    EXPECT_TRUE(summary.contains(QStringLiteral("stalled"))) << summary.toStdString();
    EXPECT_EQ(magnetsSwitchedOnAfter(woke), 0) << "the run resumed after the stall";
    EXPECT_EQ(magnetsOnAtTheEnd(), 0);
}

TEST_F(LinkFaults, ARadioThatDiesMidRunFailsTheStream)
{
    // The transmitter's radio stops confirming its sends 1.5 s in, with most of the demo to go.
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--radio-dies-after-ms"), QStringLiteral("1500")}));
    ASSERT_NO_FATAL_FAILURE(startStream("four-cube-demo.json"));
    ASSERT_NO_FATAL_FAILURE(waitForStream());
    EXPECT_EQ(evmc_.exitCode(), 3) << out_.toStdString();
    EXPECT_FALSE(out_.contains(QStringLiteral("schedule completed"))) << out_.toStdString();
    EXPECT_TRUE(err_.contains(QStringLiteral("radio failed"))) << err_.toStdString();
    EXPECT_TRUE(err_.contains(QStringLiteral("commands not sent"))) << err_.toStdString();
    const int dead = eventTime(path("events.csv"), QStringLiteral("radio-dead"));
    ASSERT_GE(dead, 0);
    EXPECT_EQ(magnetsSwitchedOnAfter(dead), 0);
    EXPECT_EQ(magnetsOnAtTheEnd(), 0) << "the cubes' watchdog switches them off";
}

TEST_F(LinkFaults, APortWithoutPermissionNamesTheDialoutGroup)
{
    // As root nothing is denied: run evmc as "nobody" then; otherwise a file of ours with no
    // permissions does it.
    QFile f(path("ttyUSB9"));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.close();
    ASSERT_TRUE(f.setPermissions(QFileDevice::Permissions()));
    QProcess evmc;
    if (::geteuid() == 0) {
        evmc.setChildProcessModifier([] {
            if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(99);
        });
    }
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("stream"), QStringLiteral("--port"), path("ttyUSB9"), QStringLiteral("--script"),
                QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/pivot.json")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    const QString err = QString::fromUtf8(evmc.readAllStandardError());
    ASSERT_NE(evmc.exitCode(), 99) << "cannot drop to the user nobody";
    EXPECT_EQ(evmc.exitCode(), 3) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("permission denied"))) << err.toStdString();
    EXPECT_TRUE(err.contains(QStringLiteral("dialout"))) << err.toStdString();
}
