#include "evmc/planner/spoc3.h"

#include "evmc/core/script.h"

#include <filesystem>

namespace evmc::core {

int spoc3KnownCap(const std::string& name)
{
    if (name == "ISS") return 6000;
    if (name == "JWST") return 30000;
    return 0;
}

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
    p.command_cap = spoc3KnownCap(p.name);
    out.problem = std::move(p);
    return out;
}

int spoc3Command(Axis axis, Direction direction)
{
    const bool ccw = direction == Direction::CCW;
    switch (axis) {
    case Axis::Z: return ccw ? 0 : 1;  // x-y plane, counter-clockwise = positive about +Z
    case Axis::X: return ccw ? 2 : 3;  // y-z plane, counter-clockwise = positive about +X
    case Axis::Y: return ccw ? 5 : 4;  // x-z plane, counter-clockwise = negative about +Y
    }
    return 0;
}

ManeuverRequest spoc3Request(int cubeIndex, int command)
{
    ManeuverRequest r;
    r.cube_id = cubeIndex + 1;
    switch (command) {
    case 0: r.axis = Axis::Z; r.direction = Direction::CCW; break;
    case 1: r.axis = Axis::Z; r.direction = Direction::CW; break;
    case 2: r.axis = Axis::X; r.direction = Direction::CCW; break;
    case 3: r.axis = Axis::X; r.direction = Direction::CW; break;
    case 4: r.axis = Axis::Y; r.direction = Direction::CW; break;
    default: r.axis = Axis::Y; r.direction = Direction::CCW; break;
    }
    return r;
}

std::vector<int> spoc3Chromosome(const std::vector<ManeuverRequest>& steps)
{
    std::vector<int> v;
    v.reserve(steps.size() * 2 + 1);
    for (const ManeuverRequest& s : steps) {
        v.push_back(s.cube_id - 1);
        v.push_back(spoc3Command(s.axis, s.direction));
    }
    v.push_back(-1);
    return v;
}

double spoc3Score(int placed, int cubes, int commands, int cap, int placedAtStart)
{
    if (cubes <= 0 || cap <= 0) return 0;
    const double offset = 0.9 * placedAtStart / cubes + 0.1;
    const double raw = 0.9 * placed / cubes + 0.1 * (1.0 - static_cast<double>(commands) / cap);
    return (raw - offset) / (1.0 - offset);
}

} // namespace evmc::core
