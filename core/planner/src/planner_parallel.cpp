#include "evmc/planner/planner_parallel.h"

#include "evmc/core/cell_map.h"

#include <algorithm>

namespace evmc::core {

namespace {

std::vector<Vec3i> cellsOf(const ResolvedManeuver& m)
{
    std::vector<Vec3i> cells{m.from, m.to};
    cells.insert(cells.end(), m.required_empty.begin(), m.required_empty.end());
    cells.insert(cells.end(), m.required_occupied.begin(), m.required_occupied.end());
    return cells;
}

// Each maneuver in the round after the last earlier one it shares a cell with, and not before
// earliest[k].
int assignRounds(const ReplayResult& replayed, const std::vector<int>& earliest, std::vector<int>& roundOf)
{
    CellMap lastRound; // cell -> 1 + the last round that used it
    int rounds = 0;
    for (std::size_t k = 0; k < replayed.steps.size(); ++k) {
        const std::vector<Vec3i> cells = cellsOf(replayed.steps[k].maneuver);
        int round = earliest[k];
        for (const Vec3i& c : cells) round = std::max(round, std::max(0, lastRound.find(c)));
        for (const Vec3i& c : cells) lastRound.set(c, round + 1);
        roundOf[k] = round;
        rounds = std::max(rounds, round + 1);
    }
    return rounds;
}

bool joined(const CellMap& occupied, std::size_t count, const Vec3i& any)
{
    if (count == 0) return true;
    CellMap seen;
    std::vector<Vec3i> stack{any};
    seen.set(any, 1);
    std::size_t reached = 1;
    while (!stack.empty()) {
        const Vec3i c = stack.back();
        stack.pop_back();
        for (const Vec3i& d : kFaceDirections) {
            const Vec3i n = c + d;
            if (occupied.find(n) == CellMap::kNone || seen.find(n) != CellMap::kNone) continue;
            seen.set(n, 1);
            ++reached;
            stack.push_back(n);
        }
    }
    return reached == count;
}

// Moves the cubes of `steps` in `occupied`, forwards (from -> to) or back; all leave before any
// lands, so their cells must be disjoint (one round, or one maneuver).
void move(const ReplayResult& replayed, const std::vector<std::size_t>& steps, CellMap& occupied, bool forwards)
{
    for (std::size_t k : steps)
        occupied.erase(forwards ? replayed.steps[k].maneuver.from : replayed.steps[k].maneuver.to);
    for (std::size_t k : steps)
        occupied.set(forwards ? replayed.steps[k].maneuver.to : replayed.steps[k].maneuver.from, 1);
}

// Whether the cubes that stay hold together with `movers` all in flight from `occupied`, and after
// they land; `occupied` is left as it was.
bool holdsTogether(const ReplayResult& replayed, const std::vector<std::size_t>& movers, CellMap& occupied,
                   std::size_t count)
{
    for (std::size_t k : movers) occupied.erase(replayed.steps[k].maneuver.from);
    // The pivot cube of a maneuver stays (the round's cells are disjoint).
    bool ok =
        joined(occupied, count - movers.size(), replayed.steps[movers.front()].maneuver.required_occupied.front());
    for (std::size_t k : movers) occupied.set(replayed.steps[k].maneuver.to, 1);
    ok = ok && joined(occupied, count, replayed.steps[movers.front()].maneuver.to);
    move(replayed, movers, occupied, false);
    return ok;
}

// The first round that does not hold together: the maneuvers that must wait (none when every
// round holds), and whether that is its first maneuver, which splits the robot alone.
struct Split {
    std::vector<std::size_t> wait;
    bool alone = false;
};

// Runs rounds on `occupied` (the configuration before round `from`), and leaves `occupied` and
// `from` at the start of the first round that does not hold together. Its maneuvers after the
// longest run of its own (in plan order) that holds wait, or its first alone when even that does
// not hold.
Split firstSplit(const ReplayResult& replayed, const std::vector<int>& roundOf, int rounds, CellMap& occupied,
                 std::size_t count, int& from)
{
    const std::size_t n = replayed.steps.size();
    std::vector<std::vector<std::size_t>> byRound(static_cast<std::size_t>(rounds));
    for (std::size_t k = 0; k < n; ++k)
        if (roundOf[k] >= from) byRound[static_cast<std::size_t>(roundOf[k])].push_back(k);
    for (; from < rounds; ++from) {
        const std::vector<std::size_t>& movers = byRound[static_cast<std::size_t>(from)];
        if (movers.empty()) continue;
        if (!holdsTogether(replayed, movers, occupied, count)) {
            std::vector<std::size_t> run{movers.front()};
            if (!holdsTogether(replayed, run, occupied, count)) return {run, true};
            std::size_t k = 1;
            for (; k < movers.size(); ++k) {
                run.push_back(movers[k]);
                if (!holdsTogether(replayed, run, occupied, count)) break;
            }
            return {{movers.begin() + static_cast<long>(k), movers.end()}, false};
        }
        move(replayed, movers, occupied, true);
    }
    return {};
}

} // namespace

ParallelSchedule parallelSchedule(const ReplayResult& replayed, double message_s)
{
    ParallelSchedule s;
    const std::size_t n = replayed.steps.size();
    s.round_of_step.resize(n);
    // Disjoint cells are not enough: with a round's cubes all in flight the others must hold
    // together, and rounds run maneuvers before earlier ones of the plan, in configurations the
    // plan never had (random 100-cube plans had rounds that split the robot). So the rounds are
    // run on the start, and where one splits it, some of its maneuvers wait (firstSplit; the
    // rounds before it stay as they are, so the run goes on from there). One maneuver per round
    // in plan order always holds (the plan's own configurations), and that is what stays if the
    // tries run out.
    CellMap occupied;
    std::size_t count = 0;
    for (const Cube& c : replayed.final.cubes()) {
        occupied.set(c.cell, 1);
        ++count;
    }
    for (std::size_t k = n; k-- > 0;) { // back to the start
        occupied.erase(replayed.steps[k].maneuver.to);
        occupied.set(replayed.steps[k].maneuver.from, 1);
    }
    const CellMap atStart = occupied;
    std::vector<int> earliest(n, 0);
    const std::size_t tries = std::max<std::size_t>(2000, 4 * n);
    int from = 0;
    bool holds = false;
    for (std::size_t t = 0; t < tries && !holds; ++t) {
        s.rounds = assignRounds(replayed, earliest, s.round_of_step);
        const Split split = firstSplit(replayed, s.round_of_step, s.rounds, occupied, count, from);
        holds = split.wait.empty();
        if (holds) break;
        if (!split.alone) {
            // Several in flight at once: those after the longest run that holds wait a round.
            for (std::size_t k : split.wait) earliest[k] = from + 1;
            continue;
        }
        // One that splits the robot on its own does so in a configuration the plan never had:
        // the later maneuvers that ran before it now wait until after it, and it waits for the
        // earlier ones that had not run yet.
        const std::size_t alone = split.wait.front();
        int lastEarlier = -1;
        for (std::size_t k = 0; k < alone; ++k)
            if (s.round_of_step[k] > from) lastEarlier = std::max(lastEarlier, s.round_of_step[k]);
        int changed = from;
        for (std::size_t k = alone + 1; k < n; ++k)
            if (s.round_of_step[k] < from) {
                earliest[k] = std::max(earliest[k], from + 1);
                changed = std::min(changed, s.round_of_step[k]);
            }
        if (lastEarlier >= 0) earliest[alone] = lastEarlier + 1;
        // The rounds from the first one that lost a maneuver change (none before it depends on
        // those): the configuration before it, and the run goes on from there.
        occupied = atStart;
        for (std::size_t k = 0; k < n; ++k) // one at a time: a cell may be left and taken again
            if (s.round_of_step[k] < changed) move(replayed, {k}, occupied, true);
        from = changed;
    }
    if (!holds) {
        for (std::size_t k = 0; k < n; ++k) s.round_of_step[k] = static_cast<int>(k);
        s.rounds = static_cast<int>(n);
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
