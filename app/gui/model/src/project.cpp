#include "evmc/model/project.h"
#include "evmc/model/save_file.h"

#include "evmc/core/json.h"
#include "evmc/core/script_json_reader.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <limits>
#include <set>
#include <string_view>

// Resources of a static library are only linked in when something references them.
static void initEmbeddedResources() { Q_INIT_RESOURCE(evmc); }

namespace evmc::app {

namespace json = core::json;

namespace {

core::Diagnostic error(const std::string& file, const json::Value* v, const std::string& field, const char* text,
                       std::vector<std::string> args = {})
{
    core::Location l;
    l.file = file;
    if (v) {
        l.line = v->line;
        l.column = v->column;
    }
    l.field = field;
    return {l, {text, std::move(args)}};
}

// The errors of an embedded object, moved under its key: core read it in place, so line and
// column are already those of the project file; an error of the whole object gets its place.
void addEmbeddedErrors(std::vector<core::Diagnostic>& out, std::vector<core::Diagnostic>& errors,
                       const json::Value& object, const std::string& key)
{
    for (auto& d : errors) {
        if (d.where.line == 0) {
            d.where.line = object.line;
            d.where.column = object.column;
        }
        d.where.field = d.where.field.empty() ? key : key + "." + d.where.field;
        out.push_back(std::move(d));
    }
}

// Reads `text` as a project in one pass: the cubes and maneuvers of the embedded script and
// configuration go to core's readers as the parser meets them, so neither the file's JSON tree nor
// a copy of an embedded object is ever made (docs/script-format.md, "Limits"). `isProject`: whether
// the text is a JSON object whose own "format" is "evmc-project" (a script named "evmc-project" is
// not one).
ProjectLoad readProject(const std::string& text, const std::string& file, bool& isProject)
{
    ProjectLoad out;
    isProject = false;
    core::ScriptJsonReader scriptReader(file);
    core::ScriptJsonReader configurationReader(file);
    json::ParseError pe;
    // A script's own arrays are streamed too (and dropped): text that turns out to be no project
    // then costs no tree either.
    const auto root = json::parse(
        text, pe,
        {"script.cubes", "script.maneuvers", "configuration.cubes", "configuration.maneuvers", "cubes", "maneuvers"},
        [&](std::string_view path, std::size_t k, const json::Value& element) {
            constexpr std::string_view script = "script.", configuration = "configuration.";
            if (path.substr(0, script.size()) == script)
                scriptReader.element(path.substr(script.size()), k, element);
            else if (path.substr(0, configuration.size()) == configuration)
                configurationReader.element(path.substr(configuration.size()), k, element);
        });
    if (!root) {
        core::Location l{file, pe.line, pe.column, {}};
        out.errors.push_back({l, {QT_TRANSLATE_NOOP("evmc::core", "not valid JSON: %1"), {pe.what}}});
        return out;
    }
    if (root->type != json::Type::Object) {
        out.errors.push_back(
            error(file, &*root, "", QT_TRANSLATE_NOOP("evmc::core", "a project file holds a JSON object")));
        return out;
    }
    const json::Value* format = root->get("format");
    if (!format || format->type != json::Type::String || format->string != "evmc-project") {
        out.errors.push_back(error(file, format ? format : &*root, "format",
                                   QT_TRANSLATE_NOOP("evmc::core", "\"format\" must be \"evmc-project\"")));
        return out;
    }
    isProject = true;
    const json::Value* version = root->get("version");
    if (!version || !version->isInteger() || version->number < 1 || version->number > kProjectFormatVersion) {
        out.errors.push_back(
            error(file, version ? version : &*root, "version",
                  QT_TRANSLATE_NOOP("evmc::core", "unsupported project version (this evmc reads version %1)"),
                  {std::to_string(kProjectFormatVersion)}));
        return out;
    }
    std::set<std::string_view> seen;
    for (const auto& [k, v] : root->object) {
        if (k != "format" && k != "version" && k != "configuration" && k != "script" && k != "next_step")
            out.errors.push_back(error(file, &v, k,
                                       QT_TRANSLATE_NOOP("evmc::core", "unknown field \"%1\" (expected one of: %2)"),
                                       {k, "format, version, configuration, script, next_step"}));
        // A second "script" would have streamed its cubes into the first one's.
        if (!seen.insert(k).second)
            out.errors.push_back(
                error(file, &v, k, QT_TRANSLATE_NOOP("evmc::core", "field \"%1\" is given twice"), {k}));
    }

    Project p;
    const json::Value* script = root->get("script");
    const json::Value* configuration = root->get("configuration");
    if (!script || script->type != json::Type::Object)
        out.errors.push_back(error(file, script ? script : &*root, "script",
                                   QT_TRANSLATE_NOOP("evmc::core", "missing the \"script\" object")));
    if (!configuration || configuration->type != json::Type::Object)
        out.errors.push_back(error(file, configuration ? configuration : &*root, "configuration",
                                   QT_TRANSLATE_NOOP("evmc::core", "missing the \"configuration\" object")));
    if (!out.errors.empty()) return out;

    core::LoadResult s = scriptReader.finish(*script);
    core::LoadResult c = configurationReader.finish(*configuration);
    const bool embeddedOk = s.ok() && c.ok();
    addEmbeddedErrors(out.errors, s.errors, *script, "script");
    addEmbeddedErrors(out.errors, c.errors, *configuration, "configuration");
    if (const json::Value* n = root->get("next_step")) {
        // Against a script with errors the range is unknown: only the kind of value is checked.
        const int steps = s.script ? static_cast<int>(s.script->steps.size()) : std::numeric_limits<int>::max();
        if (!n->isInteger() || n->number < 0 || n->number > steps)
            out.errors.push_back(error(file, n, "next_step",
                                       QT_TRANSLATE_NOOP("evmc::core", "next_step must be a whole number in 0..%1"),
                                       {std::to_string(steps)}));
        else
            p.next_step = static_cast<int>(n->number);
    }
    core::limitErrors(out.errors, 0, file);
    if (!out.errors.empty() || !embeddedOk) return out;
    p.script = std::move(*s.script);
    p.configuration = c.script->initialLattice();
    out.project = std::move(p);
    return out;
}

} // namespace

ProjectLoad parseProject(const std::string& text, const std::string& file)
{
    bool isProject = false;
    return readProject(text, file, isProject);
}

std::string writeProject(const Project& p)
{
    // core writes the embedded objects; they nest as text (reading them back as values to nest
    // them took about 1.6 KB a cube), into a text reserved at its final size.
    std::string configuration;
    {
        core::Script shape;
        shape.cubes = p.configuration.cubes();
        configuration = core::writeScriptJson(shape, true);
    }
    const std::string script = core::writeScriptJson(p.script, false);
    json::Writer w;
    // Each nested line gains two spaces.
    w.reserve(configuration.size() + script.size() +
              2 * static_cast<std::size_t>(std::count(configuration.begin(), configuration.end(), '\n') +
                                           std::count(script.begin(), script.end(), '\n')) +
              256);
    w.beginObject();
    w.key("format").value("evmc-project");
    w.key("version").value(kProjectFormatVersion);
    w.key("configuration").written(configuration);
    w.key("script").written(script);
    w.key("next_step").value(p.next_step);
    w.endObject();
    return std::move(w).str();
}

std::optional<std::string> readText(const QString& path)
{
    initEmbeddedResources();
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return std::nullopt;
    // Read in place: through a QByteArray the text would be held twice.
    std::string text(static_cast<std::size_t>(std::max<qint64>(0, f.size())), '\0');
    const qint64 got = f.read(text.data(), static_cast<qint64>(text.size()));
    if (got < 0) return std::nullopt;
    text.resize(static_cast<std::size_t>(got));
    if (!f.atEnd()) { // not a plain file (a pipe has no size)
        const QByteArray rest = f.readAll();
        text.append(rest.constData(), static_cast<std::size_t>(rest.size()));
    }
    return text;
}

ProjectLoad loadProjectOrScript(const QString& path)
{
    ProjectLoad out;
    const std::string file = path.toStdString();
    if (auto tooLarge = core::checkInputFileSize(file, std::uintmax_t(std::max<qint64>(0, QFileInfo(path).size())))) {
        out.errors.push_back(*tooLarge);
        return out;
    }
    const auto text = readText(path);
    if (!text) {
        core::Location l;
        l.file = file;
        out.errors.push_back({l, {QT_TRANSLATE_NOOP("evmc::core", "cannot open the file"), {}}});
        return out;
    }
    if (text->find("\"evmc-project\"") != std::string::npos) {
        bool isProject = false;
        ProjectLoad project = readProject(*text, file, isProject);
        // Text that is not JSON goes to the script parser too, which reports where it stops being JSON.
        if (isProject) return project;
    }
    const auto first = text->find_first_not_of(" \t\r\n", text->size() - json::withoutByteOrderMark(*text).size());
    const bool isJson = first != std::string::npos && ((*text)[first] == '{' || (*text)[first] == '[');
    core::LoadResult r = isJson || path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive)
                             ? core::parseScriptJson(*text, file)
                             : core::parseShapeCsv(*text, file);
    out.errors = r.errors;
    if (!r.ok()) return out;
    Project p;
    p.configuration = r.script->initialLattice();
    p.script = std::move(*r.script);
    out.project = std::move(p);
    return out;
}

