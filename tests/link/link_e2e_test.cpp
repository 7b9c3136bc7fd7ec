// End to end: the app's TransmitterLink on a real QSerialPort, a socat pty pair, and evmc-txemu
// (the transmitter and cube firmware logic). The recorded magnet states over time must equal the
// script's assignments; abort, a dying peer and a dying radio must switch everything off.
#include "../ci_requirement.h"
#include "wait_for.h"
#include "timeline.h"

#include "evmc/link/link_schedule.h"
#include "evmc/link/serial_port.h"
#include "evmc/link/transmitter_link.h"

#include "evmc/core/script.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QEventLoop>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

#include <gtest/gtest.h>

#include <sys/resource.h>

using namespace evmc;
using namespace evmc::app::link;
using namespace evmc::test;

namespace {

int argc_ = 1;
char arg0_[] = "link_e2e_tests";
char* argv_[] = {arg0_, nullptr};

// Runs the event loop (sleeping between events, so CPU measurements see only the code under
// test) until cond() holds or the time is up.
using evmc::test::waitFor;

double cpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// The emulator's reported lateness (events "stall", "N ms late"), summed.
int totalStallMs(const QString& events)
{
    QFile f(events);
    int total = 0;
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return 0;
    while (!f.atEnd()) {
        const QList<QByteArray> c = f.readLine().split(',');
        if (c.size() >= 3 && c[1] == "stall") total += c[2].split(' ').value(0).toInt();
    }
    return total;
}

LinkSchedule scheduleOf(const char* script)
{
    const auto r = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/" + script);
    EXPECT_TRUE(r.ok());
    return buildLinkSchedule(*r.script, 20);
}

class EndToEnd : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        if (!QCoreApplication::instance()) new QCoreApplication(argc_, argv_);
    }

    void SetUp() override
    {
        socat_path_ = QStandardPaths::findExecutable(QStringLiteral("socat"));
        // A declared dependency of the tests: missing, the tests fail rather than pass unseen.
        ASSERT_FALSE(socat_path_.isEmpty()) << "socat is not installed (Debian package socat)";
        ASSERT_TRUE(dir_.isValid());
    }

    void TearDown() override
    {
        if (HasFailure()) { // the emulator's view, to tell a slow machine from a wrong one
            QFile f(path("events.csv"));
            if (f.open(QIODevice::ReadOnly)) std::printf("emulator events:\n%s\n", f.readAll().constData());
            QFile r(path("record.csv"));
            if (r.open(QIODevice::ReadOnly)) std::printf("magnet record:\n%s\n", r.readAll().constData());
        }
        for (QProcess* p : {&emulator_, &socat_, &sim_}) {
            if (p->state() == QProcess::NotRunning) continue;
            p->terminate();
            if (!p->waitForFinished(2000)) p->kill();
            p->waitForFinished(1000);
        }
    }

    QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

    // The recorded magnet changes against the schedule's, magnet by magnet, timed from the
    // transmitter's switch to running.
    void checkTimeline(const LinkSchedule& s)
    {
        const int trigger_ms = eventTime(path("events.csv"), QStringLiteral("state"), QStringLiteral("running"));
        ASSERT_GE(trigger_ms, 0);
        const auto recorded = readRecord(path("record.csv"));
        ASSERT_TRUE(recorded.has_value());
        const int stall_ms = totalStallMs(path("events.csv"));
        if (stall_ms > 0) std::printf("the emulator reported %d ms of stalls\n", stall_ms);
        const auto want = byMagnet(expectedChanges(s));
        const auto got = byMagnet(*recorded);
        ASSERT_FALSE(want.empty());
        ASSERT_EQ(got.size(), want.size()) << "the same magnets switch";
        int compared = 0;
        for (const auto& [key, changes] : want) {
            ASSERT_TRUE(got.count(key)) << "cube " << key.first << " magnet " << key.second << " never switched";
            const auto& rec = got.at(key);
            ASSERT_EQ(rec.size(), changes.size()) << "cube " << key.first << " magnet " << key.second;
            for (size_t i = 0; i < changes.size(); ++i) {
                EXPECT_EQ(rec[i].polarity, changes[i].polarity);
                EXPECT_EQ(rec[i].duty, changes[i].duty);
                // In exactly its message slot, when the emulator records slots (the real image in
                // simavr does not; its clock is simulated and cannot stall).
                if (rec[i].slot >= 0) {
                    EXPECT_EQ(rec[i].slot, changes[i].slot)
                        << "cube " << key.first << " magnet " << key.second << " change " << i;
                }
                // Within one message slot (20 ms) of the schedule's time plus 10 ms of pty and
                // scheduler jitter, plus any time the emulator reported being descheduled.
                EXPECT_NEAR(rec[i].t_ms - trigger_ms, changes[i].t_ms, 30 + stall_ms)
                    << "cube " << key.first << " magnet " << key.second << " change " << i;
                ++compared;
            }
        }
        EXPECT_GE(compared, 10) << "the comparison must cover a real schedule";
        // Everything ends off.
        for (const auto& [key, c] : stateAt(*recorded, 1 << 30))
            EXPECT_EQ(c.polarity, 0) << "cube " << key.first << " magnet " << key.second;
    }

    // socat pty pair, then the emulator on one end.
    void startRig(QStringList emulator_args = {})
    {
        socat_.start(socat_path_, {QStringLiteral("pty,raw,echo=0,link=") + path("host"),
                                   QStringLiteral("pty,raw,echo=0,link=") + path("emu")});
        ASSERT_TRUE(socat_.waitForStarted(2000));
        ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(path("host")) && QFileInfo::exists(path("emu")); }, 3000))
            << "socat made no ptys";
        emulator_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        emulator_.start(QStringLiteral(EVMC_TXEMU),
                        QStringList{QStringLiteral("--port"), path("emu"), QStringLiteral("--cubes"),
                                    QStringLiteral("8"), QStringLiteral("--record"), path("record.csv"),
                                    QStringLiteral("--events"), path("events.csv")} +
                            emulator_args);
        ASSERT_TRUE(emulator_.waitForStarted(2000));
        ASSERT_TRUE(waitFor([&] { return QFileInfo(path("events.csv")).size() > 0; }, 3000))
            << "the emulator did not start";
    }

    std::unique_ptr<TransmitterLink> connectLink()
    {
        SerialSettings s;
        s.path = path("host");
        s.dtr = true; // refused on a pty: must only be a notice
        auto link = std::make_unique<TransmitterLink>(std::make_unique<SerialPort>(s));
        QObject::connect(link.get(), &TransmitterLink::errorOccurred, [this](const QString& m) {
            errors_ << m;
            error_at_ms_ = clock_.elapsed();
        });
        QObject::connect(link.get(), &TransmitterLink::streamFinished, [this](bool ok, const QString&) {
            ++finished_;
            completed_ = ok;
        });
        clock_.start();
        link->open();
        EXPECT_TRUE(waitFor([&] { return link->state() == TransmitterLink::State::Ready; }, 3000))
            << errors_.join("; ").toStdString();
        return link;
    }

    QString socat_path_;
    QTemporaryDir dir_;
    QProcess socat_, emulator_, sim_;
    QStringList errors_;
    QElapsedTimer clock_;
    qint64 error_at_ms_ = -1;
    int finished_ = 0;
    bool completed_ = false;
};

