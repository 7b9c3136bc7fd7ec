// The headless command-line mode of evmc: `evmc <command> [options]`.
#pragma once

#include "evmc/core/script.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <QTextStream>

#include <optional>

namespace evmc::app::cli {

// Translation context of the command-line texts.
class Text {
    Q_DECLARE_TR_FUNCTIONS(evmc::app::cli::Text)
};

// Exit codes, documented in the README.
enum ExitCode : int {
    kExitOk = 0,
    kExitIllegalManeuver = 1, // a script step is illegal under the motion rules
    kExitBadInput = 2,        // bad arguments, unreadable or invalid files
    kExitFailure = 3          // an operation failed at run time (I/O, link, ...)
};

struct Context {
    QStringList args; // the arguments after the command name
    QTextStream& out;
    QTextStream& err;
};

// What a command needs from Qt. Core: a QCoreApplication (no platform plugin at all). Widgets: a
// QApplication on the offscreen platform (plots drawn to files). Display: a QApplication on the
// real platform, for the OpenGL renderer (fails with a message when there is no display).
enum class Needs { Core, Widgets, Display };

struct Command {
    const char* name;
    const char* summary; // English; translated in Text's context
    int (*run)(Context&);
    Needs needs = Needs::Core;
};

// The command named by arguments[1], or nullptr.
const Command* findCommand(const QStringList& arguments);

// True when argv names a subcommand (or --help / --version), so no window is needed.
bool isCommandLine(const QStringList& arguments);
// Runs the command named in arguments[1]; returns the exit code.
int run(const QStringList& arguments);

// Helpers shared by the commands.
// Parses ctx.args with `parser` (which gets --help added). Returns the exit code to return at once
// (help printed: 0; bad options: 2, with the message), or nullopt to go on.
std::optional<int> parseOptions(Context& ctx, QCommandLineParser& parser, const char* command);
// The parser's help with the usage line naming the command as one types it ("evmc simulate"), not
// the program's path as started.
QString commandHelp(const QCommandLineParser& parser, const QString& command);
void printError(Context& ctx, const QString& message); // "evmc: <message>"
bool wantsHelp(const Context& ctx);
// Loads a script or shape file (JSON or CSV); prints every error with its location and returns
// false when the file cannot be used.
bool loadScript(Context& ctx, const QString& path, core::Script& script);
// Writes a whole file through saveFile (gui/model/save_file.h) (the old file stays byte-identical on any
// failure); prints why it failed. Callers return kExitFailure when it does.
bool writeFile(Context& ctx, const QString& path, const QByteArray& bytes);

// Command implementations (one file each).
int runScript(Context&);
int check(Context&);
int encode(Context&);
int decode(Context&);
int render(Context&);          // cmd_render.cpp
int benchRender(Context&);     // cmd_render.cpp
int stream(Context&);          // cmd_stream.cpp
int exportCommands(Context&);  // cmd_export.cpp
int forcesCommand(Context&);   // cmd_forces.cpp
int coilCommand(Context&);     // cmd_coil.cpp
int simulateCommand(Context&); // cmd_simulate.cpp
int plan(Context&);            // cmd_plan.cpp

} // namespace evmc::app::cli
