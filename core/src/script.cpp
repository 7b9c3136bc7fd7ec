#include "evmc/core/script.h"

#include "evmc/core/json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace evmc::core {

std::optional<Axis> parseAxis(std::string_view s)
{
    if (s == "X" || s == "x") return Axis::X;
    if (s == "Y" || s == "y") return Axis::Y;
    if (s == "Z" || s == "z") return Axis::Z;
    return std::nullopt;
}

std::optional<Direction> parseDirection(std::string_view s)
{
    if (s == "CCW" || s == "ccw") return Direction::CCW;
    if (s == "CW" || s == "cw") return Direction::CW;
    return std::nullopt;
}

Lattice Script::initialLattice() const
{
    Lattice l;
    l.reserve(cubes.size());
    for (const Cube& c : cubes) l.add(c);
    return l;
}

Location Script::stepLocation(std::size_t k) const
{
    Location l;
    l.file = file;
    if (k >= steps.size()) return l;
    l.line = steps[k].where.line;
    l.column = steps[k].where.column;
    if (l.line > 0) l.field = "maneuvers[" + std::to_string(k) + "]";
    return l;
}

Location CubePlaces::operator[](std::size_t k) const
{
    Location l;
    l.file = file_;
    if (k >= places_.size()) return l;
    l.line = places_[k].line;
    l.column = places_[k].column;
    if (json_) l.field = "cubes[" + std::to_string(places_[k].index) + "]";
    return l;
}

void validateConfiguration(const std::vector<Cube>& cubes, const CubePlaces& where, std::vector<Diagnostic>& errors)
{
    if (cubes.empty()) {
        Location l;
        l.file = where.file();
        errors.push_back({l, {EVMC_MSG("the configuration has no cubes"), {}}});
        return;
    }
    // The lattice itself finds taken IDs and cells; `fileIndex` maps its cubes back to the file's.
    std::size_t dropped = 0;
    Lattice lattice;
    lattice.reserve(cubes.size());
    std::vector<std::uint32_t> fileIndex;
    fileIndex.reserve(cubes.size());
    auto indexOf = [&](const Cube* placed) {
        return fileIndex[static_cast<std::size_t>(placed - lattice.cubes().data())];
    };
    for (std::size_t k = 0; k < cubes.size(); ++k) {
        const Cube& c = cubes[k];
        if (c.id < 1 || c.id > kMaxCubeIdInLattice) {
            addError(errors,
                     {where[k],
                      {EVMC_MSG("cube ID %1 is out of range (1..%2)"),
                       {std::to_string(c.id), std::to_string(kMaxCubeIdInLattice)}}},
                     dropped);
            continue;
        }
        bool bad = false;
        for (int a = 0; a < 3; ++a)
            if (std::abs(c.cell[a]) > kMaxCoordinate) bad = true;
        if (bad) {
            addError(errors,
                     {where[k],
                      {EVMC_MSG("cell %1 of cube %2 is out of range (coordinates within +-%3)"),
                       {toString(c.cell), std::to_string(c.id), std::to_string(kMaxCoordinate)}}},
                     dropped);
            continue;
        }
        if (const Cube* first = lattice.find(c.id)) {
            addError(errors,
                     {where[k],
                      {EVMC_MSG("duplicate cube ID %1 (first used at line %2)"),
                       {std::to_string(c.id), std::to_string(where[indexOf(first)].line)}}},
                     dropped);
            continue;
        }
        if (const Cube* other = lattice.at(c.cell)) {
            addError(errors,
                     {where[k],
                      {EVMC_MSG("cube %1 is in cell %2, which cube %3 already occupies"),
                       {std::to_string(c.id), toString(c.cell), std::to_string(other->id)}}},
                     dropped);
            continue;
        }
        if (lattice.add(c) == Lattice::AddError::None) fileIndex.push_back(static_cast<std::uint32_t>(k));
    }
    const auto comps = lattice.components();
    if (comps.size() > 1) {
        for (std::size_t n = 1; n < comps.size(); ++n) {
            std::string list;
            for (std::size_t m = 0; m < comps[n].size() && m < 10; ++m)
                list += (m ? ", " : "") + std::to_string(comps[n][m]);
            if (comps[n].size() > 10) list += ", ...";
            addError(errors,
                     {where[indexOf(lattice.find(comps[n][0]))],
                      {EVMC_MSG("the shape is not face-connected: cubes %1 touch no face of the "
                                "largest group (%2 cubes)"),
                       {list, std::to_string(comps[0].size())}}},
                     dropped);
        }
    }
    limitErrors(errors, dropped, where.file());
}

