// evmc coil info [--coil FILE] [--voltage V]
#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/physics/coil.h"
#include "evmc/physics/coil_file.h"
#include "evmc/physics/core_model.h"

#include <QCommandLineParser>

namespace evmc::app::cli {

namespace {

QString num(double v, int precision = 4) { return QString::number(v, 'g', precision); }

} // namespace

// Loads --coil FILE (or the paper's coil); false after printing every error.
bool loadCoilOption(Context& ctx, const QString& path, physics::CoilSpec& coil)
{
    if (path.isEmpty()) {
        coil = physics::CoilSpec{};
        return true;
    }
    const physics::CoilFile f = physics::loadCoilFile(path.toStdString());
    for (const auto& d : f.errors) ctx.err << translated(d) << "\n";
    if (!f.coil) {
        printError(ctx, Text::tr("%n error(s) in the coil file %1", "", int(f.errors.size())).arg(path));
        return false;
    }
    coil = *f.coil;
    return true;
}

int coilCommand(Context& ctx)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("evmc coil info: the electromagnet's wire length, resistance, copper mass, inductance, "
                 "time constant and power. Without --coil, the paper's coil (800 turns of 34 AWG on a "
                 "3.25 x 55.5 mm Fair-Rite 77 rod)."));
    p.addPositionalArgument(QStringLiteral("info"), Text::tr("The subcommand (info)"));
    QCommandLineOption coilOpt(QStringLiteral("coil"), Text::tr("Coil file (JSON, see docs/forces.md)"),
                               QStringLiteral("FILE"));
    QCommandLineOption voltageOpt(QStringLiteral("voltage"),
                                  Text::tr("Supply voltage for current and power (default: the drive current)"),
                                  QStringLiteral("V"));
    p.addOption(coilOpt);
    p.addOption(voltageOpt);
    if (auto done = parseOptions(ctx, p, "coil")) return *done;
    if (p.positionalArguments() != QStringList{QStringLiteral("info")}) {
        printError(ctx, Text::tr("usage: evmc coil info [--coil FILE] [--voltage V] (see 'evmc coil --help')"));
        return kExitBadInput;
    }
    double voltage = 0;
    if (p.isSet(voltageOpt)) {
        bool ok = false;
        voltage = p.value(voltageOpt).toDouble(&ok);
        if (!ok || !(voltage > 0)) {
            printError(ctx, Text::tr("--voltage '%1' is not a positive number of volts").arg(p.value(voltageOpt)));
            return kExitBadInput;
        }
    }
    physics::CoilSpec c;
    if (!loadCoilOption(ctx, p.value(coilOpt), c)) return kExitBadInput;
    const physics::CoilDerived d = physics::derive(c);
    const physics::PhysicalCore core(c);
    const bool measuredR = c.measured_resistance_ohm > 0, measuredL = c.measured_inductance_H > 0;
    const double r = measuredR ? c.measured_resistance_ohm : d.resistance_ohm;

    QTextStream& o = ctx.out;
    o << Text::tr("Coil: %1 turns in %2 layer(s) of %3 AWG on a %4 mm x %5 mm core")
             .arg(c.turns)
             .arg(c.layers)
             .arg(c.wire_awg)
             .arg(num(2 * c.core_radius_m * 1e3))
             .arg(num(c.core_length_m * 1e3))
      << "\n";
    o << "  "
      << Text::tr("wire: %1 mm copper, %2 mm insulated; pitch %3 mm; %4 turns per layer")
             .arg(num(d.wire_diameter_m * 1e3))
             .arg(num(d.wire_outer_diameter_m * 1e3))
             .arg(num(d.pitch_m * 1e3))
             .arg(d.turns_per_layer)
      << "\n";
    o << "  "
      << Text::tr("winding: %1 mm long, filament radius %2 mm (first layer), outside radius %3 mm")
             .arg(num(d.winding_length_m * 1e3))
             .arg(num(d.inner_radius_m * 1e3))
             .arg(num(d.outer_radius_m * 1e3))
      << "\n";
    o << Text::tr("Wire length: %1 m").arg(num(d.wire_length_m)) << "\n";
    o << Text::tr("Resistance (copper, 20 C): %1 ohm").arg(num(d.resistance_ohm));
    if (measuredR) o << "  " << Text::tr("(measured: %1 ohm)").arg(num(c.measured_resistance_ohm));
    o << "\n" << Text::tr("Copper mass: %1 g").arg(num(d.copper_mass_kg * 1e3)) << "\n";
    o << Text::tr("Inductance (Wheeler): air core %1 mH, with the rod %2 mH (estimate)")
             .arg(num(d.inductance_air_H * 1e3))
             .arg(num(d.inductance_core_H * 1e3));
    if (measuredL) o << "  " << Text::tr("(measured: %1 mH)").arg(num(c.measured_inductance_H * 1e3));
    o << "\n"
      << Text::tr("Time constant L/R: %1 ms (%2)")
             .arg(num(d.time_constant_s * 1e3))
             .arg(measuredR && measuredL ? Text::tr("measured L and R") : Text::tr("estimated values"))
      << "\n";
    o << Text::tr("Core: demagnetizing factor %1, apparent permeability %2 (initial %3), saturation %4 T; effective mu "
                  "for forces %5")
             .arg(num(core.demagnetizing_factor, 3))
             .arg(num(core.apparent_mu))
             .arg(num(c.core_mu_initial))
             .arg(num(c.core_saturation_T))
             .arg(num(c.mu_effective))
      << "\n";
    const double i = voltage > 0 ? voltage / r : c.current_A;
    const double v = voltage > 0 ? voltage : c.current_A * r;
    o << (voltage > 0 ? Text::tr("At %1 V: %2 A, %3 W (R = %4 ohm)")
                      : Text::tr("At the drive current: %1 V for %2 A, %3 W (R = %4 ohm)"))
             .arg(num(v))
             .arg(num(i))
             .arg(num(v * i))
             .arg(num(r))
      << "\n";
    o << Text::tr("Steady state reached (99 %) after %1 ms").arg(num(4.6 * d.time_constant_s * 1e3)) << "\n";
    for (const auto& w : physics::warnings(c)) o << Text::tr("Note: %1").arg(translated(w)) << "\n";
    return kExitOk;
}

} // namespace evmc::app::cli
