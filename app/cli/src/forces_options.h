// What the `evmc forces` subcommands share (cmd_forces.cpp defines it; cmd_forces_phase.cpp uses it
// too): the model options, their parsing and range checks, number formats and the plot writer.
#pragma once

#include "evmc/cli/cli.h"
#include "evmc/physics/force_model.h"
#include "evmc/plots/plot_forces.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QString>

#include <initializer_list>
#include <vector>

namespace evmc::app::cli::forces {

QString g6(double v);  // 6 significant digits, C locale
QString g10(double v); // 10 significant digits, C locale
// "a:b:step", "a,b,c" or "a", in the option's unit times `scale`; false when it is none of them.
bool parseList(const QString& text, double scale, std::vector<double>& out);

// Every gap (current) of an option within docs/forces.md's input ranges; the message names the option.
bool gapsInRange(Context& ctx, const char* option, const std::vector<double>& gaps_m);
bool currentsInRange(Context& ctx, const char* option, const std::vector<double>& currents_A);
// No NaN or infinity reaches a file: a result that is not finite fails the command instead.
bool allFinite(Context& ctx, std::initializer_list<double> values);

// The options every subcommand shares: which coil, arrangement, method and core model.
struct ModelOptions {
    QCommandLineOption coil{QStringLiteral("coil"), Text::tr("Coil file (JSON; default: the paper's coil)"),
                            QStringLiteral("FILE")};
    QCommandLineOption arrangement{QStringLiteral("arrangement"),
                                   Text::tr("edge (side by side, as in a cube edge; default) or coaxial"),
                                   QStringLiteral("NAME"), QStringLiteral("edge")};
    QCommandLineOption method{QStringLiteral("method"),
                              Text::tr("loops (semi-analytic, default) or ampere (the paper's sum)"),
                              QStringLiteral("NAME"), QStringLiteral("loops")};
    QCommandLineOption elements{QStringLiteral("elements"),
                                Text::tr("Ampere elements per coil (default 8000, the paper's)"), QStringLiteral("N"),
                                QStringLiteral("8000")};
    QCommandLineOption filament{QStringLiteral("filament"), Text::tr("helix (default) or loops: the wire path"),
                                QStringLiteral("NAME"), QStringLiteral("helix")};
    QCommandLineOption core{QStringLiteral("core"),
                            Text::tr("mu (the paper's effective permeability; default), physical or air"),
                            QStringLiteral("NAME"), QStringLiteral("mu")};
    QCommandLineOption mu{QStringLiteral("mu"), Text::tr("Constant effective permeability (default: the coil's, 874)"),
                          QStringLiteral("VALUE")};
    QCommandLineOption fit{QStringLiteral("fit"), Text::tr("mu(I) from a fit.json written by 'evmc forces calibrate'"),
                           QStringLiteral("FILE")};
    QCommandLineOption threads{QStringLiteral("threads"), Text::tr("Threads (default: all cores)"), QStringLiteral("N"),
                               QStringLiteral("0")};
    // False: a subcommand that fixes the method and the discretization itself (phase-sweep) leaves
    // out --method, --elements and --filament.
    bool with_method = true;

    void addTo(QCommandLineParser& p) const;
};

struct Model {
    physics::CoilSpec coil;
    physics::Arrangement arrangement = physics::Arrangement::CubeEdge;
    physics::ForceModelOptions options;
};

bool parseModel(Context& ctx, const QCommandLineParser& p, const ModelOptions& o, Model& m);
// Parses `args` (after the subcommand); prints help or errors. 1: go on, 0: done (help), -1: bad.
int parse(Context& ctx, QCommandLineParser& p, const QString& name, const QStringList& args);
// Problems at any of the gaps, printed; false when there were some.
bool checkGaps(Context& ctx, const physics::ForceModel& model, const std::vector<double>& gaps_m);
// A --plot file that can be written (.png or .pdf), checked before any computation; message printed.
bool plotPathOk(Context& ctx, const QCommandLineParser& p, const QCommandLineOption& plot);
// The panels side by side, 480 px high, written atomically; false (message printed) on failure.
bool plotTo(Context& ctx, const QString& path, const QVector<plots::Panel>& panels, int width);

} // namespace evmc::app::cli::forces
