#include "evmc/link/link_schedule.h"

#include "link_text.h"

#include "evmc/core/replay.h"

#include <algorithm>
#include <cmath>

namespace evmc::app::link {

LinkSchedule scheduleFromCommands(const std::vector<core::TimedCommand>& commands, int slot_ms, double duration_s)
{
    LinkSchedule s;
    s.slot_ms = slot_ms;
    s.duration_s = duration_s;
    if (slot_ms < evmc::protocol::kMinSlotMs || slot_ms > 255) {
        s.errors << Text::tr("message slot %1 ms is outside %2..255 ms").arg(slot_ms).arg(evmc::protocol::kMinSlotMs);
        return s;
    }
    for (const core::TimedCommand& c : commands) {
        const long long slot = std::llround(c.time_s * 1000.0 / slot_ms);
        if (slot > 65535) {
            s.errors << Text::tr("step %1 starts after slot 65535 (%2 s at %3 ms per slot): the schedule is too long")
                            .arg(c.step + 1)
                            .arg(c.time_s, 0, 'f', 2)
                            .arg(slot_ms);
            return s;
        }
        evmc::protocol::ScheduleEntry e{};
        e.slot = static_cast<std::uint16_t>(slot);
        e.word = c.word;
        e.duty = static_cast<std::uint8_t>(c.assignment.polarity == 0 ? 0 : std::clamp(c.assignment.duty, 0, 255));
        s.entries.push_back(e);
        s.commands.push_back(c);
        s.total_slots = std::max(s.total_slots, static_cast<int>(slot) + 1);
    }
    return s;
}

LinkSchedule buildLinkSchedule(const core::Script& script, int slot_ms, std::optional<int> only_step)
{
    const core::ReplayResult r = core::replay(script);
    const core::ScheduleResult sched = core::commandSchedule(r);
    LinkSchedule out;
    if (!r.ok()) {
        out.errors
            << Text::tr("step %1 of the script is illegal; only complete scripts are sent").arg(r.failed_index + 1);
        out.illegal_step = true;
        return out;
    }
    if (!sched.unaddressable_cubes.empty()) {
        QStringList ids;
        for (int id : sched.unaddressable_cubes) ids << QString::number(id);
        out.errors << Text::tr("cube IDs above 511 cannot be addressed by the 16-bit command: %1")
                          .arg(ids.join(QStringLiteral(", ")));
        return out;
    }
    std::vector<core::TimedCommand> commands;
    double duration = r.duration_s;
    if (only_step) {
        if (*only_step < 0 || *only_step >= static_cast<int>(r.steps.size())) {
            out.errors << Text::tr("there is no step %1 (the script has %2)").arg(*only_step + 1).arg(r.steps.size());
            return out;
        }
        const core::ReplayStep& st = r.steps[static_cast<std::size_t>(*only_step)];
        for (core::TimedCommand c : sched.commands)
            if (c.step == *only_step) {
                c.time_s -= st.start_s;
                commands.push_back(c);
            }
        duration = st.magnets.duration_s();
    } else {
        commands = sched.commands;
    }
    return scheduleFromCommands(commands, slot_ms, duration);
}

} // namespace evmc::app::link
