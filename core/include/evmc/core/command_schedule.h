// A replayed script as the timed list of 16-bit radio commands that carries it out.
#pragma once

#include "evmc/core/replay.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace evmc::core {

struct TimedCommand {
    double time_s = 0; // when the phase that issues it starts, from the start of the script
    int step = 0;      // 0-based maneuver index
    PhaseKind phase = PhaseKind::Launch;
    bool release = false; // the all-off at the end of Catch
    MagnetAssignment assignment;
    std::int16_t word = 0; // firmware/common/command.h encoding
};

// The command word for one assignment; nullopt if it cannot be addressed (cube ID above 511).
std::optional<std::int16_t> encodeAssignment(const MagnetAssignment& a);

struct ScheduleResult {
    std::vector<TimedCommand> commands;
    std::vector<int> unaddressable_cubes; // cube IDs the 16-bit word cannot carry
};

// The commands of the steps before `end_step` (all by default).
ScheduleResult commandSchedule(const ReplayResult& replayed, int end_step = std::numeric_limits<int>::max());

} // namespace evmc::core
