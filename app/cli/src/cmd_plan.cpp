// evmc plan --from A --to B [--anywhere] [--types] [--cap N] [--time S] [--seed N] --out PLAN.json [--stats]
// evmc plan --spoc3 DIR --out PLAN.json [--chromosome OUT.txt [--chromosome-format short|full]] [--cap N] [--time S]
//           [--seed N] [--stats]
#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/planner/planner.h"
#include "evmc/planner/planner_parallel.h"
#include "evmc/core/replay.h"
#include "evmc/core/script.h"
#include "evmc/planner/spoc3.h"

#include <QCommandLineParser>
#include <QFileInfo>

namespace evmc::app::cli {

namespace {

QString statusText(core::PlanStatus s)
{
    switch (s) {
    case core::PlanStatus::Reached: return Text::tr("reached the target");
    case core::PlanStatus::CapReached: return Text::tr("stopped at the move cap");
    case core::PlanStatus::Stuck: return Text::tr("stuck: found no legal way on");
    case core::PlanStatus::Cancelled: return Text::tr("cancelled");
    case core::PlanStatus::BadInput: return Text::tr("bad input");
    }
    return {};
}

void printSummary(Context& ctx, const core::PlanResult& r)
{
    ctx.out << Text::tr("Plan: %1; %2 maneuvers (%3 pivots, %4 traversals); %5 of %6 cubes on the target (%7 %); "
                        "%8 s processor time, %9 s wall clock (%10)")
                   .arg(statusText(r.status))
                   .arg(r.steps.size())
                   .arg(r.pivots)
                   .arg(r.traversals)
                   .arg(r.matched)
                   .arg(r.total)
                   .arg(r.total ? 100.0 * r.matched / r.total : 0.0, 0, 'f', 1)
                   .arg(r.processor_s, 0, 'f', 3)
                   .arg(r.elapsed_s, 0, 'f', 3)
                   .arg(QString::fromStdString(r.method))
            << "\n";
    if (r.first_plan > 0 && r.first_plan != static_cast<int>(r.steps.size()))
        ctx.out << Text::tr("Shortened from %1 maneuvers, the first complete plan").arg(r.first_plan) << "\n";
    if (r.translation != core::Vec3i{})
        ctx.out
            << Text::tr("Target placed at translation %1").arg(QString::fromStdString(core::toString(r.translation)))
            << "\n";
    if (r.status == core::PlanStatus::Stuck && r.message.text[0]) ctx.out << translated(r.message) << "\n";
}

// The plan against what no plan can beat, so a figure says how far from the best it may be.
void printBound(Context& ctx, const core::Lattice& start, const core::PlanResult& r, bool useTypes)
{
    const long long bound = core::maneuverLowerBound(start, r.placed_target, useTypes);
    if (bound < 0) {
        ctx.out << Text::tr("Lower bound: not computed (more than %1 cubes of one type to match)")
                       .arg(static_cast<qulonglong>(core::kMaxBoundCubesPerType))
                << "\n";
        return;
    }
    ctx.out << Text::tr("Lower bound: %1 maneuvers (each cube matched to a target cell, at least max(Linf, "
                        "ceil(L1/2)) maneuvers each); the plan has %2 times that")
                   .arg(bound)
                   .arg(bound ? static_cast<double>(r.steps.size()) / static_cast<double>(bound) : 0.0, 0, 'f', 2)
            << "\n";
    // Which half of the difference is which: where the plan takes the cubes, and their ways there.
    // Only a plan that reached the target ends every cube on a target cell, which the bound counts.
    if (r.matched != r.total) return;
    const long long ends = core::endCellsLowerBound(start, r.final);
    if (ends < 0) return;
    ctx.out << Text::tr("Of the difference: %1 maneuvers from which cube goes to which cell (the same bound from "
                        "each cube's start to where the plan ends it: %2), %3 from the ways (the plan's "
                        "maneuvers beyond that bound)")
                   .arg(ends - bound)
                   .arg(ends)
                   .arg(static_cast<long long>(r.steps.size()) - ends)
            << "\n";
}

void printStats(Context& ctx, const core::Script& planned)
{
    const core::ReplayResult rep = core::replay(planned);
    const core::ParallelSchedule s = core::parallelSchedule(rep);
    ctx.out << Text::tr("Parallel: %1 rounds for %2 maneuvers (at most %3 at once); %4 radio messages at 20 ms; "
                        "%5 s one by one, %6 s in rounds")
                   .arg(s.rounds)
                   .arg(rep.steps.size())
                   .arg(s.widest)
                   .arg(s.radio_messages)
                   .arg(s.serial_s, 0, 'f', 1)
                   .arg(s.parallel_s, 0, 'f', 1)
            << "\n";
}

core::Script planScript(const core::Script& start, const core::PlanResult& r, const std::string& name)
{
    core::Script s;
    s.name = name;
    s.description =
        "Planned by evmc plan: " + std::to_string(r.steps.size()) + " maneuvers, " + planStatusName(r.status) + ".";
    s.cubes = start.cubes;
    s.timing = start.timing;
    for (const auto& req : r.steps) {
        core::ScriptStep st;
        st.request = req;
        s.steps.push_back(st);
    }
    return s;
}

int exitFor(const core::PlanResult& r) { return r.reached() ? kExitOk : kExitFailure; }

} // namespace

int plan(Context& ctx)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Plans maneuvers from a start configuration to a target shape with the same number of cubes. "
                 "Every maneuver is legal under the motion rules and the cubes stay face-connected. The plan is "
                 "written as a script. Exit code 0 when the plan reaches the target, 3 when it stops short (the "
                 "script is still written and the overlap reported)."));
    const QCommandLineOption from(QStringLiteral("from"), Text::tr("Start shape or script (its initial cubes)"),
                                  QStringLiteral("FILE"));
    const QCommandLineOption to(QStringLiteral("to"), Text::tr("Target shape"), QStringLiteral("FILE"));
    const QCommandLineOption anywhere(QStringLiteral("anywhere"),
                                      Text::tr("Place the target where it overlaps the start most"));
    const QCommandLineOption types(QStringLiteral("types"), Text::tr("A target cell needs a cube of its type"));
    const QCommandLineOption cap(QStringLiteral("cap"), Text::tr("At most N maneuvers"), QStringLiteral("N"));
    const QCommandLineOption out(QStringLiteral("out"), Text::tr("Write the plan as a script to FILE"),
                                 QStringLiteral("FILE"));
    const QCommandLineOption stats(
        QStringLiteral("stats"),
        Text::tr("Also report how many maneuvers could run in parallel, and a lower bound on the maneuvers"));
    const QCommandLineOption spoc3(QStringLiteral("spoc3"),
                                   Text::tr("Plan a SpOC-3 problem (DIR with initial.csv, target.csv)"),
                                   QStringLiteral("DIR"));
    const QCommandLineOption chromosome(QStringLiteral("chromosome"),
                                        Text::tr("Write SpOC-3's decision vector to FILE"), QStringLiteral("FILE"));
    const QCommandLineOption chromosomeFormat(
        QStringLiteral("chromosome-format"),
        Text::tr(
            "short: the commands and -1; full: padded with -1 to the evaluator's 2 x cap + 1 entries (default short)"),
        QStringLiteral("FORMAT"));
    const QCommandLineOption time(QStringLiteral("time"),
                                  Text::tr("The whole budget in processor seconds, building the plan and shortening it "
                                           "(default 20; 240 with --spoc3)"),
                                  QStringLiteral("SECONDS"));
    const QCommandLineOption seed(QStringLiteral("seed"),
                                  Text::tr("Seed of the planner's random choices (default 1); "
                                           "attempts still stop on processor time, so plans can "
                                           "differ a little between runs"),
                                  QStringLiteral("N"));
    for (const auto* o :
         {&from, &to, &anywhere, &types, &cap, &out, &stats, &spoc3, &chromosome, &chromosomeFormat, &time, &seed})
        p.addOption(*o);
    if (auto done = parseOptions(ctx, p, "plan")) return *done;
    if (!p.positionalArguments().isEmpty()) {
        printError(ctx, Text::tr("plan takes no positional arguments (see 'evmc plan --help')"));
        return kExitBadInput;
    }
    if (!p.isSet(out)) {
        printError(ctx, Text::tr("plan needs --out PLAN.json"));
        return kExitBadInput;
    }
    core::PlanOptions options;
    if (p.isSet(cap)) {
        bool ok = false;
        options.move_cap = p.value(cap).toInt(&ok);
        if (!ok || options.move_cap < 1) {
            printError(ctx, Text::tr("--cap '%1' is not a positive whole number").arg(p.value(cap)));
            return kExitBadInput;
        }
    }

    // SpOC-3's problems are large and scored on placement: they get more time by default.
    options.time_s = p.isSet(spoc3) ? 240.0 : 20.0;
    if (p.isSet(time)) {
        bool ok = false;
        options.time_s = p.value(time).toDouble(&ok);
        if (!ok || !(options.time_s > 0) || options.time_s > 86400) {
            printError(ctx, Text::tr("--time '%1' is not a number of seconds between 0 and 86400").arg(p.value(time)));
            return kExitBadInput;
        }
    }

    if (p.isSet(seed)) {
        bool ok = false;
        options.seed = p.value(seed).toUInt(&ok);
        if (!ok || options.seed == 0) {
            printError(ctx, Text::tr("--seed '%1' is not a positive whole number").arg(p.value(seed)));
            return kExitBadInput;
        }
    }
    bool fullChromosome = false;
    if (p.isSet(chromosomeFormat)) {
        const QString f = p.value(chromosomeFormat);
        if (f != QLatin1String("short") && f != QLatin1String("full")) {
            printError(ctx, Text::tr("--chromosome-format '%1' is not short or full").arg(f));
            return kExitBadInput;
        }
        if (!p.isSet(chromosome)) {
            printError(ctx, Text::tr("--chromosome-format needs --chromosome"));
            return kExitBadInput;
        }
        fullChromosome = f == QLatin1String("full");
    }

    core::Script start;
    std::vector<core::TargetCell> target;
    std::string name;
    core::Spoc3Problem problem;
    const bool isSpoc3 = p.isSet(spoc3);
    if (isSpoc3) {
        if (p.isSet(from) || p.isSet(to)) {
            printError(ctx, Text::tr("--spoc3 replaces --from and --to"));
            return kExitBadInput;
        }
        core::Spoc3Load l = core::loadSpoc3(p.value(spoc3).toStdString());
        for (const auto& d : l.errors) ctx.err << translated(d) << "\n";
        if (!l.problem) {
            printError(ctx, Text::tr("cannot read the SpOC-3 problem in %1").arg(p.value(spoc3)));
            return kExitBadInput;
        }
        problem = std::move(*l.problem);
        if (!options.move_cap) options.move_cap = problem.command_cap;
        if (!options.move_cap) {
            printError(ctx,
                       Text::tr("the command cap of SpOC-3 problem '%1' is not known (no problem.json): give --cap N")
                           .arg(QString::fromStdString(problem.name)));
            return kExitBadInput;
        }
        options.use_types = true;
        start.cubes = problem.initial.cubes();
        target = problem.target;
        name = "SpOC-3 " + problem.name;
    } else {
        if (p.isSet(chromosome)) {
            printError(ctx, Text::tr("--chromosome needs --spoc3"));
            return kExitBadInput;
        }
        if (!p.isSet(from) || !p.isSet(to)) {
            printError(ctx, Text::tr("plan needs --from A and --to B, or --spoc3 DIR"));
            return kExitBadInput;
        }
        core::Script shape;
        if (!loadScript(ctx, p.value(from), start) || !loadScript(ctx, p.value(to), shape)) return kExitBadInput;
        for (const core::Cube& c : shape.cubes) target.push_back({c.cell, c.type});
        options.anywhere = p.isSet(anywhere);
        options.use_types = p.isSet(types);
        name = QFileInfo(p.value(from)).completeBaseName().toStdString() + " to " +
               QFileInfo(p.value(to)).completeBaseName().toStdString();
    }

    const core::PlanResult r = core::plan(start.initialLattice(), target, options);
    if (r.status == core::PlanStatus::BadInput) {
        // The planner sees shapes, not files: the message gets the files it is about.
        const QString files = isSpoc3 ? p.value(spoc3) : Text::tr("--from %1, --to %2").arg(p.value(from), p.value(to));
        printError(ctx, Text::tr("%1: %2").arg(files, translated(r.message)));
        return kExitBadInput;
    }
    const core::Script planned = planScript(start, r, name);
    if (!writeFile(ctx, p.value(out), QByteArray::fromStdString(core::writeScriptJson(planned)))) return kExitFailure;
    printSummary(ctx, r);
    if (isSpoc3) {
        // The official score needs the official cap and offset (problem.json); a cap given with
        // --cap, or an offset reconstructed from the rules, is said so.
        const int officialCap = problem.command_cap ? problem.command_cap : options.move_cap;
        const bool official = problem.has_problem_file && officialCap == options.move_cap;
        const double offset = problem.fitness_offset >= 0
                                  ? problem.fitness_offset
                                  : core::spoc3Offset(core::countMatched(problem.initial, target, true), r.total);
        const double score =
            core::spoc3Score(r.matched, r.total, static_cast<int>(r.steps.size()), officialCap, offset);
        ctx.out << Text::tr("SpOC-3 %1: %2 of %3 commands, %4 of %5 cubes placed; %6 score %7, fitness %8")
                       .arg(QString::fromStdString(problem.name))
                       .arg(r.steps.size())
                       .arg(officialCap)
                       .arg(r.matched)
                       .arg(r.total)
                       .arg(official ? Text::tr("official") : Text::tr("unofficial (no problem.json)"))
                       .arg(score, 0, 'f', 4)
                       .arg(-score, 0, 'f', 4)
                << "\n";
        if (p.isSet(chromosome)) {
            QByteArray text;
            const std::vector<int> v = core::spoc3Chromosome(r.steps, fullChromosome ? 2 * officialCap + 1 : 0);
            for (std::size_t k = 0; k < v.size(); ++k) {
                if (k) text += ',';
                text += QByteArray::number(v[k]);
            }
            text += '\n';
            if (!writeFile(ctx, p.value(chromosome), text)) return kExitFailure;
        }
    }
    if (p.isSet(stats)) {
        printStats(ctx, planned);
        printBound(ctx, start.initialLattice(), r, options.use_types);
    }
    ctx.out.flush();
    return exitFor(r);
}

} // namespace evmc::app::cli
