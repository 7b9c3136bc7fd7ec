#include "evmc/core/script_json_reader.h"

#include "evmc/core/script.h"

#include <algorithm>
#include <set>
#include <sstream>

namespace evmc::core {

namespace {

class JsonReader {
public:
    JsonReader(std::string file, std::vector<Diagnostic>& errors) : file_(std::move(file)), errors_(errors) {}

    Location at(const json::Value& v, const std::string& field) const
    {
        Location l;
        l.file = file_;
        l.line = v.line;
        l.column = v.column;
        l.field = field;
        return l;
    }
    void error(const json::Value& v, const std::string& field, const char* text, std::vector<std::string> args = {})
    {
        addError(errors_, {at(v, field), {text, std::move(args)}}, dropped_);
    }

    // Reports keys outside `allowed` and keys given twice.
    void checkKeys(const json::Value& obj, const std::string& field, std::initializer_list<std::string_view> allowed)
    {
        std::set<std::string> seen;
        for (const auto& [k, v] : obj.object) {
            const std::string f = field.empty() ? k : field + "." + k;
            if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
                std::string list;
                for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
                error(v, f, EVMC_MSG("unknown field \"%1\" (expected one of: %2)"), {k, list});
            }
            if (!seen.insert(k).second) error(v, f, EVMC_MSG("field \"%1\" is given twice"), {k});
        }
    }

    bool expect(const json::Value& v, const std::string& field, json::Type t)
    {
        if (v.type == t) return true;
        error(v, field, EVMC_MSG("expected a %1, found a %2"), {json::typeName(t), json::typeName(v.type)});
        return false;
    }

    std::optional<int> integer(const json::Value& v, const std::string& field, long lo, long hi)
    {
        if (v.type != json::Type::Number || !v.isInteger()) {
            error(v, field, EVMC_MSG("expected a whole number, found %1"), {describe(v)});
            return std::nullopt;
        }
        if (v.number < static_cast<double>(lo) || v.number > static_cast<double>(hi)) {
            error(v, field, EVMC_MSG("%1 is out of range (%2..%3)"),
                  {describe(v), std::to_string(lo), std::to_string(hi)});
            return std::nullopt;
        }
        return static_cast<int>(v.number);
    }

    std::optional<double> number(const json::Value& v, const std::string& field, double lo, double hi)
    {
        if (v.type != json::Type::Number) {
            error(v, field, EVMC_MSG("expected a number, found %1"), {describe(v)});
            return std::nullopt;
        }
        if (v.number < lo || v.number > hi) {
            error(v, field, EVMC_MSG("%1 is out of range (%2..%3)"), {describe(v), shortNumber(lo), shortNumber(hi)});
            return std::nullopt;
        }
        return v.number;
    }

    static std::string shortNumber(double d)
    {
        std::ostringstream s;
        s << d;
        return s.str();
    }
    static std::string describe(const json::Value& v)
    {
        switch (v.type) {
        case json::Type::Number: return shortNumber(v.number);
        case json::Type::String: return json::quote(v.string);
        case json::Type::Bool: return v.boolean ? "true" : "false";
        default: return json::typeName(v.type);
        }
    }

    const std::string& file() const { return file_; }
    std::size_t dropped() const { return dropped_; } // errors past kMaxErrorsPerFile

private:
    std::string file_;
    std::vector<Diagnostic>& errors_;
    std::size_t dropped_ = 0;
};

void readPhaseTiming(JsonReader& r, const json::Value& v, const std::string& field, double& launch, double& travel,
                     double& catch_)
{
    if (!r.expect(v, field, json::Type::Object)) return;
    r.checkKeys(v, field, {"launch_s", "travel_s", "catch_s"});
    if (const auto* x = v.get("launch_s"))
        if (auto d = r.number(*x, field + ".launch_s", 0.0, 60.0)) launch = *d;
    if (const auto* x = v.get("travel_s"))
        if (auto d = r.number(*x, field + ".travel_s", 0.0, 60.0)) travel = *d;
    if (const auto* x = v.get("catch_s"))
        if (auto d = r.number(*x, field + ".catch_s", 0.0, 60.0)) catch_ = *d;
}

} // namespace

