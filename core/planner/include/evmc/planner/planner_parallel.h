// How many maneuvers of a plan could run at once. Two maneuvers are independent when their cell
// sets (the cube's cells before and after, the cells it sweeps, its pivot and catching cubes) are
// disjoint; a maneuver runs in the round after the last earlier maneuver it is not independent of,
// so the order of dependent maneuvers is kept, and a round's cubes all in flight at once leave the
// others joined, during the round and after it (planner_parallel.cpp). Every magnet command is one radio message of 20 ms
// (facts.md section 4), so the maneuvers of a round start one after the other as their Launch
// commands go out.
#pragma once

#include "evmc/core/replay.h"

#include <vector>

namespace evmc::core {

struct ParallelSchedule {
    std::vector<int> round_of_step; // 0-based round of each maneuver
    int rounds = 0;
    int widest = 0;         // most maneuvers in one round
    int radio_messages = 0; // every magnet switch of the plan, releases included
    double serial_s = 0;    // one maneuver after the other, messages included
    double parallel_s = 0;  // round after round
};

ParallelSchedule parallelSchedule(const ReplayResult& replayed, double message_s = 0.020);

} // namespace evmc::core