ManeuverTiming effectiveTiming(const ManeuverTiming& base, const StepOptions& o)
{
    ManeuverTiming t = base;
    if (o.launch_s) t.pivot_launch_s = t.traversal_launch_s = *o.launch_s;
    if (o.travel_s) t.pivot_travel_s = t.traversal_travel_s = *o.travel_s;
    if (o.catch_s) t.pivot_catch_s = t.traversal_catch_s = *o.catch_s;
    if (o.duty) t.duty = *o.duty;
    return t;
}

std::string writeScriptJson(const Script& s, bool asShape)
{
    json::Writer w;
    w.beginObject();
    w.key("format").value(asShape ? "evmc-shape" : "evmc-script");
    w.key("version").value(kScriptFormatVersion);
    if (!s.name.empty()) w.key("name").value(s.name);
    if (!s.description.empty()) w.key("description").value(s.description);
    w.key("cubes").beginArray();
    for (const Cube& c : s.cubes) {
        w.beginObject();
        w.key("id").value(c.id);
        w.key("cell").beginArray(true).value(c.cell.x).value(c.cell.y).value(c.cell.z).endArray();
        if (!(c.orientation == Orientation::identity())) w.key("orientation").value(c.orientation.toString());
        if (c.type) w.key("type").value(c.type);
        w.endObject();
    }
    w.endArray();
    if (!asShape) {
        if (!(s.timing == ManeuverTiming{})) {
            const ManeuverTiming& t = s.timing;
            w.key("timing").beginObject();
            w.key("pivot")
                .beginObject()
                .key("launch_s")
                .value(t.pivot_launch_s)
                .key("travel_s")
                .value(t.pivot_travel_s)
                .key("catch_s")
                .value(t.pivot_catch_s)
                .endObject();
            w.key("traversal")
                .beginObject()
                .key("launch_s")
                .value(t.traversal_launch_s)
                .key("travel_s")
                .value(t.traversal_travel_s)
                .key("catch_s")
                .value(t.traversal_catch_s)
                .endObject();
            w.key("duty").value(t.duty);
            w.endObject();
        }
        w.key("maneuvers").beginArray();
        for (const ScriptStep& st : s.steps) {
            w.beginObject();
            w.key("cube").value(st.request.cube_id);
            w.key("axis").value(std::string(1, axisName(st.request.axis)));
            w.key("direction").value(directionName(st.request.direction));
            if (st.request.pivot_id) w.key("pivot").value(st.request.pivot_id);
            if (st.pause_s > 0) w.key("pause_s").value(st.pause_s);
            if (!st.comment.empty()) w.key("comment").value(st.comment);
            if (!st.options.empty()) {
                w.key("timing").beginObject();
                if (st.options.launch_s) w.key("launch_s").value(*st.options.launch_s);
                if (st.options.travel_s) w.key("travel_s").value(*st.options.travel_s);
                if (st.options.catch_s) w.key("catch_s").value(*st.options.catch_s);
                if (st.options.duty) w.key("duty").value(*st.options.duty);
                w.endObject();
            }
            w.endObject();
        }
        w.endArray();
    }
    w.endObject();
    return std::move(w).str();
}

