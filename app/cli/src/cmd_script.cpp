// evmc run-script FILE [--format text|json|csv] / evmc check FILE...
#include "evmc/cli/cli.h"
#include "evmc/text/core_text.h"

#include "evmc/core/command_schedule.h"
#include "evmc/core/json.h"
#include "evmc/core/replay.h"
#include "evmc/core/script.h"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace evmc::app::cli {

namespace {

QString cell(const core::Vec3i& v) { return QString::fromStdString(core::toString(v)); }
QString hexWord(int16_t w)
{
    return QStringLiteral("0x%1")
        .arg(static_cast<uint16_t>(w), 4, 16, QLatin1Char('0'))
        .toUpper()
        .replace(QLatin1String("0X"), QLatin1String("0x"));
}
QString signedPolarity(int p) { return p > 0 ? QStringLiteral("+1") : QString::number(p); }

void printAssignmentsText(Context& ctx, const std::vector<core::MagnetAssignment>& list)
{
    for (const auto& a : list) {
        const auto w = core::encodeAssignment(a);
        ctx.out << "    "
                << Text::tr("cube %1 magnet %2 polarity %3 duty %4 (%5)")
                       .arg(a.cube_id, 3)
                       .arg(a.magnet_id, 2)
                       .arg(signedPolarity(a.polarity), 2)
                       .arg(a.duty)
                       .arg(QString::fromLatin1(core::roleName(a.role)));
        if (w)
            ctx.out << "  " << Text::tr("word %1 (%2)").arg(*w).arg(hexWord(*w));
        else
            ctx.out << "  " << Text::tr("no word: cube ID above 511");
        ctx.out << "\n";
    }
}

QString kindText(core::ManeuverKind k)
{
    return k == core::ManeuverKind::Pivot ? Text::tr("pivot (180 degrees)") : Text::tr("traversal (90 degrees)");
}

QString requestText(const core::ManeuverRequest& r)
{
    QString s = Text::tr("cube %1 about %2 %3")
                    .arg(r.cube_id)
                    .arg(QLatin1Char(core::axisName(r.axis)))
                    .arg(QString::fromLatin1(core::directionName(r.direction)));
    if (r.pivot_id) s += QLatin1Char(' ') + Text::tr("on cube %1").arg(r.pivot_id);
    return s;
}

void writeAssignmentsJson(core::json::Writer& w, const std::vector<core::MagnetAssignment>& list)
{
    w.beginArray();
    for (const auto& a : list) {
        w.beginObject();
        w.key("cube").value(a.cube_id).key("magnet").value(a.magnet_id).key("polarity").value(a.polarity);
        w.key("duty")
            .value(a.duty)
            .key("role")
            .value(core::roleName(a.role))
            .key("world_polarity")
            .value(a.world_polarity);
        if (auto word = core::encodeAssignment(a))
            w.key("word").value(static_cast<int>(*word));
        else
            w.key("word").null();
        w.endObject();
    }
    w.endArray();
}

void writeCell(core::json::Writer& w, const core::Vec3i& v)
{
    w.beginArray(true).value(v.x).value(v.y).value(v.z).endArray();
}

} // namespace

