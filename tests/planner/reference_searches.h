// The planner's searches as they were before session 22 made them faster: the order in which they
// reach cells, and so the trips and plans they find, must stay the same (planner_grid_test.cpp),
// and the planner benchmark times them as the baselines. ReferenceDijkstra: TripSearch::run() over
// std::priority_queue (now a radix heap); ReferenceAStar: TripSearch::toward() with the estimate
// computed at every pop (now the item carries its cost); reference::Beam: the beam search over
// every cube and target cell (now over the cubes that may move and the cells they may fill).
#pragma once

#include "planner_grid.h"
#include "planner_problem.h"
#include "planner_trips.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <queue>
#include <random>
#include <unordered_set>
#include <utility>
#include <vector>

namespace evmc::core::test {

// The marks of both searches: as TripSearch, the arrays are sized once per grid and marked by a
// stamp per search.
struct SearchMarks {
    std::vector<int> dist, parent, stamp;
    int epoch = 0;
    // A new search from `home` (cost 0, no parent).
    void start(const planner_detail::Grid& g, int home)
    {
        const auto n = static_cast<std::size_t>(g.size());
        if (dist.size() != n) {
            dist.assign(n, 0);
            parent.assign(n, -1);
            stamp.assign(n, 0);
            epoch = 0;
        }
        ++epoch;
        stamp[static_cast<std::size_t>(home)] = epoch;
        dist[static_cast<std::size_t>(home)] = 0;
        parent[static_cast<std::size_t>(home)] = -1;
    }
};

struct ReferenceDijkstra : SearchMarks {
    // The cells settled from the cube at `home` (home left out), in order, with their costs;
    // extra() adds to each move's cost.
    template <class Extra> std::vector<std::pair<int, int>> run(planner_detail::Grid& g, int home, Extra&& extra)
    {
        start(g, home);
        std::vector<std::pair<int, int>> settled;
        const int slot = g.at(home);
        g.clear(home);
        std::priority_queue<std::pair<int, int>, std::vector<std::pair<int, int>>, std::greater<>> queue;
        queue.push({0, home});
        while (!queue.empty()) {
            const auto [cost, cell] = queue.top();
            queue.pop();
            if (cost != dist[static_cast<std::size_t>(cell)]) continue;
            if (cell != home) settled.emplace_back(cell, cost);
            for (int m = 0; m < 6; ++m) {
                bool trav = false;
                const int dest = g.legal(cell, m, &trav);
                if (dest < 0) continue;
                const int next =
                    cost + planner_detail::kMoveCost + (trav ? planner_detail::kTraversalCost : 0) + extra();
                const auto d = static_cast<std::size_t>(dest);
                if (stamp[d] == epoch && dist[d] <= next) continue;
                stamp[d] = epoch;
                dist[d] = next;
                parent[d] = cell;
                queue.push({next, dest});
            }
        }
        g.set(home, slot);
        return settled;
    }
};

// toward() with the sharper estimate: the cells taken from the queue, in order, and whether the
// goal was found (parent: the way).
struct ReferenceAStar : SearchMarks {
    std::vector<int> run(planner_detail::Grid& g, int home, int goal, int maxCost, bool& found)
    {
        using planner_detail::kMoveCost;
        using planner_detail::kTraversalCost;
        start(g, home);
        const Vec3i to = g.cell(goal);
        auto estimate = [&](int cell) {
            const Vec3i d = g.cell(cell) - to;
            const int ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
            const int l1 = ax + ay + az;
            return std::max({ax, ay, az, (l1 + 1) / 2}) * kMoveCost + ((l1 & 1) ? kTraversalCost : 0);
        };
        const int slot = g.at(home);
        g.clear(home);
        constexpr int kTieBits = 17;
        auto key = [&](int f, int h) {
            return (static_cast<long long>(f) << kTieBits) | std::min(h, (1 << kTieBits) - 1);
        };
        std::priority_queue<std::pair<long long, int>, std::vector<std::pair<long long, int>>, std::greater<>> queue;
        queue.push({key(estimate(home), estimate(home)), home});
        found = false;
        std::vector<int> expanded;
        while (!queue.empty()) {
            const auto [k, cell] = queue.top();
            queue.pop();
            const int cost = dist[static_cast<std::size_t>(cell)];
            if ((k >> kTieBits) != cost + estimate(cell)) continue;
            expanded.push_back(cell);
            if (cell == goal) {
                found = true;
                break;
            }
            for (int m = 0; m < 6; ++m) {
                bool trav = false;
                const int dest = g.legal(cell, m, &trav);
                if (dest < 0) continue;
                const int next = cost + kMoveCost + (trav ? kTraversalCost : 0);
                const auto d = static_cast<std::size_t>(dest);
                const int h = estimate(dest);
                if (next + h > maxCost || (stamp[d] == epoch && dist[d] <= next)) continue;
                stamp[d] = epoch;
                dist[d] = next;
                parent[d] = cell;
                queue.push({key(next + h, h), dest});
            }
        }
        g.set(home, slot);
        return expanded;
    }
};

} // namespace evmc::core::test

