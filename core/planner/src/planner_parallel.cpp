#include "evmc/planner/planner_parallel.h"

#include <algorithm>

namespace evmc::core {

ParallelSchedule parallelSchedule(const ReplayResult& replayed, double message_s)
{
    ParallelSchedule s;
    CellMap lastRound; // cell -> 1 + the last round that used it
    const std::size_t n = replayed.steps.size();
    s.round_of_step.resize(n);
    std::vector<Vec3i> cells;
    for (std::size_t k = 0; k < n; ++k) {
        const ResolvedManeuver& m = replayed.steps[k].maneuver;
        cells.clear();
        cells.push_back(m.from);
        cells.push_back(m.to);
        cells.insert(cells.end(), m.required_empty.begin(), m.required_empty.end());
        cells.insert(cells.end(), m.required_occupied.begin(), m.required_occupied.end());
        int round = 0;
        for (const Vec3i& c : cells) round = std::max(round, std::max(0, lastRound.find(c)));
        for (const Vec3i& c : cells) lastRound.set(c, round + 1);
        s.round_of_step[k] = round;
        s.rounds = std::max(s.rounds, round + 1);
    }
    // Per round: the messages of its maneuvers go out one by one; each maneuver starts when its
    // Launch commands are out, the round ends when the last one has finished and released.
    std::vector<double> roundMessages(s.rounds, 0), roundEnd(s.rounds, 0);
    std::vector<int> width(s.rounds, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const MagnetPlan& mp = replayed.steps[k].magnets;
        const int launch = static_cast<int>(mp.phases[0].assignments.size());
        int all = static_cast<int>(mp.release.size());
        for (const Phase& ph : mp.phases) all += static_cast<int>(ph.assignments.size());
        s.radio_messages += all;
        s.serial_s += mp.duration_s() + all * message_s;
        const int r = s.round_of_step[k];
        ++width[r];
        roundMessages[r] += launch;
        const double start = roundMessages[r] * message_s;
        roundEnd[r] = std::max(roundEnd[r], start + mp.duration_s() + (all - launch) * message_s);
    }
    for (int r = 0; r < s.rounds; ++r) {
        s.parallel_s += roundEnd[r];
        s.widest = std::max(s.widest, width[r]);
    }
    return s;
}

} // namespace evmc::core