QString saveProject(const Project& p, const QString& path)
{
    return saveFile(path, QByteArray::fromStdString(writeProject(p)));
}

QString exportScript(const core::Script& s, const QString& path)
{
    return saveFile(path, QByteArray::fromStdString(core::writeScriptJson(s)));
}

QStringList builtInScripts()
{
    initEmbeddedResources();
    QStringList out;
    for (const QString& n :
         QDir(QStringLiteral(":/scripts")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        out << QStringLiteral(":/scripts/") + n;
    return out;
}

QStringList builtInShapes()
{
    initEmbeddedResources();
    QStringList out;
    for (const QString& n :
         QDir(QStringLiteral(":/shapes")).entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        out << QStringLiteral(":/shapes/") + n;
    return out;
}

namespace {
struct BuiltInText {
    const char* file; // base name under :/scripts or :/shapes
    const char* title;
    const char* description;
};
// The English texts are those of the files (a test compares them).
constexpr BuiltInText kBuiltIns[] = {
    {"four-cube-demo", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Four-cube demo"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn",
                       "Four cubes in a row: cube 4 pivots onto cube 3, traverses over cubes 2 and 1, pivots down at "
                       "the far end; then cube 3 pivots out of the plane about Y.")},
    {"pivot", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Pivot primitive"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "The paper's pivot: cube 2 swings 180 degrees about its shared edge with "
                                             "cube 1 and lands on top of it.")},
    {"traversal", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Traversal primitive"),
     QT_TRANSLATE_NOOP(
         "evmc::app::BuiltIn",
         "The paper's traversal: cube 3 turns 90 degrees from the face of cube 1 onto the face of cube 2.")},
    {"chair-to-table", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "chair to table"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Planned by evmc plan: 9 maneuvers, reached.")},
    {"table-to-couch", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "table to couch"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Planned by evmc plan: 31 maneuvers, reached.")},
    {"chair", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Chair"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "The paper's 19-cube chair: 3x3 seat at y=1, back at y=2..3 along z=0, "
                                             "four legs at y=0 (y is up).")},
    {"couch", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Couch"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "The paper's 19-cube couch: 5x2 seat at y=1, back at y=2 along z=0, four "
                                             "legs at y=0 (y is up).")},
    {"table", QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "Table"),
     QT_TRANSLATE_NOOP("evmc::app::BuiltIn", "The paper's 19-cube table: 3x3 top at y=1, two rails at y=0 (z=0 and "
                                             "z=2), four legs at y=-1 (y is up).")},
};

const BuiltInText* builtInText(const QString& path)
{
    if (!path.startsWith(QLatin1Char(':'))) return nullptr;
    const QString base = QFileInfo(path).completeBaseName();
    for (const BuiltInText& b : kBuiltIns)
        if (base == QLatin1String(b.file)) return &b;
    return nullptr;
}

std::optional<core::Script> loadScriptText(const QString& path)
{
    const auto text = readText(path);
    if (!text) return std::nullopt;
    core::LoadResult r = core::parseScriptJson(*text, path.toStdString());
    if (!r.ok()) return std::nullopt;
    return std::move(*r.script);
}
} // namespace

QString builtInTitle(const QString& path)
{
    if (const BuiltInText* b = builtInText(path)) return QCoreApplication::translate("evmc::app::BuiltIn", b->title);
    if (const auto s = loadScriptText(path); s && !s->name.empty()) return QString::fromStdString(s->name);
    return QFileInfo(path).completeBaseName();
}

QString builtInDescription(const QString& path)
{
    if (const BuiltInText* b = builtInText(path))
        return QCoreApplication::translate("evmc::app::BuiltIn", b->description);
    if (const auto s = loadScriptText(path)) return QString::fromStdString(s->description);
    return {};
}

} // namespace evmc::app