namespace evmc::core::planner_detail::reference {

// planner_beam.cpp's Beam as it was at 92085b7, unchanged.
struct BeamState {
    std::vector<int> cells; // slot -> cell
    std::vector<Step> steps;
    int cost = 0;     // moves * kMoveCost + traversals * kTraversalCost
    int estimate = 0; // cost + lower bound of what remains
};

class Beam {
public:
    Beam(Problem& p, Watch& w) : p_(p), watch_(w), n_(static_cast<int>(p.cell_of.size()))
    {
        std::mt19937_64 rng(777);
        zobrist_.resize(static_cast<std::size_t>(p.grid.size()) * 8);
        for (auto& z : zobrist_) z = rng();
        for (int c = 0; c < p.grid.size(); ++c)
            if (p.want[c] >= 0) targets_.push_back(c);
    }

    std::vector<Step> run(int width, int limitCost, double deadline_s);

private:
    void load(const std::vector<int>& cells)
    {
        for (int s = 0; s < n_; ++s) p_.grid.clear(p_.cell_of[s]);
        for (int s = 0; s < n_; ++s) {
            p_.cell_of[s] = cells[s];
            p_.grid.set(cells[s], s);
        }
    }
    std::uint64_t key(const std::vector<int>& cells) const
    {
        std::uint64_t h = 0;
        for (int s = 0; s < n_; ++s) h ^= zobrist_[static_cast<std::size_t>(cells[s]) * 8 + (p_.type_of[s] & 7)];
        return h;
    }
    int lowerBound() const
    {
        int b = 0;
        for (int s = 0; s < n_; ++s) {
            if (p_.matched(s)) continue;
            int best = 1 << 20;
            const Vec3i c = p_.grid.cell(p_.cell_of[s]);
            for (int t : targets_) {
                if (p_.want[t] != p_.type_of[s]) continue;
                const int holder = p_.grid.at(t);
                if (holder >= 0 && p_.matched(holder)) continue;
                const Vec3i d = p_.grid.cell(t) - c;
                const int ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
                best = std::min(best, std::max({ax, ay, az, (ax + ay + az + 1) / 2}));
            }
            b += best;
        }
        return b * kMoveCost;
    }
    // Every trip of cube `slot` into an unfilled target cell of its type, as children of `from`.
    void trips(const BeamState& from, int slot, std::vector<BeamState>& out);

    Problem& p_;
    Watch& watch_;
    int n_;
    TripSearch trips_;
    std::vector<std::uint64_t> zobrist_;
    std::vector<int> targets_;
};

inline void Beam::trips(const BeamState& from, int slot, std::vector<BeamState>& out)
{
    std::vector<int> goals;
    // The search stops once every unfilled cell of the type is reached: on a large grid (windows
    // of a large plan) the free space around is much larger than the way to a few cells.
    int open = 0;
    for (int t : targets_) open += p_.want[t] == p_.type_of[slot] && !p_.grid.occupied(t);
    trips_.run(p_.grid, p_.cell_of[slot], [&](int cell, int) {
        if (p_.want[cell] != p_.type_of[slot]) return false;
        goals.push_back(cell);
        return --open == 0;
    });
    for (int goal : goals) {
        BeamState child;
        child.cells = from.cells;
        child.cells[slot] = goal;
        child.steps = from.steps;
        const std::vector<Step> trip = trips_.path(slot, goal);
        child.steps.insert(child.steps.end(), trip.begin(), trip.end());
        child.cost = from.cost + trips_.cost(goal);
        out.push_back(std::move(child));
    }
}

inline std::vector<Step> Beam::run(int width, int limitCost, double deadline_s)
{
    const std::vector<int> home = p_.cell_of;
    std::vector<BeamState> beam(1);
    beam[0].cells = home;
    std::vector<Step> best;
    int bestCost = limitCost;
    while (!beam.empty() && watch_.cpu() < deadline_s && watch_.poll(n_, static_cast<int>(best.size()))) {
        std::vector<BeamState> next;
        std::unordered_set<std::uint64_t> seen;
        for (const BeamState& st : beam) {
            load(st.cells);
            if (p_.countMatched() == n_) continue;
            const std::vector<char> art = articulationPoints(p_.grid, p_.cell_of);
            std::vector<BeamState> children;
            for (int s = 0; s < n_; ++s)
                if (!art[s] && !p_.matched(s)) trips(st, s, children);
            for (BeamState& c : children) {
                if (c.cost >= bestCost || !seen.insert(key(c.cells)).second) continue;
                load(c.cells);
                if (p_.countMatched() == n_) {
                    bestCost = c.cost;
                    best = c.steps;
                    continue;
                }
                c.estimate = c.cost + lowerBound();
                if (c.estimate >= bestCost) continue;
                next.push_back(std::move(c));
            }
        }
        std::sort(next.begin(), next.end(),
                  [](const BeamState& a, const BeamState& b) { return a.estimate < b.estimate; });
        if (static_cast<int>(next.size()) > width) next.resize(width);
        beam = std::move(next);
    }
    load(home);
    return best;
}

} // namespace evmc::core::planner_detail::reference
