// TripSearch's searches as they were before session 22 made them faster: the order in which they
// reach cells, and so the trips they find, must stay the same (planner_grid_test.cpp), and the
// planner benchmark times them as the baselines. ReferenceDijkstra: run() over std::priority_queue
// (now a radix heap); ReferenceAStar: toward() with the estimate computed at every pop (now the
// item carries its cost).
#pragma once

#include "planner_grid.h"
#include "planner_trips.h"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace evmc::core::test {

struct ReferenceDijkstra {
    std::vector<int> dist, parent, stamp;
    int epoch = 0;
    // The cells settled from the cube at `home` (home left out), in order, with their costs;
    // extra() adds to each move's cost. As TripSearch, the arrays are sized once per grid and
    // marked by a stamp per search.
    template <class Extra> std::vector<std::pair<int, int>> run(planner_detail::Grid& g, int home, Extra&& extra)
    {
        const auto n = static_cast<std::size_t>(g.size());
        if (dist.size() != n) {
            dist.assign(n, 0);
            parent.assign(n, -1);
            stamp.assign(n, 0);
            epoch = 0;
        }
        ++epoch;
        std::vector<std::pair<int, int>> settled;
        const int slot = g.at(home);
        g.clear(home);
        std::priority_queue<std::pair<int, int>, std::vector<std::pair<int, int>>, std::greater<>> queue;
        stamp[static_cast<std::size_t>(home)] = epoch;
        dist[static_cast<std::size_t>(home)] = 0;
        parent[static_cast<std::size_t>(home)] = -1;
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
struct ReferenceAStar {
    std::vector<int> dist, parent, stamp;
    int epoch = 0;
    std::vector<int> run(planner_detail::Grid& g, int home, int goal, int maxCost, bool& found)
    {
        using planner_detail::kMoveCost;
        using planner_detail::kTraversalCost;
        const auto n = static_cast<std::size_t>(g.size());
        if (dist.size() != n) {
            dist.assign(n, 0);
            parent.assign(n, -1);
            stamp.assign(n, 0);
            epoch = 0;
        }
        ++epoch;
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
        stamp[static_cast<std::size_t>(home)] = epoch;
        dist[static_cast<std::size_t>(home)] = 0;
        parent[static_cast<std::size_t>(home)] = -1;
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
