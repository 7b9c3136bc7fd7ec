#include "evmc/core/command_schedule.h"

#include "evmc/protocol/command.h"

#include <algorithm>

namespace evmc::core {

std::optional<std::int16_t> encodeAssignment(const MagnetAssignment& a)
{
    if (a.cube_id < 1 || a.cube_id > evmc::protocol::kMaxCubeId) return std::nullopt;
    std::int16_t w = 0;
    if (!evmc::protocol::encodeMagnetCommand(static_cast<std::uint16_t>(a.cube_id),
                                             static_cast<std::uint8_t>(a.magnet_id),
                                             static_cast<std::int8_t>(a.polarity), &w))
        return std::nullopt;
    return w;
}

ScheduleResult commandSchedule(const ReplayResult& replayed, int end_step)
{
    ScheduleResult out;
    for (const ReplayStep& s : replayed.steps) {
        if (s.index >= end_step) break;
        double t = s.start_s;
        auto emit = [&](const std::vector<MagnetAssignment>& list, PhaseKind phase, bool release, double at) {
            for (const MagnetAssignment& a : list) {
                TimedCommand c;
                c.time_s = at;
                c.step = s.index;
                c.phase = phase;
                c.release = release;
                c.assignment = a;
                if (auto w = encodeAssignment(a))
                    c.word = *w;
                else if (std::find(out.unaddressable_cubes.begin(), out.unaddressable_cubes.end(), a.cube_id) ==
                         out.unaddressable_cubes.end())
                    out.unaddressable_cubes.push_back(a.cube_id);
                out.commands.push_back(c);
            }
        };
        for (const Phase& p : s.magnets.phases) {
            emit(p.assignments, p.kind, false, t);
            t += p.duration_s;
        }
        emit(s.magnets.release, PhaseKind::Catch, true, t);
    }
    return out;
}

} // namespace evmc::core
