// evmc forces sweep | calibrate | convergence | table | synthesize: the electromagnet force model
// (physics/, docs/forces.md) from the command line, with headless QCustomPlot figures. phase-sweep is
// in cmd_forces_phase.cpp; what they share is declared in forces_options.h.
#include "forces_options.h"

#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"
#include "evmc/plots/plot_forces.h"

#include "evmc/core/json.h"
#include "evmc/physics/core_model.h"
#include "evmc/physics/force_table.h"
#include "evmc/physics/input_ranges.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>

#include <cmath>
#include <map>
#include <memory>
#include <random>

namespace evmc::app::cli {

using namespace evmc::app::plots; // the force plots both front ends draw

bool loadCoilOption(Context& ctx, const QString& path, physics::CoilSpec& coil); // cmd_coil.cpp

namespace forces {

using physics::ForceModel;

QString g6(double v) { return QString::number(v, 'g', 6); }
QString g10(double v) { return QString::number(v, 'g', 10); }

bool parseList(const QString& text, double scale, std::vector<double>& out)
{
    out.clear();
    bool ok = true;
    const QStringList colon = text.split(QLatin1Char(':'));
    if (colon.size() == 3) {
        bool a, b, c;
        const double lo = colon[0].toDouble(&a), hi = colon[1].toDouble(&b), step = colon[2].toDouble(&c);
        if (!a || !b || !c || !(step > 0) || hi < lo || (hi - lo) / step > 100000) return false;
        // At most 100,001 values (checked above): k converts to double exactly.
        for (int k = 0; lo + k * step <= hi + 1e-9 * step; ++k) out.push_back((lo + k * step) * scale);
        return true;
    }
    if (colon.size() != 1) return false;
    for (const QString& s : text.split(QLatin1Char(','))) {
        const double v = s.trimmed().toDouble(&ok);
        if (!ok) return false;
        out.push_back(v * scale);
    }
    return !out.empty();
}

// Every gap of an option up to kMaxGap_m and every current within +-kMaxCurrent_A (docs/forces.md,
// "Input ranges"), checked before any computation. Gaps of 0 or less are left to the model's check,
// which says that the coils overlap.
bool gapsInRange(Context& ctx, const char* option, const std::vector<double>& gaps_m)
{
    for (double g : gaps_m)
        if (!(g <= physics::kMaxGap_m))
            return printError(ctx, Text::tr("%1: the gap %2 mm is out of range (above 0, up to %3 mm)")
                                       .arg(QLatin1String(option), g6(g * 1e3), g6(physics::kMaxGap_m * 1e3))),
                   false;
    return true;
}

bool currentsInRange(Context& ctx, const char* option, const std::vector<double>& currents_A)
{
    for (double i : currents_A)
        if (!(std::fabs(i) <= physics::kMaxCurrent_A))
            return printError(ctx, Text::tr("%1: the current %2 A is out of range (-%3 to %3 A)")
                                       .arg(QLatin1String(option), g6(i), g6(physics::kMaxCurrent_A))),
                   false;
    return true;
}

bool allFinite(Context& ctx, std::initializer_list<double> values)
{
    for (double v : values)
        if (!std::isfinite(v))
            return printError(
                       ctx, Text::tr("the computation gave a value that is not a finite number; nothing was written")),
                   false;
    return true;
}

namespace {
bool readFit(Context& ctx, const QString& path, physics::MuModel& mu)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        printError(ctx, Text::tr("cannot open '%1': %2").arg(path, f.errorString()));
        return false;
    }
    core::json::ParseError pe;
    const auto root = core::json::parse(f.readAll().toStdString(), pe);
    const core::json::Value* c = root ? root->get("coefficients") : nullptr;
    if (!c || c->type != core::json::Type::Array || c->array.empty()) {
        printError(ctx,
                   root ? Text::tr("%1: no \"coefficients\" array (a fit.json from 'evmc forces calibrate')").arg(path)
                        : Text::tr("%1:%2:%3: not valid JSON: %4")
                              .arg(path)
                              .arg(pe.line)
                              .arg(pe.column)
                              .arg(QString::fromStdString(pe.what)));
        return false;
    }
    mu.coefficients.clear();
    for (const auto& v : c->array) {
        if (v.type != core::json::Type::Number) {
            printError(ctx, Text::tr("%1:%2:%3: coefficients: expected a number").arg(path).arg(v.line).arg(v.column));
            return false;
        }
        if (!std::isfinite(v.number) || std::fabs(v.number) > 1e9) {
            printError(ctx, Text::tr("%1:%2:%3: coefficients: %4 is out of range (at most 1e9 either way)")
                                .arg(path)
                                .arg(v.line)
                                .arg(v.column)
                                .arg(g6(v.number)));
            return false;
        }
        mu.coefficients.push_back(v.number);
    }
    if (mu.coefficients.size() > 7) {
        printError(
            ctx, Text::tr("%1: %2 coefficients; a fit has at most 7 (degree 6)").arg(path).arg(mu.coefficients.size()));
        return false;
    }
    return true;
}

} // namespace