namespace {

// The fields of a line, trimmed of spaces and tabs; views into the text, so a line costs no
// allocation once `out` has grown to its number of fields.
void splitCsv(std::string_view line, std::vector<std::string_view>& out)
{
    out.clear();
    for (;;) {
        const std::size_t comma = line.find(',');
        std::string_view f = line.substr(0, comma);
        const auto b = f.find_first_not_of(" \t\r");
        const auto e = f.find_last_not_of(" \t\r");
        out.push_back(b == std::string_view::npos ? std::string_view() : f.substr(b, e - b + 1));
        if (comma == std::string_view::npos) return;
        line.remove_prefix(comma + 1);
    }
}

// strtod on a field (it wants the terminating zero): whether the whole field is a number.
std::optional<double> numberIn(std::string_view s)
{
    if (s.empty()) return std::nullopt;
    char small[64];
    std::string large;
    const char* c = small;
    if (s.size() < sizeof small) {
        s.copy(small, s.size());
        small[s.size()] = '\0';
    } else {
        large.assign(s);
        c = large.c_str();
    }
    char* end = nullptr;
    const double d = std::strtod(c, &end);
    if (*end != '\0') return std::nullopt;
    return d;
}

std::optional<long> wholeNumber(std::string_view s)
{
    const auto d = numberIn(s);
    if (!d || !std::isfinite(*d) || std::floor(*d) != *d || std::fabs(*d) > 2e9) return std::nullopt;
    return static_cast<long>(*d);
}

bool isNumber(std::string_view s) { return numberIn(s).has_value(); }

} // namespace

LoadResult parseShapeCsv(std::string_view text, const std::string& file)
{
    LoadResult out;
    Script s;
    CubePlaces where(file, false);
    // Lines are read in place: a string stream would hold a copy of the text.
    std::string_view rest = json::withoutByteOrderMark(text);
    std::string_view line;
    std::vector<std::string_view> f;
    int lineNo = 0;
    bool spoc = false;
    bool headerSeen = false;
    int dataLines = 0;
    std::size_t dropped = 0;
    auto err = [&](int col, const std::string& field, const char* textMsg, std::vector<std::string> args) {
        if (out.errors.size() >= kMaxErrorsPerFile) {
            ++dropped;
            return;
        }
        Location l;
        l.file = file;
        l.line = lineNo;
        l.column = col;
        l.field = field;
        out.errors.push_back({l, {textMsg, std::move(args)}});
    };
    while (!rest.empty()) {
        const std::size_t newline = rest.find('\n');
        line = rest.substr(0, newline);
        rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
        ++lineNo;
        const std::size_t firstChar = line.find_first_not_of(" \t\r");
        if (firstChar == std::string_view::npos || line[firstChar] == '#') continue;
        if (line.back() == '\r') line.remove_suffix(1);
        splitCsv(line, f);
        if (!headerSeen && dataLines == 0 && !isNumber(f[0])) {
            headerSeen = true;
            if (f.size() >= 5 && f[0] == "index" && f[1] == "x" && f[2] == "y" && f[3] == "z" && f[4] == "type")
                spoc = true;
            else if (!(f.size() >= 3 && f[0] == "x" && f[1] == "y" && f[2] == "z"))
                err(1, "header",
                    EVMC_MSG("unknown CSV header \"%1\" (expected \"index,x,y,z,type\" or \"x,y,z[,r,g,b,alpha]\")"),
                    {std::string(line)});
            continue;
        }
        ++dataLines;
        const std::size_t want = spoc ? 5 : 3;
        if (f.size() < want || (!spoc && f.size() != 3 && f.size() != 6 && f.size() != 7) || (spoc && f.size() != 5)) {
            err(1, "",
                spoc ? EVMC_MSG("expected 5 fields (index,x,y,z,type), found %1")
                     : EVMC_MSG("expected 3, 6 or 7 fields (x,y,z[,r,g,b,alpha]), found %1"),
                {std::to_string(f.size())});
            continue;
        }
        Cube c;
        bool good = true;
        const std::size_t first = spoc ? 1 : 0;
        const char* names[3] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            auto v = wholeNumber(f[first + a]);
            if (!v || std::abs(*v) > kMaxCoordinate) {
                err(static_cast<int>(first + a + 1), names[a], EVMC_MSG("\"%1\" is not a whole number within +-%2"),
                    {std::string(f[first + a]), std::to_string(kMaxCoordinate)});
                good = false;
            } else
                c.cell[a] = static_cast<int>(*v);
        }
        if (spoc) {
            auto idx = wholeNumber(f[0]);
            if (!idx || *idx < 0 || *idx >= kMaxCubeIdInLattice) {
                err(1, "index", EVMC_MSG("\"%1\" is not a cube index (0..%2)"),
                    {std::string(f[0]), std::to_string(kMaxCubeIdInLattice - 1)});
                good = false;
            } else
                c.id = static_cast<int>(*idx) + 1;
            auto type = wholeNumber(f[4]);
            if (!type || *type < 0 || *type > 1000) {
                err(5, "type", EVMC_MSG("\"%1\" is not a cube type (0..1000)"), {std::string(f[4])});
                good = false;
            } else
                c.type = static_cast<int>(*type);
        } else {
            c.id = dataLines;
            for (std::size_t k = 3; k < f.size(); ++k)
                if (!isNumber(f[k])) {
                    err(static_cast<int>(k + 1), "colour", EVMC_MSG("\"%1\" is not a number"), {std::string(f[k])});
                    good = false;
                }
        }
        if (good) {
            s.cubes.push_back(c);
            where.add(lineNo, 0, s.cubes.size() - 1);
        }
    }
    limitErrors(out.errors, dropped, file);
    // The vectors grew by doubling: their spare room would stay allocated through the checks, which
    // need the most memory of the load.
    s.cubes.shrink_to_fit();
    where.shrinkToFit();
    if (out.errors.empty()) validateConfiguration(s.cubes, where, out.errors);
    if (out.errors.empty()) out.script = std::move(s);
    return out;
}