// The command-line checks that need no pty.
class CommandLine : public EndToEnd {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
};

} // namespace

TEST_F(EndToEnd, RecordedMagnetStatesEqualTheScriptsAssignments)
{
    // The watchdog is not under test here: a long one keeps a starved emulator (a loaded machine)
    // from switching magnets off early.
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    auto link = connectLink();
    ASSERT_EQ(link->state(), TransmitterLink::State::Ready);
    const LinkSchedule s = scheduleOf("four-cube-demo.json");
    ASSERT_TRUE(s.ok());
    ASSERT_TRUE(link->startStream(s, true));
    ASSERT_TRUE(waitFor([&] { return finished_ > 0; }, 15000));
    EXPECT_TRUE(completed_);
    EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
    waitFor([] { return false; }, 100);

    checkTimeline(s);
}

TEST_F(EndToEnd, AbortMidStreamTurnsEveryMagnetOffWithinOneSlot)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    auto link = connectLink();
    const LinkSchedule s = scheduleOf("pivot.json");
    ASSERT_TRUE(link->startStream(s, true));
    waitFor([] { return false; }, 600); // in the Travel phase: hinge magnets on
    link->abort();
    ASSERT_TRUE(waitFor([&] { return finished_ > 0; }, 2000));
    EXPECT_FALSE(completed_);
    waitFor([] { return false; }, 100);

    const int abort_ms = eventTime(path("events.csv"), QStringLiteral("frame"), QStringLiteral("ABORT"));
    ASSERT_GE(abort_ms, 0);
    const auto recorded = readRecord(path("record.csv"));
    ASSERT_TRUE(recorded.has_value());
    int on_at_abort = 0;
    // Just before the abort arrived (its all-off can land in the same millisecond).
    for (const auto& [key, c] : stateAt(*recorded, abort_ms - 1)) on_at_abort += c.polarity != 0;
    ASSERT_GT(on_at_abort, 0) << "nothing was on when the abort came: the test would prove nothing";
    int last_off_ms = -1;
    for (const auto& c : *recorded)
        if (c.t_ms >= abort_ms) {
            EXPECT_EQ(c.polarity, 0) << "a magnet switched on after the abort";
            last_off_ms = std::max(last_off_ms, c.t_ms);
        }
    for (const auto& [key, c] : stateAt(*recorded, 1 << 30)) EXPECT_EQ(c.polarity, 0);
    // Within one 20 ms message slot, plus any time the emulator reported being descheduled.
    const int stall_ms = totalStallMs(path("events.csv"));
    EXPECT_LE(last_off_ms - abort_ms, 20 + 2 + stall_ms) << "all off within one 20 ms message slot";
    std::printf("abort: %d magnets on, all off %d ms after the abort frame arrived\n", on_at_abort,
                last_off_ms - abort_ms);
}