// The cubes are read as the parser meets them, each object dropped once read: the memory stays
// near the file's size (docs/script-format.md, "Limits"). Their errors wait until the text has
// proved to be JSON, and then come in the order of the fields.
struct ScriptJsonReader::State {
    explicit State(const std::string& f)
        : file(f), places(f, true), cubeReader(f, cubeErrors), maneuverReader(f, maneuverErrors)
    {}

    std::string file;
    Script s;
    std::vector<Diagnostic> cubeErrors;
    CubePlaces places;
    JsonReader cubeReader;
    // Maneuvers stream too. When the cubes came first (as evmc writes files) a maneuver's cube is
    // checked at once, in the order of its fields; otherwise once the cubes are known.
    std::vector<Diagnostic> maneuverErrors;
    JsonReader maneuverReader;
    std::size_t maneuverCount = 0;
    std::vector<int> known; // the cubes' IDs, sorted
    std::vector<std::pair<int, Location>> unresolved;

    void readCube(std::size_t k, const json::Value& cv)
    {
        JsonReader& r = cubeReader;
        const std::string field = "cubes[" + std::to_string(k) + "]";
        if (!r.expect(cv, field, json::Type::Object)) return;
        r.checkKeys(cv, field, {"id", "cell", "orientation", "type"});
        Cube c;
        bool good = true;
        if (const auto* id = cv.get("id")) {
            if (auto n = r.integer(*id, field + ".id", 1, kMaxCubeIdInLattice))
                c.id = *n;
            else
                good = false;
        } else {
            r.error(cv, field, EVMC_MSG("missing field \"%1\""), {"id"});
            good = false;
        }
        if (const auto* cell = cv.get("cell")) {
            if (cell->type != json::Type::Array || cell->array.size() != 3) {
                r.error(*cell, field + ".cell", EVMC_MSG("expected [x, y, z] with three whole numbers"));
                good = false;
            } else {
                for (int a = 0; a < 3; ++a) {
                    if (auto n = r.integer(cell->array[a], field + ".cell[" + std::to_string(a) + "]", -kMaxCoordinate,
                                           kMaxCoordinate))
                        c.cell[a] = *n;
                    else
                        good = false;
                }
            }
        } else {
            r.error(cv, field, EVMC_MSG("missing field \"%1\""), {"cell"});
            good = false;
        }
        if (const auto* o = cv.get("orientation")) {
            if (r.expect(*o, field + ".orientation", json::Type::String)) {
                if (auto parsed = Orientation::parse(o->string))
                    c.orientation = *parsed;
                else {
                    r.error(*o, field + ".orientation",
                            EVMC_MSG("\"%1\" is not a rotation of the cube (write the world directions of body X, Y "
                                     "and Z, e.g. \"+X+Y+Z\" or \"+Y-X+Z\")"),
                            {o->string});
                    good = false;
                }
            } else
                good = false;
        }
        if (const auto* t = cv.get("type")) {
            if (auto n = r.integer(*t, field + ".type", 0, 1000))
                c.type = *n;
            else
                good = false;
        }
        if (good) {
            s.cubes.push_back(c);
            places.add(cv.line, cv.column, k);
        }
    }

    void collectKnown()
    {
        known.clear();
        for (const Cube& c : s.cubes) known.push_back(c.id);
        std::sort(known.begin(), known.end());
    }

    bool isKnown(int id) const { return std::binary_search(known.begin(), known.end(), id); }

    void checkKnown(const json::Value& v, const std::string& field, int id)
    {
        if (known.empty())
            unresolved.emplace_back(id, maneuverReader.at(v, field));
        else if (!isKnown(id))
            maneuverReader.error(v, field, EVMC_MSG("there is no cube %1 in the configuration"), {std::to_string(id)});
    }

