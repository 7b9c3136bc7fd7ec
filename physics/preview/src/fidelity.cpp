#include "evmc/preview/fidelity.h"

#include "evmc/preview/script_sim.h"

#include "evmc/core/message.h"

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

ManeuverResult runWith(const core::Script& script, const core::ManeuverTiming& timing, SimConfig cfg,
                       const ForceLaw& law)
{
    core::Script s = script;
    s.timing = timing;
    cfg.launch_pulse_s = -1; // the timing's own launch
    cfg.record_poses = false;
    const RunResult r = simulateScript(s, cfg, law);
    return r.maneuvers.empty() ? ManeuverResult{} : r.maneuvers.front();
}

// Smallest value in [0, hi] for which `caught(value)` holds, assuming one boundary; -1 if not at hi.
template <class F> double bisect(double hi, double tol, F caught, int& runs)
{
    ++runs;
    if (!caught(hi)) {
        // The given phase fails (a traversal that arrives long before its Catch phase rebounds and
        // rolls back): look below it on a grid for a value that catches.
        bool found = false;
        for (int k = 15; k >= 1 && !found; --k) {
            ++runs;
            if (caught(hi * k / 16)) {
                hi = hi * k / 16;
                found = true;
            }
        }
        if (!found) return -1;
    }
    double lo = 0;
    while (hi - lo > tol) {
        const double mid = 0.5 * (lo + hi);
        ++runs;
        (caught(mid) ? hi : lo) = mid;
    }
    return hi;
}

} // namespace

// The same layouts as resources/scripts/pivot.json and traversal.json.
core::Script pivotPrimitive() { return primitive("pivot", {{0, 0, 0}, {1, 0, 0}}, 2, core::Direction::CCW); }
core::Script traversalPrimitive()
{
    return primitive("traversal", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 3, core::Direction::CW);
}

std::vector<PaperCase> paperCases()
{
    // The paper's numbers (its sections on the air table and the parabolic flight): the lengths of
    // the programmed schedules ("for the duration of the maneuver, which was 1.53 s for pivots and
    // 1.03 s for traversals"; "executed successfully each of the three times in 1.13 seconds").
    return {{EVMC_MSG("air-table pivot"), Environment::AirTable, core::ManeuverKind::Pivot, 1.53},
            {EVMC_MSG("air-table traversal"), Environment::AirTable, core::ManeuverKind::Traversal, 1.03},
            {EVMC_MSG("microgravity pivot"), Environment::Microgravity, core::ManeuverKind::Pivot, 1.13}};
}

core::ManeuverTiming scheduleOfLength(core::ManeuverKind kind, double total_s)
{
    core::ManeuverTiming t; // core's defaults give the proportions
    if (kind == core::ManeuverKind::Pivot) {
        const double k = total_s / (t.pivot_launch_s + t.pivot_travel_s + t.pivot_catch_s);
        t.pivot_launch_s *= k;
        t.pivot_travel_s *= k;
        t.pivot_catch_s *= k;
    } else {
        const double k = total_s / (t.traversal_launch_s + t.traversal_travel_s + t.traversal_catch_s);
        t.traversal_launch_s *= k;
        t.traversal_travel_s *= k;
        t.traversal_catch_s *= k;
    }
    return t;
}

CatchLimits catchLimits(const core::Script& script, core::ManeuverKind kind, const core::ManeuverTiming& timing,
                        const SimConfig& config, const ForceLaw& law, double tol)
{
    CatchLimits out;
    const bool pivot = kind == core::ManeuverKind::Pivot;
    auto launchCatches = [&](double v) {
        core::ManeuverTiming t = timing;
        (pivot ? t.pivot_launch_s : t.traversal_launch_s) = v;
        return runWith(script, t, config, law).ok();
    };
    auto travelCatches = [&](double v) {
        core::ManeuverTiming t = timing;
        (pivot ? t.pivot_travel_s : t.traversal_travel_s) = v;
        return runWith(script, t, config, law).ok();
    };
    out.min_launch_s = bisect(pivot ? timing.pivot_launch_s : timing.traversal_launch_s, tol, launchCatches, out.runs);
    out.min_travel_s = bisect(pivot ? timing.pivot_travel_s : timing.traversal_travel_s, tol, travelCatches, out.runs);
    return out;
}

std::vector<PaperRow> paperTable(const SimConfig& config, const ForceLaw& law, bool with_limits)
{
    std::vector<PaperRow> rows;
    for (const PaperCase& c : paperCases()) {
        SimConfig cfg = config;
        cfg.environment = c.environment;
        const core::Script s = c.kind == core::ManeuverKind::Pivot ? pivotPrimitive() : traversalPrimitive();
        PaperRow row;
        row.paper = c;
        row.timing = scheduleOfLength(c.kind, c.paper_schedule_s);
        row.result = runWith(s, row.timing, cfg, law);
        if (row.result.ok()) row.spare_s = c.paper_schedule_s - row.result.caught_s;
        const double travel_end = c.kind == core::ManeuverKind::Pivot
                                      ? row.timing.pivot_launch_s + row.timing.pivot_travel_s
                                      : row.timing.traversal_launch_s + row.timing.traversal_travel_s;
        row.wait_for_catch_s = row.result.arrival_s >= 0 ? travel_end - row.result.arrival_s : 0;
        if (with_limits) row.limits = catchLimits(s, c.kind, row.timing, cfg, law);
        rows.push_back(row);
    }
    return rows;
}

} // namespace evmc::preview
