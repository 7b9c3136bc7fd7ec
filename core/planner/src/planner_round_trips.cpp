// Shortening a legal plan by dropping a cube's round trips, checked by core's own rules
// (planner.h: dropRoundTrips()).
#include "evmc/planner/planner.h"

#include <algorithm>
#include <ctime>
#include <unordered_map>

namespace evmc::core {

int dropRoundTrips(const Lattice& start, std::vector<ManeuverRequest>& steps, double budget_s,
                   const std::atomic<bool>* cancel)
{
    const std::clock_t began = std::clock();
    auto spent = [&] { return static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC; };
    const std::size_t before = steps.size();
    // One replay checks the plan and finds where it ends; a round below replays it twice (where
    // each cube stood, then the plan without the trip), so none starts that would end past the
    // budget (a replay of a 77,000-maneuver plan at 10,000 cubes takes seconds).
    Lattice end = start;
    for (const ManeuverRequest& q : steps) {
        const Resolution res = resolve(end, q);
        if (!res.ok()) return 0; // not a legal plan: leave it alone
        apply(end, *res.maneuver);
    }
    const double replay_s = spent();
    auto replays = [&](const std::vector<ManeuverRequest>& candidate) {
        Lattice l = start;
        for (const ManeuverRequest& q : candidate) {
            const Resolution res = resolve(l, q);
            if (!res.ok()) return false;
            apply(l, *res.maneuver);
        }
        return l == end;
    };
    std::vector<std::pair<int, int>> failed; // (first, last) trips already tried in vain
    for (;;) {
        if (spent() + 2 * replay_s > budget_s) break;
        if (cancel && cancel->load(std::memory_order_relaxed)) break;
        // Where each cube stood before each of its moves.
        Lattice l = start;
        std::unordered_map<int, std::unordered_map<Vec3i, int, Vec3iHash>> firstAt; // cube -> cell -> step
        int bestFirst = -1, bestLast = -1, bestMoves = 0;
        std::unordered_map<int, int> movesOf;
        std::vector<int> moveIndex(steps.size());
        for (std::size_t k = 0; k < steps.size(); ++k) {
            const int id = steps[k].cube_id;
            const Resolution res = resolve(l, steps[k]);
            if (!res.ok()) return 0; // cannot happen: only legal plans get here
            moveIndex[k] = movesOf[id]++;
            firstAt[id].emplace(res.maneuver->from, static_cast<int>(k));
            apply(l, *res.maneuver);
            const auto it = firstAt[id].find(res.maneuver->to);
            if (it == firstAt[id].end()) continue;
            const int moves = moveIndex[k] - moveIndex[it->second] + 1;
            const std::pair<int, int> trip{it->second, static_cast<int>(k)};
            if (moves > bestMoves && std::find(failed.begin(), failed.end(), trip) == failed.end()) {
                bestMoves = moves;
                bestFirst = trip.first;
                bestLast = trip.second;
            }
        }
        if (bestFirst < 0) break;
        const int id = steps[static_cast<std::size_t>(bestFirst)].cube_id;
        std::vector<ManeuverRequest> candidate;
        for (int k = 0; k < static_cast<int>(steps.size()); ++k)
            if (k < bestFirst || k > bestLast || steps[static_cast<std::size_t>(k)].cube_id != id)
                candidate.push_back(steps[static_cast<std::size_t>(k)]);
        if (replays(candidate)) {
            steps = std::move(candidate);
            failed.clear();
        } else {
            failed.push_back({bestFirst, bestLast});
        }
    }
    return static_cast<int>(before - steps.size());
}

} // namespace evmc::core