    void readManeuver(std::size_t k, const json::Value& mv)
    {
        if (maneuverCount++ == 0) collectKnown();
        JsonReader& r = maneuverReader;
        const std::string field = "maneuvers[" + std::to_string(k) + "]";
        if (!r.expect(mv, field, json::Type::Object)) return;
        r.checkKeys(mv, field, {"cube", "axis", "direction", "pivot", "pause_s", "timing", "comment"});
        ScriptStep step;
        step.where = {mv.line, mv.column};
        if (const auto* c = mv.get("cube")) {
            if (auto n = r.integer(*c, field + ".cube", 1, kMaxCubeIdInLattice)) {
                step.request.cube_id = *n;
                checkKnown(*c, field + ".cube", *n);
            }
        } else
            r.error(mv, field, EVMC_MSG("missing field \"%1\""), {"cube"});
        if (const auto* a = mv.get("axis")) {
            if (r.expect(*a, field + ".axis", json::Type::String)) {
                if (auto ax = parseAxis(a->string))
                    step.request.axis = *ax;
                else
                    r.error(*a, field + ".axis", EVMC_MSG("axis \"%1\" is not X, Y or Z"), {a->string});
            }
        } else
            r.error(mv, field, EVMC_MSG("missing field \"%1\""), {"axis"});
        if (const auto* d = mv.get("direction")) {
            if (r.expect(*d, field + ".direction", json::Type::String)) {
                if (auto dir = parseDirection(d->string))
                    step.request.direction = *dir;
                else
                    r.error(*d, field + ".direction", EVMC_MSG("direction \"%1\" is not CW or CCW"), {d->string});
            }
        } else
            r.error(mv, field, EVMC_MSG("missing field \"%1\""), {"direction"});
        if (const auto* p = mv.get("pivot")) {
            if (auto n = r.integer(*p, field + ".pivot", 1, kMaxCubeIdInLattice)) {
                step.request.pivot_id = *n;
                checkKnown(*p, field + ".pivot", *n);
            }
        }
        if (const auto* p = mv.get("pause_s"))
            if (auto d = r.number(*p, field + ".pause_s", 0.0, 3600.0)) step.pause_s = *d;
        if (const auto* t = mv.get("timing")) {
            const std::string tf = field + ".timing";
            if (r.expect(*t, tf, json::Type::Object)) {
                r.checkKeys(*t, tf, {"launch_s", "travel_s", "catch_s", "duty"});
                if (const auto* x = t->get("launch_s"))
                    step.options.launch_s = r.number(*x, tf + ".launch_s", 0.0, 60.0);
                if (const auto* x = t->get("travel_s"))
                    step.options.travel_s = r.number(*x, tf + ".travel_s", 0.0, 60.0);
                if (const auto* x = t->get("catch_s")) step.options.catch_s = r.number(*x, tf + ".catch_s", 0.0, 60.0);
                if (const auto* x = t->get("duty")) step.options.duty = r.integer(*x, tf + ".duty", 0, 255);
            }
        }
        if (const auto* c = mv.get("comment"))
            if (r.expect(*c, field + ".comment", json::Type::String)) step.comment = c->string;
        s.steps.push_back(step);
    }

