// evmc simulate FILE [--step K | --all] --env microgravity|airtable|gravity [--out telemetry.csv]
//                [--plot angle.png] / evmc simulate --paper-table / evmc simulate --margins N
#include "evmc/cli/cli.h"

#include "text_table.h"
#include "evmc/text/core_text.h"
#include "evmc/plots/plot_forces.h"

#include "evmc/core/replay.h"
#include "evmc/preview/fidelity.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/margins.h"
#include "evmc/preview/pendulum.h"
#include "evmc/preview/script_sim.h"
#include "evmc/preview/telemetry_csv.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <qcustomplot.h>

#include <cmath>
#include <optional>
#include <vector>

namespace evmc::app::cli {

bool readFitFile(Context& ctx, const QString& path, physics::MuModel& mu); // cmd_forces.cpp

using namespace evmc::app::plots; // the force plots both front ends draw

namespace {

constexpr double kDeg = 180 / 3.14159265358979323846;
constexpr int kMaxSimulatedCubes = 1000;

QString outcomeText(preview::Outcome o) { return translatedName(preview::outcomeName(o)); }
QString outcomeText(const preview::ManeuverResult& m) { return outcomeText(m.outcome); }
// core::kindName and preview::environmentName are also file and option values, which stay English.
QString kindText(core::ManeuverKind k) { return translatedName(core::kindName(k)); }
QString environmentText(preview::Environment e) { return translatedName(preview::environmentName(e)); }

// `calibrated`: the law of --fit, a third block beside the paper's constant mu and the physical core.
int paperTable(Context& ctx, const preview::SimConfig& cfg, const std::optional<preview::ForceLaw>& calibrated,
               const QString& fitPath)
{
    ctx.out
        << Text::tr(
               "The paper's cases on schedules of the paper's lengths (the paper's numbers: 1.53 s, 1.03 s, 1.13 s are "
               "its programmed schedules, not measured swings; the split into launch, travel and catch is core's "
               "default proportions, not the paper's). What the physics says of them:")
        << "\n";
    int caught = 0, cases = 0;
    std::vector<std::pair<QString, preview::ForceLaw>> laws = {
        {Text::tr("core: the paper's mu = 874 at every current"), preview::paperForceLaw()},
        {Text::tr("core: physical model (demagnetized, saturating rod; nothing fitted)"), preview::physicalForceLaw()}};
    if (calibrated) laws.emplace_back(Text::tr("core: the calibrated mu(I) of %1").arg(fitPath), *calibrated);
    for (const auto& [title, law] : laws) {
        using A = TextTable::Align;
        TextTable table({Text::tr("case"), Text::tr("schedule s"), Text::tr("swing s"), Text::tr("caught s"),
                         Text::tr("spare s"), Text::tr("peak deg/s"), Text::tr("impact deg/s"), Text::tr("impact mm/s"),
                         Text::tr("min launch s"), Text::tr("min travel s"), Text::tr("result")},
                        {A::Left, A::Right, A::Right, A::Right, A::Right, A::Right, A::Right, A::Right, A::Right,
                         A::Right, A::Left});
        for (const preview::PaperRow& r : preview::paperTable(cfg, law)) {
            const auto num = [](double v, int prec) {
                return v < 0 ? QStringLiteral("-") : QString::number(v, 'f', prec);
            };
            table.addRow({translatedName(r.paper.name.c_str()), num(r.paper.paper_schedule_s, 2),
                          num(r.result.arrival_s, 3), num(r.result.caught_s, 3), num(r.spare_s, 3),
                          num(r.result.peak_rate_rad_s * kDeg, 0), num(std::fabs(r.result.impact_rate_rad_s) * kDeg, 0),
                          num(r.result.impact_speed_m_s * 1e3, 0), num(r.limits.min_launch_s, 3),
                          num(r.limits.min_travel_s, 3), outcomeText(r.result)});
            ++cases;
            caught += r.result.ok() ? 1 : 0;
        }
        ctx.out << "\n" << title << "\n" << table.render();
    }
    ctx.out
        << "\n"
        << Text::tr(
               "swing: launch to the faces meeting; caught: launch to the catch bond; spare: schedule left after the "
               "catch; min launch / min travel: shortest phase that still catches (bisection, 1 ms), the others as "
               "scheduled.")
        << "\n"
        << Text::tr("%1 of %2 cases caught on the paper's schedules.").arg(caught).arg(cases) << "\n";
    return kExitOk;
}

int marginTable(Context& ctx, const preview::SimConfig& cfg, const preview::ForceLaw& law,
                const preview::MarginOptions& mo)
{
    ctx.out << Text::tr("Monte Carlo, %1: %2 trials per maneuver type, misalignment up to %3 mm, current x %4")
                   .arg(environmentText(mo.environment))
                   .arg(mo.trials)
                   .arg(mo.misalignment_m * 1e3, 0, 'f', 2)
                   .arg(mo.current_scale, 0, 'f', 2)
            << "\n";
    const int kindWidth = std::max(terminalWidth(kindText(core::ManeuverKind::Pivot)),
                                   terminalWidth(kindText(core::ManeuverKind::Traversal))) +
                          2;
    for (const preview::MarginRow& r : preview::margins(cfg, law, mo)) {
        ctx.out << "  " << padToTerminalWidth(kindText(r.kind), kindWidth)
                << Text::tr("%1/%2 caught (%3 %)").arg(r.caught).arg(r.trials).arg(r.rate() * 100, 0, 'f', 0);
        for (const auto& [o, n] : r.failures) ctx.out << "  " << outcomeText(o) << ": " << n;
        ctx.out << "\n";
    }
    return kExitOk;
}

// Hinge angle against time, one line per maneuver; the extension picks PNG or PDF.
bool saveAnglePlot(const QString& path, const QString& name, const preview::RunResult& r, QString* error)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("pdf")) {
        *error = Text::tr("--plot %1: the file must end in .png or .pdf").arg(path);
        return false;
    }
    QCustomPlot plot;
    const int w = 900, h = 500;
    plot.resize(w, h);
    plot.plotLayout()->insertRow(0);
    plot.plotLayout()->addElement(0, 0,
                                  new QCPTextElement(&plot, Text::tr("Hinge angle: %1").arg(name),
                                                     QFont(QStringLiteral("sans"), 10, QFont::Bold)));
    plot.xAxis->setLabel(Text::tr("time (s)"));
    plot.yAxis->setLabel(Text::tr("hinge angle (degrees)"));
    plot.legend->setVisible(true);
    plot.axisRect()->insetLayout()->setInsetAlignment(0, Qt::AlignBottom | Qt::AlignRight);
    const QColor colours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44), QColor(148, 103, 189),
                              QColor(255, 127, 14)};
    int n = 0;
    for (const preview::ManeuverResult& m : r.maneuvers) {
        QCPGraph* g = plot.addGraph();
        g->setName(Text::tr("step %1 (cube %2): %3").arg(m.step + 1).arg(m.cube_id).arg(outcomeText(m)));
        g->setPen(QPen(colours[n++ % 5], 2));
        for (const preview::TelemetrySample& t : m.samples) g->addData(t.t_s, t.hinge_angle_rad * kDeg);
    }
    plot.rescaleAxes();
    plot.yAxis->setRange(plot.yAxis->range().lower - 5, plot.yAxis->range().upper + 5);
    plot.replot();
    return savePlot(plot, path, w, h, error);
}

} // namespace

