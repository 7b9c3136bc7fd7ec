// Magnet timelines for the end-to-end tests: what a schedule should do to the cubes' magnets, and
// what the emulator recorded.
#pragma once

#include "evmc/link/link_schedule.h"

#include <QString>

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace evmc::test {

struct MagnetChange {
    int t_ms = 0; // from the trigger (expected) or from the emulator's start (recorded)
    int cube = 0, magnet = 0, polarity = 0, duty = 0;
    int slot = -1; // the transmitter's message slot (-1: not recorded)
};

// The changes the script's magnet assignments (core's, not decoded words) make at the
// transmitter's documented pace: at most 8 commands per slot, in order.
std::vector<MagnetChange> expectedChanges(const app::link::LinkSchedule& s);

// The emulator's --record CSV; nullopt when it cannot be read.
std::optional<std::vector<MagnetChange>> readRecord(const QString& path);

// The time of the first events-CSV row with this event and detail (detail prefix), or -1.
int eventTime(const QString& events_path, const QString& event, const QString& detail_prefix = {});

using MagnetKey = std::pair<int, int>; // cube, magnet
std::map<MagnetKey, std::vector<MagnetChange>> byMagnet(const std::vector<MagnetChange>& changes);

// The state of every magnet at time t (changes at exactly t included).
std::map<MagnetKey, MagnetChange> stateAt(const std::vector<MagnetChange>& changes, int t_ms);

} // namespace evmc::test