std::optional<Diagnostic> checkInputFileSize(const std::string& path, std::uintmax_t bytes)
{
    if (bytes <= kMaxInputFileBytes) return std::nullopt;
    Location l;
    l.file = path;
    return Diagnostic{l,
                      {EVMC_MSG("the file has %1 MiB; evmc reads script, shape and project files of up to %2 MiB"),
                       {std::to_string((bytes + (1u << 20) - 1) >> 20), std::to_string(kMaxInputFileBytes >> 20)}}};
}

LoadResult loadFile(const std::string& path)
{
    LoadResult out;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        Location l;
        l.file = path;
        out.errors.push_back({l, {EVMC_MSG("cannot open the file"), {}}});
        return out;
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = std::max<std::streamoff>(0, in.tellg());
    if (auto tooLarge = checkInputFileSize(path, static_cast<std::uintmax_t>(size))) {
        out.errors.push_back(*tooLarge);
        return out;
    }
    in.clear(); // a pipe cannot seek: it is read below to its end
    in.seekg(0, std::ios::beg);
    in.clear();
    // Read in place: a string stream would hold the text twice (and up to twice more while it grows).
    std::string text(static_cast<std::size_t>(size), '\0');
    in.read(text.data(), size);
    text.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    in.clear();
    if (in.peek() != std::char_traits<char>::eof()) { // not a plain file (a pipe has no size)
        std::ostringstream rest;
        rest << in.rdbuf();
        text += rest.str();
        if (auto tooLarge = checkInputFileSize(path, text.size())) {
            out.errors.push_back(*tooLarge);
            return out;
        }
    }
    const auto firstChar = text.find_first_not_of(" \t\r\n", text.size() - json::withoutByteOrderMark(text).size());
    if (firstChar != std::string::npos && (text[firstChar] == '{' || text[firstChar] == '['))
        return parseScriptJson(text, path);
    if (path.size() >= 5 && path.substr(path.size() - 5) == ".json") return parseScriptJson(text, path);
    return parseShapeCsv(text, path);
}

} // namespace evmc::core