TEST_F(EndToEnd, KillingThePtyPeerIsDetectedWithinOneSecondWithoutBusyLoop)
{
    ASSERT_NO_FATAL_FAILURE(startRig());
    auto link = connectLink();
    const LinkSchedule s = scheduleOf("four-cube-demo.json");
    ASSERT_TRUE(link->startStream(s, true));
    waitFor([] { return false; }, 800);
    ASSERT_EQ(link->state(), TransmitterLink::State::Streaming);
    const double cpu0 = cpuSeconds();
    const qint64 killed_at = clock_.elapsed();
    socat_.kill(); // SIGKILL: the pty pair vanishes under both ends
    ASSERT_TRUE(waitFor([&] { return !errors_.isEmpty(); }, 2000)) << "the dead peer was never noticed";
    const qint64 detected_ms = error_at_ms_ - killed_at;
    const qint64 bytes_at_error = link->stats().bytes_sent;
    const int frames_at_error = link->stats().frames_sent;
    waitFor([] { return false; }, 1000); // idle for a second: no spinning, nothing sent
    const double cpu_s = cpuSeconds() - cpu0;
    std::printf("peer killed: \"%s\" after %lld ms; CPU %.3f s over the %.2f s after the kill\n",
                qPrintable(errors_.value(0)), static_cast<long long>(detected_ms), cpu_s,
                static_cast<double>(clock_.elapsed() - killed_at) / 1000.0);
    EXPECT_LE(detected_ms, 1000);
    EXPECT_EQ(errors_.size(), 1) << errors_.join("; ").toStdString();
    EXPECT_EQ(link->state(), TransmitterLink::State::Failed);
    EXPECT_FALSE(link->port().isOpen());
    EXPECT_EQ(link->stats().bytes_sent, bytes_at_error);
    EXPECT_EQ(link->stats().frames_sent, frames_at_error);
    EXPECT_EQ(finished_, 1);
    EXPECT_LT(cpu_s, 0.25) << "a busy loop after the hang-up";
}

