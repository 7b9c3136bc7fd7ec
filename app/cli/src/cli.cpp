#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/model/save_file.h"

#include <QCoreApplication>

#include <cstdio>
#include <iterator>

namespace evmc::app::cli {

namespace {

// Every subcommand; keep sorted by name. Other features add their line here.
const Command kCommands[] = {
    {"bench-render",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Time the 3D renderer on N cubes and print milliseconds per frame"),
     benchRender, Needs::Display},
    {"check", QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Validate a shape or script file and report every error"),
     check},
    {"coil",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text",
                       "Show an electromagnet coil's resistance, wire length, mass, power and time constant"),
     coilCommand},
    {"decode", QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Decode a 16-bit command word"), decode},
    {"encode", QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Encode a magnet command as a 16-bit word"), encode},
    {"export-commands",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Write a script's timed command schedule as a C header or CSV"),
     exportCommands},
    {"forces",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text",
                       "Electromagnet forces: sweep, calibrate, convergence, phase-sweep, table, synthesize"),
     forcesCommand, Needs::Widgets},
    {"plan",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text",
                       "Plan maneuvers from a start shape to a target shape (or a SpOC-3 problem)"),
     plan},
    {"render", QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Render a configuration to an image with the 3D renderer"),
     render, Needs::Display},
    {"run-script",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Replay a script and print every maneuver's magnet assignments"),
     runScript},
    {"simulate",
     QT_TRANSLATE_NOOP("evmc::app::cli::Text",
                       "Simulate a script's maneuvers physically (ODE, magnet forces) and report the outcome"),
     simulateCommand, Needs::Widgets},
    {"stream", QT_TRANSLATE_NOOP("evmc::app::cli::Text", "Stream a script to the transmitter over a serial port"),
     stream},
};

void printUsage(QTextStream& out)
{
    out << Text::tr("Usage: evmc [command] [options]") << "\n\n"
        << Text::tr("Without a command, evmc opens the main window.") << "\n\n"
        << Text::tr("Commands:") << "\n";
    for (const Command& c : kCommands)
        out << "  " << QString::fromLatin1(c.name).leftJustified(16) << Text::tr(c.summary) << "\n";
    out << "\n"
        << Text::tr("Run 'evmc <command> --help' for a command's options.") << "\n"
        << Text::tr("Exit codes: 0 success, 1 illegal maneuver, 2 bad input, 3 run-time failure.") << "\n";
}

} // namespace

const Command* findCommand(const QStringList& arguments)
{
    const QString name = arguments.value(1);
    for (const Command& c : kCommands)
        if (name == QLatin1String(c.name)) return &c;
    return nullptr;
}

bool isCommandLine(const QStringList& a)
{
    if (a.size() < 2) return false;
    const QString& first = a.at(1);
    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("--version"))
        return true;
    return !first.startsWith(QLatin1Char('-'));
}

void printError(Context& ctx, const QString& message)
{
    ctx.err << "evmc: " << message << "\n";
    ctx.err.flush();
}

std::optional<int> parseOptions(Context& ctx, QCommandLineParser& parser, const char* command)
{
    parser.addHelpOption();
    if (!parser.parse(QStringList{QStringLiteral("evmc ") + QLatin1String(command)} + ctx.args)) {
        printError(ctx, parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        ctx.out << commandHelp(parser, QStringLiteral("evmc ") + QLatin1String(command));
        return kExitOk;
    }
    return std::nullopt;
}

QString commandHelp(const QCommandLineParser& parser, const QString& command)
{
    QString help = parser.helpText();
    // Qt names the program by argv[0] (e.g. build/bin/evmc) on the first line.
    const QString program = QCoreApplication::arguments().value(0);
    const int at = program.isEmpty() ? -1 : int(help.indexOf(program));
    if (at >= 0 && at < help.indexOf(QLatin1Char('\n'))) help.replace(at, program.size(), command);
    return help;
}

bool loadScript(Context& ctx, const QString& path, core::Script& script)
{
    const core::LoadResult r = core::loadFile(path.toStdString());
    for (const auto& d : r.errors) ctx.err << translated(d) << "\n";
    if (!r.ok()) {
        printError(ctx, Text::tr("%n error(s) in %1", "", static_cast<int>(core::errorCount(r.errors))).arg(path));
        return false;
    }
    script = *r.script;
    return true;
}

bool writeFile(Context& ctx, const QString& path, const QByteArray& bytes)
{
    const QString error = saveFile(path, bytes);
    if (!error.isEmpty()) printError(ctx, error);
    return error.isEmpty();
}

bool wantsHelp(const Context& ctx)
{
    return ctx.args.contains(QStringLiteral("--help")) || ctx.args.contains(QStringLiteral("-h"));
}

int run(const QStringList& arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const QString name = arguments.value(1);
    if (name == QLatin1String("--help") || name == QLatin1String("-h") || name == QLatin1String("help")) {
        printUsage(out);
        return kExitOk;
    }
    if (name == QLatin1String("--version")) {
        out << "evmc " << QCoreApplication::applicationVersion() << "\n";
        return kExitOk;
    }
    for (const Command& c : kCommands) {
        if (name == QLatin1String(c.name)) {
            Context ctx{arguments.mid(2), out, err};
            const int code = c.run(ctx);
            out.flush();
            err.flush();
            return code;
        }
    }
    err << "evmc: " << Text::tr("unknown command '%1'").arg(name) << "\n";
    printUsage(err);
    return kExitBadInput;
}

} // namespace evmc::app::cli