void ModelOptions::addTo(QCommandLineParser& p) const
{
    p.addOptions({coil, arrangement});
    if (with_method) p.addOptions({method, elements, filament});
    p.addOptions({core, mu, fit, threads});
}

bool parseModel(Context& ctx, const QCommandLineParser& p, const ModelOptions& o, Model& m)
{
    if (!loadCoilOption(ctx, p.value(o.coil), m.coil)) return false;
    const auto arr = physics::arrangementFromName(p.value(o.arrangement).toStdString());
    const auto core = physics::coreFromName(p.value(o.core).toStdString());
    if (!arr)
        return printError(ctx, Text::tr("--arrangement '%1' is not edge or coaxial").arg(p.value(o.arrangement))),
               false;
    if (!core) return printError(ctx, Text::tr("--core '%1' is not mu, physical or air").arg(p.value(o.core))), false;
    bool ok = false;
    if (o.with_method) {
        const auto method = physics::methodFromName(p.value(o.method).toStdString());
        if (!method)
            return printError(ctx, Text::tr("--method '%1' is not loops or ampere").arg(p.value(o.method))), false;
        const QString fil = p.value(o.filament);
        if (fil != QLatin1String("helix") && fil != QLatin1String("loops"))
            return printError(ctx, Text::tr("--filament '%1' is not helix or loops").arg(fil)), false;
        const long elements = p.value(o.elements).toLong(&ok);
        if (!ok || elements < 3 || elements > 2000000)
            return printError(
                       ctx,
                       Text::tr("--elements '%1' is not a whole number of 3 to 2,000,000").arg(p.value(o.elements))),
                   false;
        m.options.method = *method;
        m.options.ampere.elements_per_coil = elements;
        m.options.ampere.shape =
            fil == QLatin1String("loops") ? physics::FilamentShape::Loops : physics::FilamentShape::Helix;
    }
    const int threads = p.value(o.threads).toInt(&ok);
    if (!ok || threads < 0 || threads > 256)
        return printError(ctx, Text::tr("--threads '%1' is not a number of 0..256").arg(p.value(o.threads))), false;
    m.arrangement = *arr;
    m.options.core = *core;
    m.options.ampere.threads = m.options.loops.threads = threads;
    if (p.isSet(o.mu) && p.isSet(o.fit)) return printError(ctx, Text::tr("give --mu or --fit, not both")), false;
    if (p.isSet(o.mu)) {
        const double mu = p.value(o.mu).toDouble(&ok);
        if (!ok || !(mu > 0 && mu <= 1e6))
            return printError(ctx, Text::tr("--mu '%1' is not a number above 0, up to 1e6").arg(p.value(o.mu))), false;
        m.options.mu.coefficients = {mu};
        m.options.mu_given = true;
    }
    if (p.isSet(o.fit)) {
        if (!readFit(ctx, p.value(o.fit), m.options.mu)) return false;
        m.options.mu_given = true;
    }
    return true;
}

int parse(Context& ctx, QCommandLineParser& p, const QString& name, const QStringList& args)
{
    p.addHelpOption();
    if (!p.parse(QStringList{QStringLiteral("evmc forces ") + name} + args)) {
        printError(ctx, p.errorText());
        return -1;
    }
    if (p.isSet(QStringLiteral("help"))) {
        ctx.out << commandHelp(p, QStringLiteral("evmc forces ") + name);
        return 0;
    }
    return 1;
}

bool checkGaps(Context& ctx, const ForceModel& model, const std::vector<double>& gaps_m)
{
    for (double g : gaps_m) {
        const auto errors = model.check(g);
        for (const auto& e : errors) printError(ctx, Text::tr("at a gap of %1 mm: %2").arg(g6(g * 1e3), translated(e)));
        if (!errors.empty()) return false;
    }
    return true;
}

bool plotPathOk(Context& ctx, const QCommandLineParser& p, const QCommandLineOption& plot)
{
    if (!p.isSet(plot)) return true;
    const QString suffix = QFileInfo(p.value(plot)).suffix().toLower();
    if (suffix == QLatin1String("png") || suffix == QLatin1String("pdf")) return true;
    printError(ctx, Text::tr("plot file '%1' must end in .png or .pdf").arg(p.value(plot)));
    return false;
}

bool plotTo(Context& ctx, const QString& path, const QVector<Panel>& panels, int width)
{
    QString error;
    if (savePanels(path, panels, width, 480, &error)) return true;
    printError(ctx, error);
    return false;
}

} // namespace forces