TEST_F(EndToEnd, CubeWatchdogSwitchesEverythingOffWhenTheRadioDies)
{
    // The stream starts about 0.2 s after the emulator; the pivot's hinge magnets are on from the
    // trigger for 1.5 s, so at 1.0 s the radio dies with magnets on.
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--radio-unheard-after-ms"), QStringLiteral("1000")}));
    auto link = connectLink();
    ASSERT_TRUE(link->startStream(scheduleOf("pivot.json"), true));
    waitFor([] { return false; }, 1600);
    const int dead_ms = eventTime(path("events.csv"), QStringLiteral("radio-dead"));
    ASSERT_GE(dead_ms, 0);
    const auto recorded = readRecord(path("record.csv"));
    ASSERT_TRUE(recorded.has_value());
    int on = 0;
    for (const auto& [key, c] : stateAt(*recorded, dead_ms)) on += c.polarity != 0;
    ASSERT_GT(on, 0);
    const int trip1 = eventTime(path("events.csv"), QStringLiteral("watchdog"), QStringLiteral("cube 1"));
    const int trip2 = eventTime(path("events.csv"), QStringLiteral("watchdog"), QStringLiteral("cube 2"));
    ASSERT_GE(trip1, 0);
    ASSERT_GE(trip2, 0);
    // 200 ms after the last payload heard (which came at most one slot before the radio died).
    // The last payload heard came up to one slot (plus jitter) before the first one lost.
    EXPECT_GE(trip1 - dead_ms, 200 - 20 - 15);
    EXPECT_LE(trip1 - dead_ms, 200 + 15);
    for (const auto& [key, c] : stateAt(*recorded, trip2))
        EXPECT_EQ(c.polarity, 0) << "cube " << key.first << " magnet " << key.second;
}

// The same rig driven by the command line: `evmc stream` to the end, its log, and its exit codes.
TEST_F(EndToEnd, EvmcStreamRunsAScriptToTheEndAndLogsIt)
{
    ASSERT_NO_FATAL_FAILURE(startRig({QStringLiteral("--watchdog-ms"), QStringLiteral("5000")}));
    QProcess evmc;
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("stream"), QStringLiteral("--port"), path("host"), QStringLiteral("--script"),
                QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/pivot.json"), QStringLiteral("--trigger"),
                QStringLiteral("--log"), path("link.log")});
    ASSERT_TRUE(evmc.waitForFinished(15000));
    const QString out = QString::fromUtf8(evmc.readAllStandardOutput());
    EXPECT_EQ(evmc.exitCode(), 0) << out.toStdString() << evmc.readAllStandardError().toStdString();
    EXPECT_TRUE(out.contains(QStringLiteral("schedule completed"))) << out.toStdString();
    QFile log(path("link.log"));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    const QByteArray text = log.readAll();
    EXPECT_TRUE(text.contains("> TRIGGER seq"));
    EXPECT_TRUE(text.contains("< ACK seq"));
    // The magnets did what the script says.
    waitFor([] { return false; }, 100);
    const auto recorded = readRecord(path("record.csv"));
    ASSERT_TRUE(recorded.has_value());
    const auto want = byMagnet(expectedChanges(scheduleOf("pivot.json")));
    const auto got = byMagnet(*recorded);
    ASSERT_EQ(got.size(), want.size());
    for (const auto& [key, changes] : want) {
        ASSERT_EQ(got.at(key).size(), changes.size());
        for (size_t i = 0; i < changes.size(); ++i) EXPECT_EQ(got.at(key)[i].polarity, changes[i].polarity);
    }
}

