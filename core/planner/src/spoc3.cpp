#include "evmc/planner/spoc3.h"

#include "evmc/core/script.h"

#include "evmc/core/json.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

namespace evmc::core {

namespace {

// DIR/problem.json: the challenge's numbers. Errors name the file and the field.
void readProblemFile(const std::filesystem::path& path, Spoc3Problem& p, std::vector<Diagnostic>& errors)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    p.has_problem_file = true;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string file = path.string();
    json::ParseError pe;
    const std::optional<json::Value> v = json::parse(text, pe);
    if (!v || v->type != json::Type::Object) {
        errors.push_back({{file, pe.line, pe.column, ""}, {EVMC_MSG("not a JSON object: %1"), {pe.what}}});
        return;
    }
    auto whole = [&](const char* key, int lo, int& out) {
        const json::Value* f = v->get(key);
        if (!f || !f->isInteger() || f->number < lo || f->number > 1e9) {
            errors.push_back({{file, f ? f->line : v->line, f ? f->column : v->column, key},
                              {EVMC_MSG("expected a whole number of at least %1"), {std::to_string(lo)}}});
            return false;
        }
        out = static_cast<int>(f->number);
        return true;
    };
    int cubes = 0;
    whole("max_cmds", 1, p.command_cap);
    if (whole("num_cubes", 1, cubes) && cubes != static_cast<int>(p.initial.size()))
        errors.push_back({{file, v->get("num_cubes")->line, v->get("num_cubes")->column, "num_cubes"},
                          {EVMC_MSG("says %1 cubes, but initial.csv has %2"),
                           {std::to_string(cubes), std::to_string(p.initial.size())}}});
    if (whole("num_cube_types", 1, p.cube_types)) {
        std::set<int> types;
        for (const Cube& c : p.initial.cubes()) types.insert(c.type);
        if (static_cast<int>(types.size()) > p.cube_types)
            errors.push_back(
                {{file, v->get("num_cube_types")->line, v->get("num_cube_types")->column, "num_cube_types"},
                 {EVMC_MSG("says %1 cube types, but initial.csv has %2"),
                  {std::to_string(p.cube_types), std::to_string(types.size())}}});
    }
    const json::Value* off = v->get("fitness_offset");
    if (!off || off->type != json::Type::Number || !(off->number >= 0) || !(off->number < 1)) {
        errors.push_back({{file, off ? off->line : v->line, off ? off->column : v->column, "fitness_offset"},
                          {EVMC_MSG("expected a number from 0 to below 1"), {}}});
    } else {
        p.fitness_offset = off->number;
    }
}

} // namespace

double spoc3Offset(int placedAtStart, int cubes) { return cubes > 0 ? 0.9 * placedAtStart / cubes + 0.1 : 0; }

Spoc3Load loadSpoc3(const std::string& dir)
{
    Spoc3Load out;
    const std::filesystem::path base(dir);
    const LoadResult initial = loadFile((base / "initial.csv").string());
    const LoadResult target = loadFile((base / "target.csv").string());
    out.errors = initial.errors;
    out.errors.insert(out.errors.end(), target.errors.begin(), target.errors.end());
    if (!initial.ok() || !target.ok()) return out;
    Spoc3Problem p;
    p.name = base.filename().string();
    if (p.name.empty()) p.name = base.parent_path().filename().string();
    p.initial = initial.script->initialLattice();
    for (const Cube& c : target.script->cubes) p.target.push_back({c.cell, c.type});
    const std::size_t before = out.errors.size();
    readProblemFile(base / "problem.json", p, out.errors);
    if (out.errors.size() != before) return out;
    out.problem = std::move(p);
    return out;
}

int spoc3Command(Axis axis, Direction direction)
{
    const bool ccw = direction == Direction::CCW;
    switch (axis) {
    case Axis::Z: return ccw ? 0 : 1; // x-y plane, counter-clockwise = positive about +Z
    case Axis::X: return ccw ? 2 : 3; // y-z plane, counter-clockwise = positive about +X
    case Axis::Y: return ccw ? 5 : 4; // x-z plane, counter-clockwise = negative about +Y
    }
    return 0;
}

ManeuverRequest spoc3Request(int cubeIndex, int command)
{
    ManeuverRequest r;
    r.cube_id = cubeIndex + 1;
    switch (command) {
    case 0:
        r.axis = Axis::Z;
        r.direction = Direction::CCW;
        break;
    case 1:
        r.axis = Axis::Z;
        r.direction = Direction::CW;
        break;
    case 2:
        r.axis = Axis::X;
        r.direction = Direction::CCW;
        break;
    case 3:
        r.axis = Axis::X;
        r.direction = Direction::CW;
        break;
    case 4:
        r.axis = Axis::Y;
        r.direction = Direction::CW;
        break;
    default:
        r.axis = Axis::Y;
        r.direction = Direction::CCW;
        break;
    }
    return r;
}

std::vector<int> spoc3Chromosome(const std::vector<ManeuverRequest>& steps, int fullLength)
{
    std::vector<int> v;
    v.reserve(std::max<std::size_t>(steps.size() * 2 + 1, static_cast<std::size_t>(std::max(0, fullLength))));
    for (const ManeuverRequest& s : steps) {
        v.push_back(s.cube_id - 1);
        v.push_back(spoc3Command(s.axis, s.direction));
    }
    v.push_back(-1);
    if (fullLength > static_cast<int>(v.size())) v.resize(static_cast<std::size_t>(fullLength), -1);
    return v;
}

double spoc3Score(int placed, int cubes, int commands, int cap, double offset)
{
    if (cubes <= 0 || cap <= 0 || !(offset < 1)) return 0;
    const double raw = 0.9 * placed / cubes + 0.1 * (1.0 - static_cast<double>(commands) / cap);
    return (raw - offset) / (1.0 - offset);
}

} // namespace evmc::core