namespace {

using namespace forces;
using physics::ForceModel;

int sweep(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Force between two coils over a range of gaps at one current (both coils at that current, "
                 "like polarities). force_N is along the line from coil 1 to coil 2: positive repels."));
    ModelOptions mo;
    mo.addTo(p);
    QCommandLineOption gap(QStringLiteral("gap"), Text::tr("Gaps in mm: FROM:TO:STEP or a list (default 0.5:20:0.5)"),
                           QStringLiteral("RANGE"), QStringLiteral("0.5:20:0.5"));
    QCommandLineOption current(QStringLiteral("current"), Text::tr("Current in A (default: the coil's, 1.2)"),
                               QStringLiteral("A"));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("CSV output (default: standard output)"),
                           QStringLiteral("FILE"));
    QCommandLineOption plot(QStringLiteral("plot"), Text::tr("Plot of force against gap (.png or .pdf)"),
                            QStringLiteral("FILE"));
    QCommandLineOption measured(QStringLiteral("measured"),
                                Text::tr("Measurements to draw on the plot (CSV as for calibrate; rows at --current)"),
                                QStringLiteral("FILE"));
    p.addOptions({gap, current, out, plot, measured});
    if (int r = parse(ctx, p, QStringLiteral("sweep"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    if (!plotPathOk(ctx, p, plot)) return kExitBadInput;
    Model m;
    if (!parseModel(ctx, p, mo, m)) return kExitBadInput;
    std::vector<double> gaps;
    if (!parseList(p.value(gap), 1e-3, gaps))
        return printError(ctx, Text::tr("--gap '%1' is not FROM:TO:STEP or a list of millimetres").arg(p.value(gap))),
               kExitBadInput;
    if (!gapsInRange(ctx, "--gap", gaps)) return kExitBadInput;
    double amps = m.coil.current_A;
    if (p.isSet(current)) {
        bool ok = false;
        amps = p.value(current).toDouble(&ok);
        if (!ok || !std::isfinite(amps))
            return printError(ctx, Text::tr("--current '%1' is not a number of amperes").arg(p.value(current))),
                   kExitBadInput;
    }
    if (!currentsInRange(ctx, "--current", {amps})) return kExitBadInput;
    const ForceModel model(m.coil, m.arrangement, m.options);
    if (!checkGaps(ctx, model, gaps)) return kExitBadInput;
    QVector<double> mx, my;
    if (p.isSet(measured)) {
        const physics::MeasurementFile f = physics::loadMeasurementsCsv(p.value(measured).toStdString());
        for (const auto& d : f.errors) ctx.err << translated(d) << "\n";
        if (!f.ok())
            return printError(ctx, Text::tr("%n error(s) in %1", "", std::max<int>(1, int(f.errors.size())))
                                       .arg(p.value(measured))),
                   kExitBadInput;
        for (const auto& r : f.rows)
            if (std::fabs(r.current_A - std::fabs(amps)) < 1e-9) mx << r.gap_m * 1e3, my << r.force_N * 1e3;
        if (mx.isEmpty()) ctx.err << Text::tr("note: %1 has no rows at %2 A").arg(p.value(measured), g6(amps)) << "\n";
    }

    QElapsedTimer timer;
    timer.start();
    const auto points = model.sweep(gaps, amps);
    const double seconds = double(timer.nsecsElapsed()) * 1e-9;
    QString csv = QStringLiteral("gap_mm,current_A,force_N,fx_N,fy_N,fz_N,core_scale\n");
    for (const auto& pt : points)
        if (!allFinite(ctx, {pt.separation_N, pt.force_N.x, pt.force_N.y, pt.force_N.z, pt.core_scale}))
            return kExitFailure;
    for (const auto& pt : points)
        csv += QStringLiteral("%1,%2,%3,%4,%5,%6,%7\n")
                   .arg(g10(pt.gap_m * 1e3), g10(pt.current_A), g10(pt.separation_N), g10(pt.force_N.x),
                        g10(pt.force_N.y), g10(pt.force_N.z), g10(pt.core_scale));
    if (p.isSet(out)) {
        if (!writeFile(ctx, p.value(out), csv.toUtf8())) return kExitFailure;
        ctx.out << Text::tr("%n gap(s) by the %1 method in %2 s; wrote %3", "", int(points.size()))
                       .arg(QString::fromLatin1(physics::methodName(m.options.method)),
                            QString::number(seconds, 'f', 3), p.value(out))
                << "\n";
    } else {
        ctx.out << csv;
    }
    if (p.isSet(plot)) {
        Panel panel;
        panel.title = Text::tr("Force between two coils (%1, %2 A, core: %3)")
                          .arg(QString::fromLatin1(physics::arrangementName(m.arrangement)), g6(amps),
                               QString::fromLatin1(physics::coreName(m.options.core)));
        panel.x_label = Text::tr("gap (mm)");
        panel.y_label = Text::tr("force (mN, > 0 repels)");
        Series s{Text::tr("%1 method").arg(QString::fromLatin1(physics::methodName(m.options.method))), {}, {}};
        for (const auto& pt : points) {
            s.x << pt.gap_m * 1e3;
            s.y << pt.separation_N * 1e3;
        }
        panel.lines << s;
        if (!mx.isEmpty()) {
            panel.measured = groupMeasurements(mx, my);
            panel.y_label = Text::tr("force (mN; measured: magnitude)");
        }
        if (!plotTo(ctx, p.value(plot), {panel}, 720)) return kExitFailure;
    }
    return kExitOk;
}

int table(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Builds (or confirms up to date) a cached force table over gap x current, which the "
                 "physics preview interpolates. Like polarities; force along coil 1 -> coil 2."));
    ModelOptions mo;
    mo.addTo(p);
    QCommandLineOption gap(QStringLiteral("gap"), Text::tr("Gaps in mm (default 0.5:20:0.5)"), QStringLiteral("RANGE"),
                           QStringLiteral("0.5:20:0.5"));
    QCommandLineOption current(QStringLiteral("current"), Text::tr("Currents in A (default 0:1.2:0.05)"),
                               QStringLiteral("RANGE"), QStringLiteral("0:1.2:0.05"));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("The table file (CSV)"), QStringLiteral("FILE"));
    p.addOptions({gap, current, out});
    if (int r = parse(ctx, p, QStringLiteral("table"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    Model m;
    if (!parseModel(ctx, p, mo, m)) return kExitBadInput;
    std::vector<double> gaps, currents;
    if (!parseList(p.value(gap), 1e-3, gaps) || gaps.size() < 2)
        return printError(ctx, Text::tr("--gap '%1' needs at least two gaps in millimetres").arg(p.value(gap))),
               kExitBadInput;
    if (!parseList(p.value(current), 1, currents))
        return printError(ctx,
                          Text::tr("--current '%1' is not FROM:TO:STEP or a list of amperes").arg(p.value(current))),
               kExitBadInput;
    if (!gapsInRange(ctx, "--gap", gaps) || !currentsInRange(ctx, "--current", currents)) return kExitBadInput;
    if (!p.isSet(out)) return printError(ctx, Text::tr("forces table needs --out FILE")), kExitBadInput;
    const ForceModel model(m.coil, m.arrangement, m.options);
    if (!checkGaps(ctx, model, gaps)) return kExitBadInput;
    bool rebuilt = false;
    std::optional<core::Diagnostic> error;
    QElapsedTimer timer;
    timer.start();
    const auto t =
        physics::ForceTable::loadOrBuild(p.value(out).toStdString(), model, gaps, currents, &rebuilt, &error);
    if (error) return printError(ctx, Text::tr("cannot save the table: %1").arg(translated(*error))), kExitFailure;
    ctx.out << (rebuilt ? Text::tr("Built %1 (%2 gaps x %3 currents) in %4 s")
                        : Text::tr("%1 is up to date (%2 gaps x %3 currents); checked in %4 s"))
                   .arg(p.value(out))
                   .arg(t.gaps_m().size())
                   .arg(t.currents_A().size())
                   .arg(QString::number(double(timer.nsecsElapsed()) * 1e-9, 'f', 3))
            << "\n";
    return kExitOk;
}

// The air-core force magnitude at 1 A per gap, cached: calibration and plots ask for the same gaps.
struct AirForces {
    const ForceModel& model;
    std::map<double, double> cache;
    double operator()(double gap_m)
    {
        auto it = cache.find(gap_m);
        if (it == cache.end())
            it =
                cache
                    .emplace(gap_m,
                             std::fabs(physics::dot(
                                 model.airForceAt1A(gap_m),
                                 physics::makePair(model.arrangement(), model.coil(), gap_m, 1).separationDirection())))
                    .first;
        return it->second;
    }
};

int calibrate(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Least-squares fit of the effective permeability mu(I) = c0 + c1 I + ... to measured "
                 "forces (CSV columns current_A, gap_mm, force_N, trial; force_N the magnitude), with "
                 "residuals, compared with the physical core model. The air-core force comes from "
                 "--method (default loops)."));
    p.addPositionalArgument(QStringLiteral("MEASURED.csv"), Text::tr("Measured forces"));
    ModelOptions mo;
    mo.addTo(p);
    QCommandLineOption degree(QStringLiteral("degree"), Text::tr("Degree of mu(I) (default 2)"), QStringLiteral("N"),
                              QStringLiteral("2"));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("The fit (JSON; 'forces sweep --fit' reads it)"),
                           QStringLiteral("FILE"));
    QCommandLineOption plot(QStringLiteral("plot"), Text::tr("Plot like the paper's force figure (.png or .pdf)"),
                            QStringLiteral("FILE"));
    p.addOptions({degree, out, plot});
    if (int r = parse(ctx, p, QStringLiteral("calibrate"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    if (!plotPathOk(ctx, p, plot)) return kExitBadInput;
    if (p.positionalArguments().size() != 1)
        return printError(ctx, Text::tr("forces calibrate takes one MEASURED.csv")), kExitBadInput;
    Model m;
    if (!parseModel(ctx, p, mo, m)) return kExitBadInput;
    bool ok = false;
    const int deg = p.value(degree).toInt(&ok);
    if (!ok || deg < 0 || deg > 6)
        return printError(ctx, Text::tr("--degree '%1' is not a whole number of 0..6").arg(p.value(degree))),
               kExitBadInput;
    const QString path = p.positionalArguments().first();
    const physics::MeasurementFile f = physics::loadMeasurementsCsv(path.toStdString());
    for (const auto& d : f.errors) ctx.err << translated(d) << "\n";
    if (!f.ok())
        return printError(ctx, Text::tr("%n error(s) in %1", "", std::max<int>(1, int(f.errors.size()))).arg(path)),
               kExitBadInput;
    m.options.core = physics::CoreKind::Air;
    const ForceModel model(m.coil, m.arrangement, m.options);
    std::vector<double> gaps;
    for (const auto& r : f.rows) gaps.push_back(r.gap_m);
    if (!checkGaps(ctx, model, gaps)) return kExitBadInput;
    AirForces air{model, {}};
    const physics::Calibration c = physics::calibrate(f.rows, std::ref(air), deg);
    if (c.error) return printError(ctx, translated(*c.error)), kExitBadInput;
    for (double v : c.mu.coefficients)
        if (!allFinite(ctx, {v})) return kExitFailure;
    for (std::size_t i = 0; i < f.rows.size(); ++i)
        if (!allFinite(ctx, {c.predicted_N[i], c.residual_N[i]})) return kExitFailure;
    if (!allFinite(ctx, {c.rms_residual_N, c.r_squared})) return kExitFailure;
    // The physical core model (core_model.h) at the same gaps, as a multiplier of this model's
    // air-core force; one magnetized pair per gap.
    std::map<double, std::unique_ptr<physics::MagnetizedCorePair>> physical_pairs;
    auto physicalForce = [&](double gap_m, double current_A) {
        auto& pair = physical_pairs[gap_m];
        if (!pair)
            pair = std::make_unique<physics::MagnetizedCorePair>(m.coil, m.arrangement, gap_m, m.options.loops,
                                                                 m.options.core_slices);
        return std::fabs(pair->separation_N(current_A));
    };
    auto physicalScale = [&](double gap_m, double current_A) {
        return physicalForce(gap_m, current_A) / (current_A * current_A * air(gap_m));
    };
    // The gap of the force-current experiment: the one with the most currents.
    std::map<double, std::map<double, int>> currents_at_gap;
    for (const auto& r : f.rows) currents_at_gap[r.gap_m][r.current_A]++;
    double gap0 = f.rows.front().gap_m;
    std::size_t best = 0;
    for (const auto& [g, cs] : currents_at_gap)
        if (cs.size() > best) best = cs.size(), gap0 = g;

    QString poly;
    for (std::size_t k = 0; k < c.mu.coefficients.size(); ++k) {
        const double v = c.mu.coefficients[k];
        poly += k == 0 ? g6(v) : (v < 0 ? QStringLiteral(" - ") : QStringLiteral(" + ")) + g6(std::fabs(v));
        if (k > 0) poly += k == 1 ? QStringLiteral(" I") : QStringLiteral(" I^%1").arg(k);
    }
    ctx.out << Text::tr("%1: %2 rows, %3 currents").arg(path).arg(f.rows.size()).arg(c.per_current.size()) << "\n";
    if (c.weighted)
        ctx.out << Text::tr("Weighted least squares: each row by 1 / sigma_N^2, its stated uncertainty") << "\n";
    ctx.out << Text::tr("mu(I) = %1").arg(poly) << "\n"
            << Text::tr("mu(%1 A) = %2; rms residual %3 mN; R^2 = %4")
                   .arg(g6(c.per_current.back().current_A), g6(c.mu.at(c.per_current.back().current_A)),
                        g6(c.rms_residual_N * 1e3), QString::number(c.r_squared, 'f', 5))
            << "\n\n"
            << Text::tr("current_A  mu(per-current LSQ)  mu(I) fit  physical core (equivalent mu at %1 mm)")
                   .arg(g6(gap0 * 1e3))
            << "\n";
    for (const auto& e : c.per_current)
        ctx.out << QStringLiteral("%1  %2  %3  %4\n")
                       .arg(g6(e.current_A), 9)
                       .arg(g6(e.mu), 19)
                       .arg(g6(c.mu.at(e.current_A)), 9)
                       .arg(g6(physicalScale(gap0, e.current_A)), 12);

    if (p.isSet(out)) {
        core::json::Writer w;
        w.beginObject();
        w.key("model").value("F(gap, I) = mu(I) * I^2 * F_air(gap, 1 A); mu(I) = sum c_k I^k");
        w.key("measurements").value(path.toStdString());
        w.key("method").value(physics::methodName(m.options.method));
        w.key("arrangement").value(physics::arrangementName(m.arrangement));
        w.key("coefficients").beginArray(true);
        for (double v : c.mu.coefficients) w.value(v);
        w.endArray();
        w.key("rms_residual_N").value(c.rms_residual_N).key("r_squared").value(c.r_squared);
        w.key("weighted").value(c.weighted);
        w.key("per_current").beginArray();
        for (const auto& e : c.per_current)
            w.beginObject()
                .key("current_A")
                .value(e.current_A)
                .key("mu_lsq")
                .value(e.mu)
                .key("mu_fit")
                .value(c.mu.at(e.current_A))
                .key("mu_physical_core")
                .value(physicalScale(gap0, e.current_A))
                .key("rows")
                .value(e.rows)
                .endObject();
        w.endArray();
        w.key("residuals").beginArray();
        for (std::size_t i = 0; i < f.rows.size(); ++i) {
            const auto& r = f.rows[i];
            w.beginObject()
                .key("line")
                .value(r.line)
                .key("current_A")
                .value(r.current_A)
                .key("gap_mm")
                .value(r.gap_m * 1e3)
                .key("trial")
                .value(r.trial);
            w.key("measured_N")
                .value(r.force_N)
                .key("predicted_N")
                .value(c.predicted_N[i])
                .key("residual_N")
                .value(c.residual_N[i])
                .endObject();
        }
        w.endArray();
        w.endObject();
        if (!writeFile(ctx, p.value(out), QByteArray::fromStdString(w.str()))) return kExitFailure;
        ctx.out << "\n" << Text::tr("Wrote %1").arg(p.value(out)) << "\n";
    }
    if (p.isSet(plot)) {
        // Like the paper's figure: force against current at the gap with the most currents, and
        // force against gap at the largest current.
        const double i0 = c.per_current.back().current_A;
        QVector<double> xi, yi, xg, yg;
        double gmin = 1e9, gmax = 0;
        for (const auto& r : f.rows) {
            if (r.gap_m == gap0) xi << r.current_A, yi << r.force_N * 1e3;
            if (r.current_A == i0)
                xg << r.gap_m * 1e3, yg << r.force_N * 1e3, gmin = std::min(gmin, r.gap_m),
                                                            gmax = std::max(gmax, r.gap_m);
        }
        Panel a, b;
        a.title = Text::tr("Force vs current at %1 mm").arg(g6(gap0 * 1e3));
        a.x_label = Text::tr("current (A)");
        b.title = Text::tr("Force vs gap at %1 A").arg(g6(i0));
        b.x_label = Text::tr("gap (mm)");
        a.y_label = b.y_label = Text::tr("force (mN)");
        a.measured = groupMeasurements(xi, yi);
        a.legend_left = true;
        b.measured = groupMeasurements(xg, yg);
        Series fa{Text::tr("fitted mu(I)"), {}, {}}, pa{Text::tr("physical core model"), {}, {}};
        for (int k = 0; k <= 48; ++k) {
            const double i = i0 * k / 48.0;
            fa.x << i, pa.x << i;
            fa.y << c.mu.at(i) * i * i * air(gap0) * 1e3;
            pa.y << physicalForce(gap0, i) * 1e3;
        }
        Series fb{Text::tr("fitted mu(I)"), {}, {}}, pb{Text::tr("physical core model"), {}, {}};
        if (gmax > gmin) {
            for (int k = 0; k <= 40; ++k) {
                const double g = gmin + (gmax - gmin) * k / 40.0;
                fb.x << g * 1e3;
                fb.y << c.mu.at(i0) * i0 * i0 * air(g) * 1e3;
                if (k % 2 == 0) pb.x << g * 1e3, pb.y << physicalForce(g, i0) * 1e3; // 40 ms a gap
            }
        }
        a.lines << fa << pa;
        b.lines << fb << pb;
        if (!plotTo(ctx, p.value(plot), {a, b}, 1100)) return kExitFailure;
    }
    return kExitOk;
}

int convergence(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("The paper's Ampere sum against the semi-analytic loop method at several elements per "
                 "turn (air core, like polarities, 1 A). The paper used 10 per turn; 160 per turn on "
                 "the paper's coil sums 16 billion pairs per gap and takes seconds."));
    ModelOptions mo;
    mo.addTo(p);
    QCommandLineOption gap(QStringLiteral("gap"), Text::tr("Gaps in mm (default 0.5,1,2,5,10,20)"),
                           QStringLiteral("RANGE"), QStringLiteral("0.5,1,2,5,10,20"));
    QCommandLineOption perTurn(QStringLiteral("per-turn"), Text::tr("Elements per turn (default 10,40,160)"),
                               QStringLiteral("LIST"), QStringLiteral("10,40,160"));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("CSV output"), QStringLiteral("FILE"));
    QCommandLineOption plot(QStringLiteral("plot"),
                            Text::tr("Plot of the error against elements per turn (.png or .pdf)"),
                            QStringLiteral("FILE"));
    p.addOptions({gap, perTurn, out, plot});
    if (int r = parse(ctx, p, QStringLiteral("convergence"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    if (!plotPathOk(ctx, p, plot)) return kExitBadInput;
    Model m;
    if (!parseModel(ctx, p, mo, m)) return kExitBadInput;
    std::vector<double> gaps, per;
    if (!parseList(p.value(gap), 1e-3, gaps))
        return printError(ctx, Text::tr("--gap '%1' is not FROM:TO:STEP or a list of millimetres").arg(p.value(gap))),
               kExitBadInput;
    if (!gapsInRange(ctx, "--gap", gaps)) return kExitBadInput;
    if (!parseList(p.value(perTurn), 1, per))
        return printError(ctx, Text::tr("--per-turn '%1' is not a list of whole numbers").arg(p.value(perTurn))),
               kExitBadInput;
    for (double n : per)
        if (n < 3 || n != std::floor(n) || n * m.coil.turns > 2e6)
            return printError(
                       ctx,
                       Text::tr("--per-turn %1: need whole numbers of 3 or more, at most 2 million elements per coil")
                           .arg(g6(n))),
                   kExitBadInput;
    m.options.core = physics::CoreKind::Air;
    physics::ForceModelOptions lo = m.options, ao = m.options;
    lo.method = physics::Method::Loops;
    ao.method = physics::Method::Ampere;
    const ForceModel loops(m.coil, m.arrangement, lo);
    if (!checkGaps(ctx, loops, gaps)) return kExitBadInput;

    QString csv = QStringLiteral("gap_mm,loops_N");
    QString head = Text::tr("gap_mm      loops_N");
    for (double n : per) {
        csv += QStringLiteral(",ampere_%1_N,error_%1_pct").arg(n);
        head += Text::tr("   %1/turn: error").arg(n, 4);
    }
    ctx.out << head << "\n";
    csv += QLatin1Char('\n');
    QVector<Series> lines;
    for (double g : gaps) {
        const double ref = loops.at(g, 1).separation_N;
        csv += g10(g * 1e3) + QLatin1Char(',') + g10(ref);
        ctx.out << QStringLiteral("%1  %2").arg(g6(g * 1e3), 6).arg(g6(ref), 11);
        Series s{Text::tr("gap %1 mm").arg(g6(g * 1e3)), {}, {}};
        for (double n : per) {
            ao.ampere.elements_per_coil = long(n) * m.coil.turns;
            const double f = ForceModel(m.coil, m.arrangement, ao).at(g, 1).separation_N;
            const double err = 100 * (f / ref - 1);
            csv += QLatin1Char(',') + g10(f) + QLatin1Char(',') + g10(err);
            ctx.out << QStringLiteral("   %1 %").arg(QString::number(err, 'f', 3), 10);
            ctx.out.flush();
            s.x << n;
            s.y << std::max(std::fabs(err), 1e-6);
        }
        ctx.out << "\n";
        csv += QLatin1Char('\n');
        lines << s;
    }
    ctx.out << Text::tr("(the paper: 10 elements per turn)") << "\n";
    if (p.isSet(out) && !writeFile(ctx, p.value(out), csv.toUtf8())) return kExitFailure;
    if (p.isSet(plot)) {
        Panel panel;
        panel.title = Text::tr("Ampere sum against the loop method");
        panel.x_label = Text::tr("elements per turn");
        panel.y_label = Text::tr("|error| (%)");
        panel.log_x = panel.log_y = true;
        panel.lines = lines;
        panel.marker_x = 10;
        for (double n : per) panel.x_ticks << n;
        if (!panel.x_ticks.contains(10)) panel.x_ticks << 10;
        panel.marker_label = Text::tr("the paper: 10 per turn");
        if (!plotTo(ctx, p.value(plot), {panel}, 720)) return kExitFailure;
    }
    return kExitOk;
}

// Uniform double in (0, 1) from 53 random bits: the same stream on every standard library.
double uniform(std::mt19937_64& rng) { return (double(rng() >> 11) + 0.5) * 0x1p-53; }
double gaussian(std::mt19937_64& rng)
{
    return std::sqrt(-2 * std::log(uniform(rng))) * std::cos(2 * physics::kPi * uniform(rng));
}

int synthesize(Context& ctx, const QStringList& args)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Writes SYNTHETIC force measurements (not measured: the paper publishes none) for "
                 "trying 'forces calibrate': the paper's two experiments, 5 trials each, from the saturating "
                 "physical core model, with Gaussian noise."));
    QCommandLineOption out(QStringLiteral("out"), Text::tr("CSV output"), QStringLiteral("FILE"));
    QCommandLineOption seed(QStringLiteral("seed"), Text::tr("Random seed (default 1)"), QStringLiteral("N"),
                            QStringLiteral("1"));
    QCommandLineOption noise(QStringLiteral("noise"), Text::tr("Relative noise SD (default 0.03)"), QStringLiteral("X"),
                             QStringLiteral("0.03"));
    QCommandLineOption floor(QStringLiteral("floor"), Text::tr("Absolute noise SD in N (default 2e-5)"),
                             QStringLiteral("N"), QStringLiteral("2e-5"));
    p.addOptions({out, seed, noise, floor});
    if (int r = parse(ctx, p, QStringLiteral("synthesize"), args); r <= 0) return r == 0 ? kExitOk : kExitBadInput;
    bool ok1 = false, ok2 = false, ok3 = false;
    const qulonglong s = p.value(seed).toULongLong(&ok1);
    const double rel = p.value(noise).toDouble(&ok2), abs = p.value(floor).toDouble(&ok3);
    if (!ok1 || !ok2 || !ok3 || rel < 0 || abs < 0)
        return printError(ctx, Text::tr("--seed, --noise and --floor take non-negative numbers")), kExitBadInput;
    if (!p.isSet(out)) return printError(ctx, Text::tr("forces synthesize needs --out FILE")), kExitBadInput;
    // The saturating physical core model (core_model.h), one magnetized pair per gap, with the
    // uniformly magnetized rod (one slice) that made resources/measurements/synthetic-force-measurements.csv.
    const physics::CoilSpec coil;
    std::map<double, std::unique_ptr<physics::MagnetizedCorePair>> pairs;
    auto model = [&](double gap_m, double current_A) {
        auto& pair = pairs[gap_m];
        if (!pair)
            pair = std::make_unique<physics::MagnetizedCorePair>(coil, physics::Arrangement::CubeEdge, gap_m,
                                                                 physics::LoopOptions{}, 1);
        return std::fabs(pair->separation_N(current_A));
    };
    std::mt19937_64 rng(s);
    QString text;
    text += QStringLiteral("# SYNTHETIC DATA - NOT MEASUREMENTS. The ElectroVoxel paper publishes no force numbers.\n");
    text += QStringLiteral("# Made by: evmc forces synthesize --seed %1 --noise %2 --floor %3 --out FILE\n")
                .arg(s)
                .arg(g6(rel), g6(abs));
    text +=
        QStringLiteral(
            "# How: the saturating physical core model (docs/forces.md, 'Physical core model'; nothing fitted):\n"
            "# two of the paper's electromagnets side by side (cube-edge arrangement, like polarities), each a\n"
            "# 3-layer winding of 34 AWG over its Fair-Rite 77 rod, the rod a uniformly magnetized cylinder\n"
            "# (surface current on the rod, cylinder demagnetizing factor, M(H) = Ms tanh(chi H / Ms) from the\n"
            "# datasheet's mu_i 2000 and 0.49 T at 10 Oe), loop-method forces; plus Gaussian noise:\n"
            "# %1 of the force and %2 N absolute, each times N(0,1) (std::mt19937_64, Box-Muller).\n"
            "# Rows as in the paper's experiments: gap 0.5 mm at 0..1.2 A in 0.05 A steps, and 1.2 A at 0.5..20 mm in\n"
            "# 0.5 mm steps; 5 trials each. force_N is the magnitude.\n")
            .arg(g6(rel), g6(abs));
    // The standard deviation each row's noise was drawn with, so that 'forces calibrate' weighs the
    // rows by it; with no absolute part a zero force would state a zero uncertainty, which the
    // measurement reader refuses, so then the column is left out.
    const bool with_sigma = abs > 0;
    if (with_sigma)
        text +=
            QStringLiteral("# sigma_N: the standard deviation the noise was drawn with, sqrt((%1 F)^2 + (%2 N)^2).\n")
                .arg(g6(rel), g6(abs));
    text += with_sigma ? QStringLiteral("current_A,gap_mm,force_N,trial,sigma_N\n")
                       : QStringLiteral("current_A,gap_mm,force_N,trial\n");
    auto row = [&](double i, double gap_mm, double f, int trial) {
        QString line = QStringLiteral("%1,%2,%3,%4")
                           .arg(g6(i), g6(gap_mm), g6(f * (1 + rel * gaussian(rng)) + abs * gaussian(rng)))
                           .arg(trial);
        if (with_sigma) line += QLatin1Char(',') + g6(std::hypot(rel * f, abs));
        return line + QLatin1Char('\n');
    };
    for (int trial = 1; trial <= 5; ++trial) {
        for (int k = 0; k <= 24; ++k) text += row(0.05 * k, 0.5, model(0.5e-3, 0.05 * k), trial);
        for (int k = 1; k <= 40; ++k) text += row(1.2, 0.5 * k, model(0.5e-3 * k, 1.2), trial);
    }
    if (!writeFile(ctx, p.value(out), text.toUtf8())) return kExitFailure;
    ctx.out << Text::tr("Wrote %1 (synthetic)").arg(p.value(out)) << "\n";
    return kExitOk;
}

} // namespace