TEST_F(CommandLine, EvmcStreamReportsAMissingPortAndBadArgumentsWithExitCodes)
{
    QProcess evmc;
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("stream"), QStringLiteral("--port"), path("nothing-here"), QStringLiteral("--script"),
                QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/pivot.json")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    EXPECT_EQ(evmc.exitCode(), 3);
    const QString err = QString::fromUtf8(evmc.readAllStandardError());
    EXPECT_TRUE(err.contains(path("nothing-here"))) << err.toStdString();
    EXPECT_EQ(err.count(QStringLiteral("evmc:")), 1) << "one error, not a flood: " << err.toStdString();
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("stream"), QStringLiteral("--script"), QStringLiteral("x.json")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    EXPECT_EQ(evmc.exitCode(), 2);
    evmc.start(QStringLiteral(EVMC_CLI), {QStringLiteral("stream"), QStringLiteral("--port"), path("host"),
                                          QStringLiteral("--script"), path("missing.json")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    EXPECT_EQ(evmc.exitCode(), 2);
}

TEST_F(CommandLine, ExportCommandsWritesEveryScheduledCommand)
{
    const LinkSchedule s = scheduleOf("four-cube-demo.json");
    QProcess evmc;
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("export-commands"),
                QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/four-cube-demo.json"), QStringLiteral("--format"),
                QStringLiteral("csv"), QStringLiteral("--output"), path("s.csv")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    ASSERT_EQ(evmc.exitCode(), 0) << evmc.readAllStandardError().toStdString();
    QFile f(path("s.csv"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly | QIODevice::Text));
    const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
    ASSERT_EQ(lines.size(), static_cast<qsizetype>(s.entries.size()) + 1);
    EXPECT_EQ(lines[0], "slot,time_ms,step,phase,release,cube,magnet,polarity,duty,word,word_hex");
    for (size_t i = 0; i < s.entries.size(); ++i) {
        const QList<QByteArray> c = lines[static_cast<qsizetype>(i) + 1].split(',');
        ASSERT_EQ(c.size(), 11);
        EXPECT_EQ(c[0].toInt(), s.entries[i].slot);
        EXPECT_EQ(c[9].toInt(), s.entries[i].word);
    }
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("export-commands"), QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/pivot.json"),
                QStringLiteral("--format"), QStringLiteral("c-header")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    ASSERT_EQ(evmc.exitCode(), 0);
    const QByteArray header = evmc.readAllStandardOutput();
    EXPECT_TRUE(header.contains("#define EVMC_SCHEDULE_COUNT 12"));
    EXPECT_EQ(header.count("    {"), 12);
    evmc.start(QStringLiteral(EVMC_CLI),
               {QStringLiteral("export-commands"), QStringLiteral(EVMC_SOURCE_DIR "/resources/scripts/pivot.json"),
                QStringLiteral("--format"), QStringLiteral("xml")});
    ASSERT_TRUE(evmc.waitForFinished(10000));
    EXPECT_EQ(evmc.exitCode(), 2);
}

#ifdef EVMC_TXSIM
// Stretch: the real transmitter image (avr-gcc, Arduino core) in simavr, its UART on a pty, its
// radio modelled on the simulated SPI bus; the cubes emulated from CubeController, or, in the
// second test, the real cube images in simavr too, their SX1509s modelled on the simulated I2C.
class Simavr : public EndToEnd {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    void run(const char* script, int cubes, bool cube_images)
    {
        QStringList args{QStringLiteral(EVMC_TX_ELF), QStringLiteral("--link"),   path("host"),
                         QStringLiteral("--cubes"),   QString::number(cubes),     QStringLiteral("--record"),
                         path("record.csv"),          QStringLiteral("--events"), path("events.csv")};
        if (cube_images) args << QStringLiteral("--cube-elf") << QStringLiteral(EVMC_CUBE_ELF);
        sim_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        sim_.start(QStringLiteral(EVMC_TXSIM), args);
        ASSERT_TRUE(sim_.waitForStarted(2000));
        ASSERT_TRUE(waitFor([&] { return QFileInfo::exists(path("host")); }, 3000)) << "evmc-txsim made no pty";
        auto link = connectLink();
        ASSERT_EQ(link->state(), TransmitterLink::State::Ready);
        const LinkSchedule s = scheduleOf(script);
        ASSERT_TRUE(link->startStream(s, true));
        ASSERT_TRUE(waitFor([&] { return finished_ > 0; }, 20000));
        EXPECT_TRUE(completed_);
        EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
        waitFor([] { return false; }, 100);
        checkTimeline(s);
    }
};

TEST_F(Simavr, TransmitterImagePassesTheSameTest) { run("four-cube-demo.json", 8, false); }

TEST_F(Simavr, TransmitterAndCubeImagesTogether) { run("pivot.json", 2, true); }
#endif
