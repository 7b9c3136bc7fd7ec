// evmc forces phase-sweep: the paper's discretized Ampere sum as the start of coil 2's helix turns
// about its axis, against the loop method (docs/forces.md, "Helix-phase sensitivity"). The physics
// does not depend on where a helix starts; the sum at few elements per turn does.
#include "forces_options.h"

#include "evmc/physics/input_ranges.h"

#include <QElapsedTimer>

#include <algorithm>
#include <cmath>

namespace evmc::app::cli {

using namespace evmc::app::plots;
using namespace forces;

namespace {

// The paper's discretization: D = 8,000 elements on its 800 turns (docs/forces.md, Method 1).
constexpr long kPaperPerTurn = 10;

bool parseWhole(const QString& text, long lo, long hi, long& out)
{
    bool ok = false;
    out = text.toLong(&ok);
    return ok && out >= lo && out <= hi;
}

} // namespace

int phaseSweep(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("The paper's discretized Ampere sum at one gap as the start of coil 2's helix turns about "
                 "its axis from 0 to 360 degrees, against the loop method (the converged reference, which "
                 "does not depend on it). Both coils at --current, like polarities; force_N is along the "
                 "line from coil 1 to coil 2: positive repels."));
    ModelOptions mo;
    mo.with_method = false;
    mo.addTo(p);
    QCommandLineOption gap(QStringLiteral("gap"), Text::tr("Gap in mm (default 0.5)"), QStringLiteral("MM"),
                           QStringLiteral("0.5"));
    QCommandLineOption perTurn(QStringLiteral("per-turn"),
                               Text::tr("Ampere elements per turn (default 10, the paper's)"), QStringLiteral("N"),
                               QString::number(kPaperPerTurn));
    QCommandLineOption current(QStringLiteral("current"), Text::tr("Current in A (default: the coil's, 1.2)"),
                               QStringLiteral("A"));
    QCommandLineOption steps(QStringLiteral("steps"),
                             Text::tr("Steps from 0 to 360 degrees (default 36: every 10 degrees)"),
                             QStringLiteral("N"), QStringLiteral("36"));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("CSV output"), QStringLiteral("FILE"));
    QCommandLineOption plot(QStringLiteral("plot"), Text::tr("Plot of force against the helix phase (.png or .pdf)"),
                            QStringLiteral("FILE"));
    p.addOptions({gap, perTurn, current, steps, out, plot});
    if (int r = parse(ctx, p, QStringLiteral("phase-sweep"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    if (!plotPathOk(ctx, p, plot)) return kExitBadInput;
    Model m;
    if (!parseModel(ctx, p, mo, m)) return kExitBadInput;
    if (m.options.core == physics::CoreKind::Physical)
        return printError(ctx, Text::tr("--core physical has no Ampere sum (it always uses the loop method); "
                                        "give mu or air")),
               kExitBadInput;
    bool ok = false;
    const double gap_m = p.value(gap).toDouble(&ok) * 1e-3;
    if (!ok || !std::isfinite(gap_m))
        return printError(ctx, Text::tr("--gap '%1' is not a number of millimetres").arg(p.value(gap))), kExitBadInput;
    if (!gapsInRange(ctx, "--gap", {gap_m})) return kExitBadInput;
    const long max_per_turn = std::max(1L, 2000000L / std::max(1, m.coil.turns));
    long n = 0;
    if (!parseWhole(p.value(perTurn), 3, max_per_turn, n))
        return printError(ctx, Text::tr("--per-turn '%1' is not a whole number of 3 to %2 (at most 2 million "
                                        "elements per coil of %3 turns)")
                                   .arg(p.value(perTurn))
                                   .arg(max_per_turn)
                                   .arg(m.coil.turns)),
               kExitBadInput;
    long count = 0;
    if (!parseWhole(p.value(steps), 2, 3600, count))
        return printError(ctx, Text::tr("--steps '%1' is not a whole number of 2 to 3600").arg(p.value(steps))),
               kExitBadInput;
    double amps = m.coil.current_A;
    if (p.isSet(current)) {
        amps = p.value(current).toDouble(&ok);
        if (!ok || !std::isfinite(amps))
            return printError(ctx, Text::tr("--current '%1' is not a number of amperes").arg(p.value(current))),
                   kExitBadInput;
    }
    if (!currentsInRange(ctx, "--current", {amps})) return kExitBadInput;

    physics::ForceModelOptions lo = m.options, ao = m.options;
    lo.method = physics::Method::Loops;
    ao.method = physics::Method::Ampere;
    ao.ampere.shape = physics::FilamentShape::Helix;
    ao.ampere.elements_per_coil = n * m.coil.turns;
    const physics::ForceModel loops(m.coil, m.arrangement, lo);
    if (!checkGaps(ctx, loops, {gap_m}) || !checkGaps(ctx, physics::ForceModel(m.coil, m.arrangement, ao), {gap_m}))
        return kExitBadInput;

    QElapsedTimer timer;
    timer.start();
    const double ref_N = loops.at(gap_m, amps).separation_N;
    // count + 1 phases: the last, 360 degrees, is the first again (a check the output shows).
    // One model, its coil 2 turned in place: coil 1 is discretized once and coil 2 into the same
    // arrays every phase (a model per phase spent most of the end-to-end sweep in the kernel,
    // giving the heap back and taking it again).
    std::vector<double> phase_deg, force_N;
    physics::ForceModel ampere(m.coil, m.arrangement, ao);
    for (long k = 0; k <= count; ++k) {
        const double deg = 360.0 * double(k) / double(count);
        ampere.setHelixPhase(deg * physics::kPi / 180);
        phase_deg.push_back(deg);
        force_N.push_back(ampere.at(gap_m, amps).separation_N);
    }
    const double seconds = double(timer.nsecsElapsed()) * 1e-9;
    if (!allFinite(ctx, {ref_N})) return kExitFailure;
    for (double f : force_N)
        if (!allFinite(ctx, {f})) return kExitFailure;
    if (ref_N == 0)
        return printError(ctx, Text::tr("the loop method's force is 0 at these settings: no percentage to give")),
               kExitBadInput;

    auto pct = [&](double f) { return 100 * f / ref_N; };
    // Over the distinct phases (the row at 360 degrees repeats the one at 0).
    std::size_t lo_k = 0, hi_k = 0;
    double mean = 0;
    for (std::size_t k = 0; k < std::size_t(count); ++k) {
        if (force_N[k] / ref_N < force_N[lo_k] / ref_N) lo_k = k;
        if (force_N[k] / ref_N > force_N[hi_k] / ref_N) hi_k = k;
        mean += pct(force_N[k]) / double(count);
    }
    const QString arrangement = QString::fromLatin1(physics::arrangementName(m.arrangement));
    const QString core = QString::fromLatin1(physics::coreName(m.options.core));
    const QString per_turn_text =
        n == kPaperPerTurn ? Text::tr("%1 per turn (the paper's)").arg(n) : Text::tr("%1 per turn").arg(n);
    ctx.out << Text::tr("The paper's Ampere sum, %1 (%2 elements per coil); %3, gap %4 mm, %5 A, core %6")
                   .arg(per_turn_text)
                   .arg(ao.ampere.elements_per_coil)
                   .arg(arrangement, g6(gap_m * 1e3), g6(amps), core)
            << "\n"
            << Text::tr("Loop method (the converged reference): %1 N").arg(g6(ref_N)) << "\n\n"
            << Text::tr("phase_deg    ampere_N   % of loops") << "\n";
    QString csv = QStringLiteral("phase_deg,ampere_N,loops_N,percent_of_loops\n");
    for (std::size_t k = 0; k < phase_deg.size(); ++k) {
        ctx.out << QStringLiteral("%1  %2  %3 %\n")
                       .arg(g6(phase_deg[k]), 9)
                       .arg(g6(force_N[k]), 10)
                       .arg(QString::number(pct(force_N[k]), 'f', 2), 9);
        csv +=
            QStringLiteral("%1,%2,%3,%4\n").arg(g10(phase_deg[k]), g10(force_N[k]), g10(ref_N), g10(pct(force_N[k])));
    }
    const QString range = Text::tr("%1 % (at %2 degrees) to %3 % (at %4 degrees) of the loop method's force")
                              .arg(QString::number(pct(force_N[lo_k]), 'f', 1), g6(phase_deg[lo_k]),
                                   QString::number(pct(force_N[hi_k]), 'f', 1), g6(phase_deg[hi_k]));
    ctx.out << "\n"
            << Text::tr("Over %1 phases: %2; mean %3 %").arg(count).arg(range, QString::number(mean, 'f', 1)) << "\n"
            << Text::tr("%1 Ampere sums in %2 s").arg(phase_deg.size()).arg(QString::number(seconds, 'f', 3)) << "\n";
    if (p.isSet(out)) {
        if (!writeFile(ctx, p.value(out), csv.toUtf8())) return kExitFailure;
        ctx.out << Text::tr("Wrote %1").arg(p.value(out)) << "\n";
    }
    if (p.isSet(plot)) {
        Panel panel;
        panel.title =
            Text::tr("The paper's Ampere sum against where coil 2's helix starts (%1, gap %2 mm, %3 A, core %4)")
                .arg(arrangement, g6(gap_m * 1e3), g6(amps), core);
        panel.x_label = Text::tr("start of coil 2's helix (degrees)");
        panel.y_label = Text::tr("force (mN, > 0 repels)");
        Series sum{Text::tr("Ampere sum, %1: %2 % to %3 %")
                       .arg(per_turn_text, QString::number(pct(force_N[lo_k]), 'f', 1),
                            QString::number(pct(force_N[hi_k]), 'f', 1)),
                   {},
                   {}};
        for (std::size_t k = 0; k < phase_deg.size(); ++k) sum.x << phase_deg[k], sum.y << force_N[k] * 1e3;
        Series ref{Text::tr("loop method (converged reference, 100 %)"), {0, 360}, {ref_N * 1e3, ref_N * 1e3}};
        panel.lines << sum << ref;
        for (int d = 0; d <= 360; d += 45) panel.x_ticks << d;
        // From 0, so that the swing reads against the force itself; room above it for the legend.
        panel.y_from_zero = true;
        panel.y_headroom = 0.3;
        if (!plotTo(ctx, p.value(plot), {panel}, 900)) return kExitFailure;
    }
    return kExitOk;
}

} // namespace evmc::app::cli
