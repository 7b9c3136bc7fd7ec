// evmc stream --port PATH --script FILE [--trigger] [--log FILE] [--baud N] [--slot-ms MS]
//             [--step N] [--no-dtr] [--boot-wait S]
// Streams a script's command schedule to the transmitter, headless (the link dock's job).
#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/link/link_schedule.h"
#include "evmc/link/serial_port.h"
#include "evmc/link/transmitter_link.h"

#include "evmc/core/atomic_file.h"
#include "evmc/core/script.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <fcntl.h>
#include <unistd.h>

namespace evmc::app::cli {

namespace {

int g_signal_pipe[2] = {-1, -1};

void onInterrupt(int)
{
    const char c = 1;
    [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &c, 1);
}

} // namespace

int stream(Context& ctx)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Streams a script's timed magnet commands to the EVMC transmitter over a serial port "
                 "(or a pseudo-terminal such as evmc-txemu's). It waits for the transmitter to answer "
                 "(a Nano resets when its port opens), uploads the schedule as the transmitter's queue "
                 "allows, arms it and, with --trigger, starts it; otherwise the transmitter's button "
                 "starts it. Ctrl-C aborts: every magnet off. When the link fails (no answer, damaged "
                 "or lost bytes) it writes ABORT before closing the port. Exit code 0 when the schedule "
                 "ran to its end, 3 when the link failed or the run was stopped (aborted, the "
                 "transmitter's radio failed, or the transmitter stopped hearing the host)."));
    const QCommandLineOption port(QStringLiteral("port"), Text::tr("Serial port or pty path"), QStringLiteral("PATH"));
    const QCommandLineOption script(QStringLiteral("script"), Text::tr("Script file (.json)"), QStringLiteral("FILE"));
    const QCommandLineOption trigger(QStringLiteral("trigger"),
                                     Text::tr("Start at once instead of waiting for the button"));
    const QCommandLineOption logFile(QStringLiteral("log"),
                                     Text::tr("Write every frame sent and received, with times, to FILE"),
                                     QStringLiteral("FILE"));
    const QCommandLineOption baud(QStringLiteral("baud"), Text::tr("Baud rate (default 115200)"), QStringLiteral("N"),
                                  QStringLiteral("115200"));
    const QCommandLineOption slot(QStringLiteral("slot-ms"), Text::tr("Message slot in ms (default 20)"),
                                  QStringLiteral("MS"), QStringLiteral("20"));
    const QCommandLineOption step(QStringLiteral("step"), Text::tr("Send only maneuver N (1-based)"),
                                  QStringLiteral("N"));
    const QCommandLineOption noDtr(QStringLiteral("no-dtr"), Text::tr("Leave DTR low (no reset of a Nano on open)"));
    const QCommandLineOption bootWait(QStringLiteral("boot-wait"),
                                      Text::tr("Seconds to wait for the first answer (default 4)"), QStringLiteral("S"),
                                      QStringLiteral("4"));
    for (const auto& o : {port, script, trigger, logFile, baud, slot, step, noDtr, bootWait}) p.addOption(o);
    if (auto done = parseOptions(ctx, p, "stream")) return *done;
    if (!p.isSet(port) || !p.isSet(script) || !p.positionalArguments().isEmpty()) {
        printError(ctx, Text::tr("stream needs --port PATH and --script FILE (see 'evmc stream --help')"));
        return kExitBadInput;
    }
    bool ok = false;
    const int baudRate = p.value(baud).toInt(&ok);
    if (!ok || baudRate <= 0) {
        printError(ctx, Text::tr("--baud '%1' is not a positive number").arg(p.value(baud)));
        return kExitBadInput;
    }
    const int slotMs = p.value(slot).toInt(&ok);
    if (!ok || slotMs < protocol::kMinSlotMs || slotMs > 255) {
        printError(
            ctx,
            Text::tr("--slot-ms '%1' is not a number from %2 to 255").arg(p.value(slot)).arg(protocol::kMinSlotMs));
        return kExitBadInput;
    }
    std::optional<int> onlyStep;
    if (p.isSet(step)) {
        const int n = p.value(step).toInt(&ok);
        if (!ok || n < 1) {
            printError(ctx, Text::tr("--step '%1' is not a step number (1, 2, ...)").arg(p.value(step)));
            return kExitBadInput;
        }
        onlyStep = n - 1;
    }
    const double bootWaitS = p.value(bootWait).toDouble(&ok);
    if (!ok || bootWaitS <= 0 || bootWaitS > 60) {
        printError(ctx, Text::tr("--boot-wait '%1' is not a number of seconds up to 60").arg(p.value(bootWait)));
        return kExitBadInput;
    }

    const QString scriptPath = p.value(script);
    const core::LoadResult loaded = core::loadFile(scriptPath.toStdString());
    for (const auto& d : loaded.errors) ctx.err << translated(d) << "\n";
    if (!loaded.ok()) {
        printError(
            ctx, Text::tr("%n error(s) in %1", "", static_cast<int>(core::errorCount(loaded.errors))).arg(scriptPath));
        return kExitBadInput;
    }
    const link::LinkSchedule schedule = link::buildLinkSchedule(*loaded.script, slotMs, onlyStep);
    if (!schedule.ok()) {
        for (const QString& e : schedule.errors) printError(ctx, Text::tr("%1: %2").arg(scriptPath, e));
        return kExitBadInput;
    }
    if (schedule.entries.empty()) {
        printError(ctx, Text::tr("%1: the script has no magnet commands to send").arg(scriptPath));
        return kExitBadInput;
    }

    // The log goes to a temporary file beside its name as the run goes and replaces an old log only
    // at the end, complete: a full or read-only disk never leaves a cut log in place of the old one.
    std::unique_ptr<core::AtomicFileWriter> log;
    bool logFailureShown = false;
    auto showLogFailure = [&] {
        if (logFailureShown || !log || !log->failure()) return;
        logFailureShown = true;
        printError(ctx, translated(*log->failure()));
    };
    if (p.isSet(logFile)) {
        log = std::make_unique<core::AtomicFileWriter>(p.value(logFile).toStdString());
        if (log->failure()) {
            showLogFailure();
            return kExitFailure;
        }
    }
    QString lastError;

    link::SerialSettings settings;
    settings.path = p.value(port);
    settings.baud = baudRate;
    settings.dtr = !p.isSet(noDtr);
    link::LinkOptions options;
    options.boot_wait_ms = static_cast<int>(bootWaitS * 1000);
    link::TransmitterLink tx(std::make_unique<link::SerialPort>(settings), options);

    auto writeLog = [&](const QString& line) {
        if (!log) return;
        const QByteArray bytes = line.toUtf8();
        // A log that cannot be written does not stop the magnets' run; the exit code reports it.
        if (!log->write(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())))) showLogFailure();
    };
    writeLog(QStringLiteral("# times in s from the link's start, at %1 ms of the monotonic clock\n")
                 .arg(tx.clockReferenceMs()));
    QEventLoop loop;
    int code = kExitFailure;
    bool interrupted = false;
    QObject::connect(&tx, &link::TransmitterLink::logged, &tx, [&](qint64 ms, bool outgoing, const QString& text) {
        writeLog(QStringLiteral("%1 %2 %3\n")
                     .arg(static_cast<double>(ms) / 1000.0, 9, 'f', 3)
                     .arg(outgoing ? QStringLiteral(">") : QStringLiteral("<"), text));
    });
    QObject::connect(&tx, &link::TransmitterLink::errorOccurred, &tx, [&](const QString& m) {
        printError(ctx, m);
        lastError = m;
        if (tx.state() == link::TransmitterLink::State::Failed) loop.exit(kExitFailure);
    });
    QObject::connect(&tx, &link::TransmitterLink::ready, &tx, [&] {
        ctx.out << Text::tr("Transmitter on %1 answered; sending %2 commands in %3 slots of %4 ms (%5 s).")
                       .arg(settings.path)
                       .arg(schedule.entries.size())
                       .arg(schedule.total_slots)
                       .arg(slotMs)
                       .arg(schedule.total_slots * slotMs / 1000.0, 0, 'f', 2)
                << "\n";
        ctx.out.flush();
        if (!tx.startStream(schedule, p.isSet(trigger))) {
            loop.exit(kExitFailure);
            return;
        }
        if (!p.isSet(trigger)) {
            ctx.out << Text::tr("Armed: press the transmitter's trigger button to start.") << "\n";
            ctx.out.flush();
        }
    });
    int lastReportedSlot = -1000;
    QObject::connect(&tx, &link::TransmitterLink::progress, &tx, [&](int sent, int total, int s, int totalSlots) {
        // About twice a second at 20 ms slots: enough to follow, not a flood.
        if (s - lastReportedSlot < 25 && s < totalSlots) return;
        lastReportedSlot = s;
        ctx.out << Text::tr("slot %1 of %2, %3 of %4 commands uploaded").arg(s).arg(totalSlots).arg(sent).arg(total)
                << "\n";
        ctx.out.flush();
    });
    QObject::connect(&tx, &link::TransmitterLink::streamFinished, &tx, [&](bool completed, const QString& summary) {
        if (completed)
            ctx.out << summary << "\n";
        else if (summary != lastError)
            printError(ctx, summary); // not twice when the link failed
        code = completed && !interrupted ? kExitOk : kExitFailure;
        loop.exit(code);
    });

    // Ctrl-C: abort (all off at once), then leave. A second Ctrl-C leaves at once.
    std::unique_ptr<QSocketNotifier> notifier;
    struct sigaction old_int {
    }, old_term{};
    if (::pipe(g_signal_pipe) == 0) {
        ::fcntl(g_signal_pipe[1], F_SETFL, O_NONBLOCK);
        struct sigaction sa {};
        sa.sa_handler = onInterrupt;
        sigemptyset(&sa.sa_mask);
        ::sigaction(SIGINT, &sa, &old_int);
        ::sigaction(SIGTERM, &sa, &old_term);
        notifier = std::make_unique<QSocketNotifier>(g_signal_pipe[0], QSocketNotifier::Read);
        QObject::connect(notifier.get(), &QSocketNotifier::activated, &tx, [&] {
            char c;
            [[maybe_unused]] const ssize_t n = ::read(g_signal_pipe[0], &c, 1);
            if (interrupted || tx.state() != link::TransmitterLink::State::Streaming) {
                loop.exit(kExitFailure);
                return;
            }
            interrupted = true;
            printError(ctx, Text::tr("interrupted: aborting, every magnet off"));
            tx.abort();
            QTimer::singleShot(1000, &loop, [&] { loop.exit(kExitFailure); });
        });
    }

    tx.open();
    if (tx.state() != link::TransmitterLink::State::Failed) code = loop.exec();
    tx.close();
    if (notifier) {
        notifier.reset();
        ::sigaction(SIGINT, &old_int, nullptr);
        ::sigaction(SIGTERM, &old_term, nullptr);
        ::close(g_signal_pipe[0]);
        ::close(g_signal_pipe[1]);
    }
    const link::LinkStats& st = tx.stats();
    if (st.aborts_before_letting_go > 0)
        printError(
            ctx, Text::tr("wrote ABORT %1 times before closing the port (unconfirmed; without the host the transmitter "
                          "stops a run by itself after 1 s)")
                     .arg(st.aborts_before_letting_go));
    ctx.out
        << Text::tr(
               "Link: %1 frames sent, %2 sent again (%3 reported damaged by the transmitter, %4 unanswered), %5 acks, "
               "%6 naks, %7 damaged answers received, last round trip %8 ms.")
               .arg(st.frames_sent)
               .arg(st.retransmissions)
               .arg(st.resent_damaged)
               .arg(st.resent_unanswered)
               .arg(st.acks)
               .arg(st.naks)
               .arg(st.bad_frames_received)
               .arg(st.last_round_trip_ms, 0, 'f', 0)
        << "\n";
    if (log) {
        log->commit();
        showLogFailure();
        if (log->failure()) code = kExitFailure;
    }
    return code;
}

} // namespace evmc::app::cli