int simulateCommand(Context& ctx)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Simulates a script's maneuvers physically (ODE rigid bodies driven by the magnet forces of the "
                 "force model, switched by the phase schedule) and reports per maneuver whether the cube was "
                 "caught, or why not, and how long it took. Exit code 3 when a maneuver fails."));
    p.addPositionalArgument(QStringLiteral("FILE"), Text::tr("Script (.json)"));
    const QCommandLineOption step(QStringLiteral("step"), Text::tr("Simulate only step K (1-based)"),
                                  QStringLiteral("K"));
    const QCommandLineOption all(QStringLiteral("all"), Text::tr("Simulate every step (the default)"));
    const QCommandLineOption env(QStringLiteral("env"),
                                 Text::tr("Environment: microgravity, airtable or gravity (default microgravity)"),
                                 QStringLiteral("ENV"), QStringLiteral("microgravity"));
    const QCommandLineOption structure(
        QStringLiteral("structure"),
        Text::tr("Cubes not in a maneuver: free, anchored or auto (free up to 3 cubes; default)"),
        QStringLiteral("MODE"), QStringLiteral("auto"));
    const QCommandLineOption out(QStringLiteral("out"), Text::tr("Write the telemetry as CSV"), QStringLiteral("FILE"));
    const QCommandLineOption plot(QStringLiteral("plot"), Text::tr("Plot hinge angle over time (.png or .pdf)"),
                                  QStringLiteral("FILE"));
    const QCommandLineOption paper(
        QStringLiteral("paper-table"),
        Text::tr("Simulate the paper's cases on its schedules: swing, catch, time to spare, shortest phases (the "
                 "paper's mu and the physical core; with --fit also the calibrated mu(I))"));
    const QCommandLineOption margins(QStringLiteral("margins"),
                                     Text::tr("Monte Carlo success rates with N trials per maneuver type"),
                                     QStringLiteral("N"));
    const QCommandLineOption misalign(QStringLiteral("misalignment-mm"),
                                      Text::tr("Largest magnet misalignment, mm (default 0.6; --margins)"),
                                      QStringLiteral("MM"), QStringLiteral("0.6"));
    const QCommandLineOption current(QStringLiteral("current-scale"),
                                     Text::tr("Scale every magnet current (default 1)"), QStringLiteral("X"),
                                     QStringLiteral("1"));
    const QCommandLineOption pulse(QStringLiteral("launch-pulse"),
                                   Text::tr("Launching pulse, s (default: the script's launch phase)"),
                                   QStringLiteral("S"));
    const QCommandLineOption drag(QStringLiteral("air-drag"),
                                  Text::tr("Air table: linear air drag per cube, N s/m (default 0)"),
                                  QStringLiteral("C"), QStringLiteral("0"));
    const QCommandLineOption pendulum(QStringLiteral("pendulum"),
                                      Text::tr("Also run the 2-link pendulum model and compare angles"));
    const QCommandLineOption dtOpt(QStringLiteral("dt"), Text::tr("Integration step, s (default 0.0002)"),
                                   QStringLiteral("S"));
    const QCommandLineOption coreOpt(
        QStringLiteral("core"),
        Text::tr("Force law: mu (the paper's mu = 874 at every current, default) or physical (saturating core)"),
        QStringLiteral("CORE"), QStringLiteral("mu"));
    const QCommandLineOption fitOpt(
        QStringLiteral("fit"),
        Text::tr(
            "Force law: the calibrated mu(I) of a fit.json written by 'evmc forces calibrate' (instead of --core)"),
        QStringLiteral("FILE"));
    for (const auto* o : {&step, &all, &env, &structure, &out, &plot, &paper, &margins, &misalign, &current, &pulse,
                          &drag, &pendulum, &dtOpt, &coreOpt, &fitOpt})
        p.addOption(*o);
    if (auto code = parseOptions(ctx, p, "simulate")) return *code;

    preview::SimConfig cfg;
    const auto e = preview::environmentFromName(p.value(env).toStdString());
    if (!e) {
        printError(ctx, Text::tr("--env '%1' is not microgravity, airtable or gravity").arg(p.value(env)));
        return kExitBadInput;
    }
    cfg.environment = *e;
    const auto sup = preview::supportFromName(p.value(structure).toStdString());
    if (!sup) {
        printError(ctx, Text::tr("--structure '%1' is not free, anchored or auto").arg(p.value(structure)));
        return kExitBadInput;
    }
    cfg.support = *sup;
    bool okNum = false;
    cfg.current_scale = p.value(current).toDouble(&okNum);
    if (!okNum || !(cfg.current_scale >= 0 && cfg.current_scale <= 2)) {
        printError(ctx, Text::tr("--current-scale '%1' is not a number from 0 to 2").arg(p.value(current)));
        return kExitBadInput;
    }
    cfg.air_drag_N_s_m = p.value(drag).toDouble(&okNum);
    if (!okNum || !(cfg.air_drag_N_s_m >= 0 && cfg.air_drag_N_s_m <= 10)) {
        printError(ctx, Text::tr("--air-drag '%1' is not a drag coefficient from 0 to 10 N s/m").arg(p.value(drag)));
        return kExitBadInput;
    }
    if (p.isSet(pulse)) {
        cfg.launch_pulse_s = p.value(pulse).toDouble(&okNum);
        if (!okNum || !(cfg.launch_pulse_s > 0 && cfg.launch_pulse_s < 10)) {
            printError(ctx, Text::tr("--launch-pulse '%1' is not a duration in seconds (0 to 10)").arg(p.value(pulse)));
            return kExitBadInput;
        }
    }
    if (p.isSet(dtOpt)) {
        cfg.dt_s = p.value(dtOpt).toDouble(&okNum);
        if (!okNum || !(cfg.dt_s >= 1e-6 && cfg.dt_s <= 5e-3)) {
            printError(ctx, Text::tr("--dt '%1' is not a step from 0.000001 to 0.005 s").arg(p.value(dtOpt)));
            return kExitBadInput;
        }
    }
    if (p.value(coreOpt) != QLatin1String("mu") && p.value(coreOpt) != QLatin1String("physical")) {
        printError(ctx, Text::tr("--core '%1' is not mu or physical").arg(p.value(coreOpt)));
        return kExitBadInput;
    }
    if (p.isSet(fitOpt) && p.isSet(coreOpt)) {
        printError(ctx, Text::tr("give --core or --fit, not both"));
        return kExitBadInput;
    }
    // The physical and calibrated laws are tables up to 1.2 A; above it they would take the force as
    // growing with I^2, which a saturating core does not do (the paper's constant mu is that law).
    const bool physical = p.value(coreOpt) == QLatin1String("physical") || p.isSet(paper);
    if ((physical || p.isSet(fitOpt)) &&
        cfg.max_current_A * cfg.current_scale > preview::kTabulatedMaxCurrent_A * (1 + 1e-12)) {
        printError(ctx, Text::tr("--current-scale %1 drives the magnets at %2 A; %3 is known up to %4 A only (beyond "
                                 "it the force would grow with I^2, as a saturating core does not)")
                            .arg(p.value(current))
                            .arg(cfg.max_current_A * cfg.current_scale, 0, 'g', 4)
                            .arg(p.isSet(fitOpt) && !p.isSet(paper) ? Text::tr("the calibrated mu(I)")
                                                                    : Text::tr("the physical core"))
                            .arg(preview::kTabulatedMaxCurrent_A, 0, 'g', 4));
        return kExitBadInput;
    }
    physics::MuModel fitted;
    if (p.isSet(fitOpt) && !readFitFile(ctx, p.value(fitOpt), fitted)) return kExitBadInput;
    const preview::ForceLaw law = p.isSet(fitOpt)                                 ? preview::fittedForceLaw(fitted)
                                  : p.value(coreOpt) == QLatin1String("physical") ? preview::physicalForceLaw()
                                                                                  : preview::paperForceLaw();

    if (p.isSet(paper))
        return paperTable(ctx, cfg, p.isSet(fitOpt) ? std::optional<preview::ForceLaw>(law) : std::nullopt,
                          p.value(fitOpt));
    if (p.isSet(margins)) {
        preview::MarginOptions mo;
        mo.environment = p.isSet(env) ? cfg.environment : preview::Environment::AirTable;
        mo.trials = p.value(margins).toInt(&okNum);
        if (!okNum || mo.trials < 1 || mo.trials > 100000) {
            printError(ctx, Text::tr("--margins '%1' is not a number of trials (1 to 100000)").arg(p.value(margins)));
            return kExitBadInput;
        }
        mo.misalignment_m = p.value(misalign).toDouble(&okNum) * 1e-3;
        if (!okNum || mo.misalignment_m < 0 || mo.misalignment_m > 5e-3) {
            printError(ctx, Text::tr("--misalignment-mm '%1' is not a length from 0 to 5 mm").arg(p.value(misalign)));
            return kExitBadInput;
        }
        mo.current_scale = cfg.current_scale;
        return marginTable(ctx, cfg, law, mo);
    }

    if (p.positionalArguments().size() != 1) {
        printError(ctx,
                   Text::tr("simulate takes one FILE, or --paper-table or --margins N (see 'evmc simulate --help')"));
        return kExitBadInput;
    }
    if (p.isSet(step) && p.isSet(all)) {
        printError(ctx, Text::tr("--step and --all exclude each other"));
        return kExitBadInput;
    }
    const QString path = p.positionalArguments().first();
    core::Script script;
    if (!loadScript(ctx, path, script)) return kExitBadInput;
    // Every cube is a rigid body with its magnets; the bound keeps memory and time in reason
    // (docs/preview.md, "Limits").
    if (script.cubes.size() > static_cast<unsigned>(kMaxSimulatedCubes)) {
        printError(ctx, Text::tr("%1 has %2 cubes; simulate handles at most %3")
                            .arg(path)
                            .arg(script.cubes.size())
                            .arg(kMaxSimulatedCubes));
        return kExitBadInput;
    }
    if (script.steps.empty()) {
        printError(ctx, Text::tr("%1 has no maneuvers to simulate (a shape, not a script)").arg(path));
        return kExitBadInput;
    }
    preview::RunOptions ro;
    if (p.isSet(step)) {
        const int k = p.value(step).toInt(&okNum);
        if (!okNum || k < 1 || k > static_cast<int>(script.steps.size())) {
            printError(ctx, Text::tr("--step '%1' is not a step of %2 (1 to %3)")
                                .arg(p.value(step), path)
                                .arg(script.steps.size()));
            return kExitBadInput;
        }
        ro.only_step = k - 1;
    }
    cfg.record_poses = p.isSet(out); // the telemetry CSV has every cube's state
    const preview::RunResult r = preview::simulateScript(script, cfg, law, ro);

    ctx.out << Text::tr("%1: %2 cubes, %3, %4 step(s) simulated")
                   .arg(path)
                   .arg(script.cubes.size())
                   .arg(environmentText(cfg.environment))
                   .arg(r.maneuvers.size())
            << "\n";
    for (const preview::ManeuverResult& m : r.maneuvers) {
        ctx.out << Text::tr("step %1: cube %2 %3: %4")
                       .arg(m.step + 1)
                       .arg(m.cube_id)
                       .arg(kindText(m.kind))
                       .arg(outcomeText(m));
        if (m.ok())
            ctx.out << "  "
                    << Text::tr("caught at %1 s (swing %2 s, arrived at %3 deg/s)")
                           .arg(m.caught_s, 0, 'f', 3)
                           .arg(m.arrival_s, 0, 'f', 3)
                           .arg(m.impact_rate_rad_s * kDeg, 0, 'f', 0);
        else if (m.reason)
            ctx.out << "  " << translated(*m.reason);
        ctx.out << "\n";
    }
    const double simulated = r.maneuvers.empty() ? 0 : r.duration_s - r.maneuvers.front().start_s;
    ctx.out << Text::tr("%1 s simulated in %2 s (real-time factor %3)")
                   .arg(simulated, 0, 'f', 2)
                   .arg(r.wall_s, 0, 'f', 3)
                   .arg(r.wall_s > 0 ? simulated / r.wall_s : 0, 0, 'f', 1)
            << "\n";

    if (p.isSet(pendulum) && !r.maneuvers.empty()) {
        core::Script timed = script;
        timed.timing = preview::previewTiming(script.timing, cfg);
        const core::ReplayResult rep = core::replay(timed);
        const int k = r.maneuvers.front().step;
        core::Lattice before = script.initialLattice();
        for (int i = 0; i < k; ++i) core::apply(before, rep.steps[i].maneuver);
        preview::PendulumOptions po;
        po.rigid_cubes = true;
        const preview::PendulumTrace tr =
            preview::simulatePendulum(before, rep.steps[k].maneuver, rep.steps[k].magnets, cfg, law, po);
        if (tr.error) {
            ctx.err << Text::tr("pendulum: %1").arg(translated(*tr.error)) << "\n";
        } else {
            const preview::ManeuverResult& m = r.maneuvers.front();
            double se = 0;
            int n = 0;
            for (std::size_t i = 0; i < tr.t_s.size() && i < m.samples.size(); ++i) {
                if (m.arrival_s >= 0 && m.samples[i].t_s - m.start_s > m.arrival_s) break;
                const double d = tr.angle_rad[i] - m.samples[i].hinge_angle_rad;
                se += d * d;
                ++n;
            }
            ctx.out << Text::tr(
                           "2-link pendulum: arrives at %1 s (ODE %2 s); angle RMS difference %3 deg over %4 samples")
                           .arg(tr.arrival_s, 0, 'f', 3)
                           .arg(m.arrival_s, 0, 'f', 3)
                           .arg(n ? std::sqrt(se / n) * kDeg : 0.0, 0, 'f', 3)
                           .arg(n)
                    << "\n";
            // The paper's own variant: point masses on massless links.
            const preview::PendulumTrace pm =
                preview::simulatePendulum(before, rep.steps[k].maneuver, rep.steps[k].magnets, cfg, law, {});
            if (pm.error)
                ctx.out << Text::tr("paper's point-mass model: %1").arg(translated(*pm.error)) << "\n";
            else
                ctx.out << Text::tr("paper's point-mass model: arrives at %1 s").arg(pm.arrival_s, 0, 'f', 3) << "\n";
        }
    }
    if (p.isSet(out) && !writeFile(ctx, p.value(out), QByteArray::fromStdString(preview::telemetryCsv(r))))
        return kExitFailure;
    if (p.isSet(plot)) {
        QString error;
        if (!saveAnglePlot(p.value(plot), QString::fromStdString(script.name), r, &error)) {
            printError(ctx, error);
            return kExitFailure;
        }
    }
    if (r.error) {
        // Named with the file and the step's place in it, as the parsers name theirs.
        core::Location where;
        where.file = path.toStdString();
        if (r.error_step >= 0 && r.error_step < static_cast<int>(script.steps.size()))
            where = script.stepLocation(std::size_t(r.error_step));
        printError(ctx, translated(core::Diagnostic{where, *r.error}));
        return r.illegal_step ? kExitIllegalManeuver : kExitBadInput;
    }
    return r.ok() ? kExitOk : kExitFailure;
}

} // namespace evmc::app::cli
