// The paper's experiments as the physics sees them (docs/preview.md, "The paper's cases"). The paper
// ran open-loop schedules whose lengths it reports, 1.53 s (air-table pivot), 1.03 s (air-table
// traversal) and 1.13 s (microgravity pivot): programmed durations, not measured swings. Each case
// runs the paper's primitive (two cubes for the pivot, three for the traversal) in its environment on
// a schedule of that length and reports what the physics makes of it: the swing, whether and when the
// mover is caught, how much of the schedule is left, and the shortest launch pulse and travel phase
// that still catch. Nothing is tuned per case, and nothing is fitted to the paper's numbers.
#pragma once

#include "evmc/core/magnet_assignment.h"
#include "evmc/core/script.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

#include <string>
#include <vector>

namespace evmc::preview {

// The paper's primitives: cube 2 pivots onto cube 1; cube 3 traverses from cube 1 onto cube 2.
core::Script pivotPrimitive();
core::Script traversalPrimitive();

struct PaperCase {
    std::string name; // "air-table pivot"
    Environment environment = Environment::AirTable;
    core::ManeuverKind kind = core::ManeuverKind::Pivot;
    double paper_schedule_s = 0; // the paper's number: the length of its programmed schedule
};
std::vector<PaperCase> paperCases();

// A schedule of `total_s` with core's default launch : travel : catch proportions (the paper gives
// only the total; the split is ours, 0.20 : 1.00 : 0.30 for pivots, 0.15 : 0.60 : 0.25 for traversals).
core::ManeuverTiming scheduleOfLength(core::ManeuverKind kind, double total_s);

// Shortest launch pulse (travel and catch as given) and shortest travel phase (launch and catch as
// given) that still end in a catch, by bisection to `tolerance_s`. When the given value does not
// catch, the largest catching value on a grid of sixteenths below it starts the bisection; -1 when
// none catches. The bisection finds one boundary between 0 and that value (it assumes a single one).
struct CatchLimits {
    double min_launch_s = -1;
    double min_travel_s = -1;
    int runs = 0; // simulations spent
};
CatchLimits catchLimits(const core::Script& script, core::ManeuverKind kind, const core::ManeuverTiming& timing,
                        const SimConfig& config, const ForceLaw& law, double tolerance_s = 1e-3);

struct PaperRow {
    PaperCase paper;
    core::ManeuverTiming timing; // what ran
    ManeuverResult result;
    // Schedule length minus the time the catch bond formed (> 0: caught with that much to spare);
    // -1 when not caught.
    double spare_s = -1;
    // Travel phase end minus the swing: how long the mover waited at the destination for the Catch
    // phase (< 0: it arrived after the Catch phase began).
    double wait_for_catch_s = 0;
    CatchLimits limits;
};

// `config.environment` is replaced by each case's, and the launch pulse is the schedule's
// (config.launch_pulse_s is ignored). `with_limits`: also bisect the shortest phases (about 20 runs per case).
std::vector<PaperRow> paperTable(const SimConfig& config, const ForceLaw& law, bool with_limits = true);

} // namespace evmc::preview