int runScript(Context& ctx)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        Text::tr("Replays a script on the motion rules and prints, per maneuver, the request, the resolved "
                 "kind, pivot and destination cells, and each phase's magnet assignments with their "
                 "encoded commands. An illegal step is reported with its number after the steps that "
                 "ran; the exit code is then 1."));
    p.addPositionalArgument(QStringLiteral("FILE"), Text::tr("Script (.json) or shape (.json, .csv) file"));
    QCommandLineOption format(QStringLiteral("format"), Text::tr("Output format: text, json or csv (default text)"),
                              QStringLiteral("FORMAT"), QStringLiteral("text"));
    p.addOption(format);
    if (auto done = parseOptions(ctx, p, "run-script")) return *done;
    if (p.positionalArguments().size() != 1) {
        printError(ctx, Text::tr("run-script takes one FILE (see 'evmc run-script --help')"));
        return kExitBadInput;
    }
    const QString fmt = p.value(format);
    if (fmt != QLatin1String("text") && fmt != QLatin1String("json") && fmt != QLatin1String("csv")) {
        printError(ctx, Text::tr("--format '%1' is not text, json or csv").arg(fmt));
        return kExitBadInput;
    }
    const QString path = p.positionalArguments().first();
    core::Script script;
    if (!loadScript(ctx, path, script)) return kExitBadInput;

    const core::ReplayResult r = core::replay(script);
    QString failureText;
    if (r.failure) {
        const auto where = script.stepLocation(r.failed_index);
        failureText = Text::tr("step %1 (%2, line %3) is illegal: %4")
                          .arg(r.failed_index + 1)
                          .arg(requestText(script.steps[r.failed_index].request))
                          .arg(where.line)
                          .arg(translated(r.failure->message()));
    }

    if (fmt == QLatin1String("text")) {
        ctx.out << Text::tr("Script: %1 (%2 cubes, %3 maneuvers)")
                       .arg(script.name.empty() ? path : QString::fromStdString(script.name))
                       .arg(script.cubes.size())
                       .arg(script.steps.size())
                << "\n";
        for (const auto& s : r.steps) {
            const auto& m = s.maneuver;
            ctx.out << "\n"
                    << Text::tr("Step %1 at %2 s: %3")
                           .arg(s.index + 1)
                           .arg(s.start_s, 0, 'f', 3)
                           .arg(requestText(m.request))
                    << "\n";
            ctx.out << "  "
                    << Text::tr("%1 on cube %2 (pivot cell %3), caught by cube %4; cell %5 -> %6")
                           .arg(kindText(m.kind))
                           .arg(m.pivot_id)
                           .arg(cell(m.pivot_cell))
                           .arg(m.destination_id)
                           .arg(cell(m.from), cell(m.to))
                    << "\n";
            for (const auto& ph : s.magnets.phases) {
                ctx.out << "  "
                        << Text::tr("%1 (%2 s)")
                               .arg(QString::fromLatin1(core::phaseName(ph.kind)))
                               .arg(ph.duration_s, 0, 'f', 3)
                        << "\n";
                printAssignmentsText(ctx, ph.assignments);
            }
            ctx.out << "  " << Text::tr("Release (all off)") << "\n";
            printAssignmentsText(ctx, s.magnets.release);
        }
        ctx.out << "\n"
                << Text::tr("%1 of %2 maneuvers ran, %3 s in all.")
                       .arg(r.steps.size())
                       .arg(script.steps.size())
                       .arg(r.duration_s, 0, 'f', 3)
                << "\n";
    } else if (fmt == QLatin1String("json")) {
        core::json::Writer w;
        w.beginObject();
        w.key("script").value(script.name);
        w.key("cubes").value(static_cast<int>(script.cubes.size()));
        w.key("steps").beginArray();
        for (const auto& s : r.steps) {
            const auto& m = s.maneuver;
            w.beginObject();
            w.key("step").value(s.index + 1).key("start_s").value(s.start_s);
            w.key("cube").value(m.cube_id).key("axis").value(std::string(1, core::axisName(m.request.axis)));
            w.key("direction").value(core::directionName(m.request.direction));
            w.key("kind")
                .value(core::kindName(m.kind))
                .key("pivot")
                .value(m.pivot_id)
                .key("destination")
                .value(m.destination_id);
            w.key("pivot_cell");
            writeCell(w, m.pivot_cell);
            w.key("from");
            writeCell(w, m.from);
            w.key("to");
            writeCell(w, m.to);
            w.key("phases").beginArray();
            for (const auto& ph : s.magnets.phases) {
                w.beginObject().key("phase").value(core::phaseName(ph.kind)).key("duration_s").value(ph.duration_s);
                w.key("assignments");
                writeAssignmentsJson(w, ph.assignments);
                w.endObject();
            }
            w.endArray();
            w.key("release");
            writeAssignmentsJson(w, s.magnets.release);
            w.endObject();
        }
        w.endArray();
        w.key("duration_s").value(r.duration_s);
        if (r.failure) {
            w.key("failure")
                .beginObject()
                .key("step")
                .value(r.failed_index + 1)
                .key("line")
                .value(script.steps[r.failed_index].where.line);
            w.key("reason").value(translated(r.failure->message()).toStdString()).endObject();
        }
        w.endObject();
        ctx.out << QString::fromStdString(w.str());
    } else {
        ctx.out << "step,phase,time_s,cube,magnet,polarity,duty,role,word\n";
        const auto sched = core::commandSchedule(r);
        for (const auto& c : sched.commands) {
            const QString phase = c.release ? QStringLiteral("Release") : QString::fromLatin1(core::phaseName(c.phase));
            ctx.out << c.step + 1 << ',' << phase << ',' << QString::number(c.time_s, 'f', 3) << ','
                    << c.assignment.cube_id << ',' << c.assignment.magnet_id << ',' << c.assignment.polarity << ','
                    << c.assignment.duty << ',' << core::roleName(c.assignment.role) << ',';
            if (core::encodeAssignment(c.assignment)) ctx.out << c.word;
            ctx.out << "\n";
        }
    }
    ctx.out.flush();
    if (r.failure) {
        printError(ctx, failureText);
        return kExitIllegalManeuver;
    }
    return kExitOk;
}

int check(Context& ctx)
{
    if (wantsHelp(ctx) || ctx.args.isEmpty()) {
        (wantsHelp(ctx) ? ctx.out : ctx.err)
            << Text::tr("Usage: evmc check FILE...") << "\n"
            << Text::tr("Validates shape and script files (.json, .csv) and reports every error "
                        "with its file, line, column and field. A script is also replayed, so an "
                        "illegal maneuver is reported too.")
            << "\n";
        return wantsHelp(ctx) ? kExitOk : kExitBadInput;
    }
    int code = kExitOk;
    for (const QString& path : ctx.args) {
        const core::LoadResult r = core::loadFile(path.toStdString());
        if (!r.ok()) {
            for (const auto& d : r.errors) ctx.err << translated(d) << "\n";
            ctx.err << Text::tr("%1: %n error(s)", "", static_cast<int>(core::errorCount(r.errors))).arg(path) << "\n";
            code = kExitBadInput;
            continue;
        }
        const core::Script& s = *r.script;
        const core::ReplayResult rep = core::replay(s, false, /*keep_steps=*/false);
        if (rep.failure) {
            core::Diagnostic d{s.stepLocation(rep.failed_index), rep.failure->message()};
            ctx.err << translated(d) << "\n";
            ctx.err << Text::tr("%1: step %2 of %3 is illegal").arg(path).arg(rep.failed_index + 1).arg(s.steps.size())
                    << "\n";
            if (code == kExitOk) code = kExitIllegalManeuver;
            continue;
        }
        ctx.out << Text::tr("%1: OK (%2 cubes, %3 maneuvers)").arg(path).arg(s.cubes.size()).arg(s.steps.size())
                << "\n";
    }
    return code;
}

} // namespace evmc::app::cli
