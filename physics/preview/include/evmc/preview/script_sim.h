// A script's maneuvers through the physics preview, one after the other.
//
// The magnets follow core's replay (core::replay / assignMagnets) with the script's timing, except
// the launching pulse when SimConfig::launch_pulse_s is set (>= 0): then it is that for every maneuver.
// Each maneuver starts from the lattice core's rules give (cubes exactly on their cells, at rest),
// so one maneuver's small residual motion does not leak into the next; a failed maneuver ends the run.
#pragma once

#include "evmc/core/script.h"
#include "evmc/preview/force_law.h"
#include "evmc/preview/sim_config.h"
#include "evmc/preview/sim_result.h"

#include <functional>
#include <optional>

namespace evmc::preview {

struct RunOptions {
    std::optional<int> only_step; // 0-based; nullopt: every step
    bool stop_at_failure = true;
    // Called after each maneuver (progress in the GUI); return false to stop.
    std::function<bool(const ManeuverResult&)> progress;
};

// The timing the preview runs a script with (the script's, with SimConfig::launch_pulse_s when set).
core::ManeuverTiming previewTiming(const core::ManeuverTiming& script_timing, const SimConfig& config);

RunResult simulateScript(const core::Script& script, const SimConfig& config, const ForceLaw& law,
                         const RunOptions& options = {});

} // namespace evmc::preview