    LoadResult finish(const json::Value& object)
    {
        LoadResult out;
        const json::Value* doc = &object;
        std::size_t unresolvedDropped = 0;
        JsonReader r(file, out.errors);
        if (!r.expect(*doc, "", json::Type::Object)) return out;
        r.checkKeys(*doc, "", {"format", "version", "name", "description", "cubes", "timing", "maneuvers"});

        bool shape = false;
        if (const auto* f = doc->get("format")) {
            if (r.expect(*f, "format", json::Type::String)) {
                if (f->string == "evmc-shape")
                    shape = true;
                else if (f->string != "evmc-script")
                    r.error(*f, "format",
                            EVMC_MSG("unknown format \"%1\" (expected \"evmc-script\" or \"evmc-shape\")"),
                            {f->string});
            }
        } else {
            r.error(*doc, "format", EVMC_MSG("missing field \"%1\""), {"format"});
        }
        if (const auto* v = doc->get("version")) {
            if (auto n = r.integer(*v, "version", 1, 1000000); n && *n > kScriptFormatVersion)
                r.error(*v, "version", EVMC_MSG("format version %1 is newer than this program reads (%2)"),
                        {std::to_string(*n), std::to_string(kScriptFormatVersion)});
        } else {
            r.error(*doc, "version", EVMC_MSG("missing field \"%1\""), {"version"});
        }
        if (const auto* v = doc->get("name"))
            if (r.expect(*v, "name", json::Type::String)) s.name = v->string;
        if (const auto* v = doc->get("description"))
            if (r.expect(*v, "description", json::Type::String)) s.description = v->string;

        const auto* cubes = doc->get("cubes");
        if (!cubes) {
            r.error(*doc, "cubes", EVMC_MSG("missing field \"%1\""), {"cubes"});
        } else if (r.expect(*cubes, "cubes", json::Type::Array)) {
            out.errors.insert(out.errors.end(), cubeErrors.begin(), cubeErrors.end());
            // As in parseShapeCsv: no spare room of the grown vectors through the checks.
            s.cubes.shrink_to_fit();
            places.shrinkToFit();
            if (out.errors.empty()) validateConfiguration(s.cubes, places, out.errors);
        }

        if (const auto* t = doc->get("timing")) {
            if (r.expect(*t, "timing", json::Type::Object)) {
                r.checkKeys(*t, "timing", {"pivot", "traversal", "duty"});
                if (const auto* p = t->get("pivot"))
                    readPhaseTiming(r, *p, "timing.pivot", s.timing.pivot_launch_s, s.timing.pivot_travel_s,
                                    s.timing.pivot_catch_s);
                if (const auto* p = t->get("traversal"))
                    readPhaseTiming(r, *p, "timing.traversal", s.timing.traversal_launch_s, s.timing.traversal_travel_s,
                                    s.timing.traversal_catch_s);
                if (const auto* d = t->get("duty"))
                    if (auto n = r.integer(*d, "timing.duty", 0, 255)) s.timing.duty = *n;
            }
        }

        if (const auto* ms = doc->get("maneuvers")) {
            if (shape && maneuverCount > 0)
                r.error(*ms, "maneuvers",
                        EVMC_MSG("a shape file holds no maneuvers (use \"format\": \"evmc-script\")"));
            if (r.expect(*ms, "maneuvers", json::Type::Array)) {
                // Maneuvers met before the cubes are checked against them now.
                collectKnown();
                for (const auto& [id, where] : unresolved)
                    if (!known.empty() && !isKnown(id))
                        addError(maneuverErrors,
                                 {where, {EVMC_MSG("there is no cube %1 in the configuration"), {std::to_string(id)}}},
                                 unresolvedDropped);
                out.errors.insert(out.errors.end(), maneuverErrors.begin(), maneuverErrors.end());
            }
        }
        limitErrors(out.errors, r.dropped() + cubeReader.dropped() + maneuverReader.dropped() + unresolvedDropped,
                    file);
        s.file = file;
        if (out.errors.empty()) out.script = std::move(s);
        return out;
    }
};

ScriptJsonReader::ScriptJsonReader(const std::string& file) : state_(std::make_unique<State>(file)) {}
ScriptJsonReader::~ScriptJsonReader() = default;

void ScriptJsonReader::element(std::string_view array, std::size_t index, const json::Value& element)
{
    if (array == "cubes")
        state_->readCube(index, element);
    else if (array == "maneuvers")
        state_->readManeuver(index, element);
}

LoadResult ScriptJsonReader::finish(const json::Value& object) { return state_->finish(object); }

LoadResult parseScriptJson(std::string_view text, const std::string& file)
{
    ScriptJsonReader reader(file);
    json::ParseError perr;
    const auto doc = json::parse(
        text, perr, {"cubes", "maneuvers"},
        [&](std::string_view array, std::size_t k, const json::Value& element) { reader.element(array, k, element); });
    if (!doc) {
        LoadResult out;
        Location l;
        l.file = file;
        l.line = perr.line;
        l.column = perr.column;
        out.errors.push_back({l, {EVMC_MSG("not valid JSON: %1"), {perr.what}}});
        return out;
    }
    return reader.finish(*doc);
}

} // namespace evmc::core