bool readFitFile(Context& ctx, const QString& path, physics::MuModel& mu) { return forces::readFit(ctx, path, mu); }

int phaseSweep(Context& ctx, const QStringList& args); // cmd_forces_phase.cpp

int forcesCommand(Context& ctx)
{
    const QString sub = ctx.args.value(0);
    const QStringList rest = ctx.args.mid(1);
    if (sub == QLatin1String("sweep")) return sweep(ctx, rest);
    if (sub == QLatin1String("calibrate")) return calibrate(ctx, rest);
    if (sub == QLatin1String("convergence")) return convergence(ctx, rest);
    if (sub == QLatin1String("table")) return table(ctx, rest);
    if (sub == QLatin1String("synthesize")) return synthesize(ctx, rest);
    if (sub == QLatin1String("phase-sweep")) return phaseSweep(ctx, rest);
    QTextStream& s = (sub == QLatin1String("--help") || sub == QLatin1String("-h")) ? ctx.out : ctx.err;
    s << Text::tr("Usage: evmc forces <subcommand> [options] ('evmc forces <subcommand> --help' for its options)")
      << "\n\n"
      << "  sweep        " << Text::tr("force over a range of gaps at one current (CSV, plot)") << "\n"
      << "  calibrate    " << Text::tr("fit mu(I) to measured forces (CSV: current_A, gap_mm, force_N, trial)") << "\n"
      << "  convergence  " << Text::tr("the Ampere sum against the loop method at 10, 40, 160 elements per turn")
      << "\n"
      << "  phase-sweep  "
      << Text::tr("the paper's Ampere sum against where the second helix starts (0 to 360 degrees)") << "\n"
      << "  table        " << Text::tr("build the cached gap x current force table the preview reads") << "\n"
      << "  synthesize   " << Text::tr("write a synthetic measurement file for trying calibrate") << "\n";
    return &s == &ctx.out ? kExitOk : kExitBadInput;
}

} // namespace evmc::app::cli
