// A script as the transmitter's timed queue: every magnet command of the replayed script in its
// message slot (slot_ms each, counted from the trigger).
#pragma once

#include "evmc/core/command_schedule.h"
#include "evmc/core/script.h"
#include "evmc/protocol/messages.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace evmc::app::link {

struct LinkSchedule {
    int slot_ms = evmc::protocol::kDefaultSlotMs;
    std::vector<evmc::protocol::ScheduleEntry> entries; // in sending order
    std::vector<core::TimedCommand> commands;           // the same, with their origin
    int total_slots = 0;                                // the slot after the last entry
    double duration_s = 0;                              // of the replayed script (or step)
    QStringList errors;                                 // empty when the schedule can be sent
    bool illegal_step = false;                          // the error is an illegal maneuver (exit code 1 in the CLI)
    bool ok() const { return errors.isEmpty(); }
};

// `only_step` (0-based) restricts the schedule to one maneuver, shifted to start at slot 0.
LinkSchedule buildLinkSchedule(const core::Script& script, int slot_ms, std::optional<int> only_step = std::nullopt);

// The same from an already computed command list (slot = round(time / slot)).
LinkSchedule scheduleFromCommands(const std::vector<core::TimedCommand>& commands, int slot_ms, double duration_s);

} // namespace evmc::app::link
