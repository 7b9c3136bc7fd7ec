#include "evmc/preview/fidelity.h"

#include "evmc/preview/script_sim.h"

#include <cmath>

namespace evmc::preview {

namespace {

core::Script primitive(const char* name, std::vector<core::Vec3i> cells, int cube, core::Direction d)
{
    core::Script s;
    s.name = name;
    int id = 1;
    for (const core::Vec3i& c : cells) s.cubes.push_back({id++, c, core::Orientation{}, 0});
    core::ScriptStep step;
    step.request.cube_id = cube;
    step.request.axis = core::Axis::Z;
    step.request.direction = d;
    s.steps.push_back(step);
    return s;
}

} // namespace

// The same layouts as resources/scripts/pivot.json and traversal.json.
core::Script pivotPrimitive() { return primitive("pivot", {{0, 0, 0}, {1, 0, 0}}, 2, core::Direction::CCW); }
core::Script traversalPrimitive() { return primitive("traversal", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 3, core::Direction::CW); }

std::vector<PaperCase> paperCases()
{
    return {{"air-table pivot", Environment::AirTable, core::ManeuverKind::Pivot, 1.53},
            {"air-table traversal", Environment::AirTable, core::ManeuverKind::Traversal, 1.03},
            {"microgravity pivot", Environment::Microgravity, core::ManeuverKind::Pivot, 1.13}};
}

std::vector<PaperRow> paperTable(const SimConfig& config, const ForceLaw& law)
{
    std::vector<PaperRow> rows;
    for (const PaperCase& c : paperCases()) {
        SimConfig cfg = config;
        cfg.environment = c.environment;
        const core::Script s = c.kind == core::ManeuverKind::Pivot ? pivotPrimitive() : traversalPrimitive();
        const RunResult r = simulateScript(s, cfg, law);
        PaperRow row;
        row.paper = c;
        if (!r.maneuvers.empty()) row.result = r.maneuvers.front();
        const double sim = row.result.ok() ? row.result.caught_s : row.result.duration_s;
        row.error = (sim - c.paper_s) / c.paper_s;
        rows.push_back(row);
    }
    return rows;
}

} // namespace evmc::preview
