#include "evmc/preview/script_sim.h"

#include "evmc/core/replay.h"
#include "evmc/preview/maneuver_sim.h"

#include <chrono>

namespace evmc::preview {

core::ManeuverTiming previewTiming(const core::ManeuverTiming& t, const SimConfig& config)
{
    core::ManeuverTiming out = t;
    if (config.launch_pulse_s >= 0) {
        out.pivot_launch_s = config.launch_pulse_s;
        out.traversal_launch_s = config.launch_pulse_s;
    }
    return out;
}

RunResult simulateScript(const core::Script& script, const SimConfig& config, const ForceLaw& law,
                         const RunOptions& options)
{
    const auto wall0 = std::chrono::steady_clock::now();
    RunResult out;
    core::Script timed = script;
    timed.timing = previewTiming(script.timing, config);
    const core::ReplayResult replayed = core::replay(timed);
    out.initial_poses = latticePoses(script.initialLattice(), config.cube_size_m);
    if (!law) {
        out.error = core::Message{EVMC_MSG("no force model is available for the physics preview"), {}};
        return out;
    }
    if (options.only_step && (*options.only_step < 0 || *options.only_step >= static_cast<int>(script.steps.size()))) {
        out.error = core::Message{EVMC_MSG("step %1 does not exist: the script has %2 step(s)"),
                                  {std::to_string(*options.only_step + 1), std::to_string(script.steps.size())}};
        return out;
    }
    if (options.only_step && *options.only_step >= static_cast<int>(replayed.steps.size())) {
        out.illegal_step = true;
        out.error_step = replayed.failed_index;
        out.error = core::Message{EVMC_MSG("step %1 cannot run: step %2 is illegal (%3)"),
                                  {std::to_string(*options.only_step + 1), std::to_string(replayed.failed_index + 1),
                                   replayed.failure ? replayed.failure->message().format() : std::string()}};
        return out;
    }
    core::Lattice lattice = script.initialLattice();
    for (const core::ReplayStep& step : replayed.steps) {
        const bool wanted = !options.only_step || *options.only_step == step.index;
        if (wanted) {
            if (auto problem = checkEnvironment(lattice, step.maneuver, config.environment)) {
                out.error = core::Message{EVMC_MSG("step %1: %2"), {std::to_string(step.index + 1), problem->format()}};
                out.error_step = step.index;
                break;
            }
            ManeuverInput in{&lattice, &step.maneuver, &step.magnets, step.index,
                             options.only_step ? 0.0 : step.start_s};
            out.maneuvers.push_back(simulateManeuver(in, config, law));
            const ManeuverResult& r = out.maneuvers.back();
            // The run lasts until its last sample (the schedule's end, or the failure's aftermath).
            out.duration_s = r.samples.empty() ? r.start_s : r.samples.back().t_s;
            if (options.progress && !options.progress(r)) break;
            if (!r.ok() && options.stop_at_failure) break;
        }
        core::apply(lattice, step.maneuver);
        if (options.only_step && step.index >= *options.only_step) break;
    }
    if (!out.error && replayed.failure && !options.only_step && out.ok()) {
        out.illegal_step = true;
        out.error_step = replayed.failed_index;
        out.error = core::Message{EVMC_MSG("step %1 is illegal: %2"),
                                  {std::to_string(replayed.failed_index + 1), replayed.failure->message().format()}};
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
}

} // namespace evmc::preview
