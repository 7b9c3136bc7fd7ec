#include "planner_trips.h"

#include <algorithm>
#include <cstdlib>
#include <queue>

namespace evmc::core::planner_detail {

void TripSearch::size(const Grid& g)
{
    const std::size_t n = static_cast<std::size_t>(g.size());
    if (dist_.size() == n) return;
    dist_.assign(n, 0);
    stamp_.assign(n, 0);
    parent_.assign(n, -1);
    via_.assign(n, 0);
    trav_.assign(n, 0);
    epoch_ = 0;
}

bool TripSearch::toward(Grid& g, int home, int goal, int maxCost)
{
    size(g);
    const Vec3i to = g.cell(goal);
    auto estimate = [&](int cell) {
        const Vec3i d = g.cell(cell) - to;
        const int ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
        const int l1 = ax + ay + az;
        return std::max({ax, ay, az, (l1 + 1) / 2}) * kMoveCost + (sharp_ && (l1 & 1) ? kTraversalCost : 0);
    };
    const int slot = g.at(home);
    g.clear(home);
    home_ = home;
    ++epoch_;
    constexpr int kTieBits = 17;
    auto key = [&](int f, int h) {
        const long long tie = sharp_ ? std::min(h, (1 << kTieBits) - 1) : 0;
        return (static_cast<long long>(f) << kTieBits) | tie;
    };
    // Cost + estimate (then the estimate), cell, in that order; and the cost it was pushed with,
    // which tells a stale item without the estimate's divisions (its cell's estimate is fixed, so
    // the item's key is stale exactly when that cost is).
    struct Item {
        long long order;
        int cell, cost;
        bool operator>(const Item& o) const { return order != o.order ? order > o.order : cell > o.cell; }
    };
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    stamp_[static_cast<std::size_t>(home)] = epoch_;
    dist_[static_cast<std::size_t>(home)] = 0;
    parent_[static_cast<std::size_t>(home)] = -1;
    queue.push({key(estimate(home), estimate(home)), home, 0});
    bool found = false;
    while (!queue.empty()) {
        const Item top = queue.top();
        queue.pop();
        const int cell = top.cell;
        const int cost = dist_[static_cast<std::size_t>(cell)];
        if (top.cost != cost) continue;
        ++expanded_;
        if (cell == goal) {
            found = true;
            break;
        }
        for (int m = 0; m < 6; ++m) {
            bool trav = false;
            const int dest = g.legal(cell, m, &trav);
            if (dest < 0) continue;
            const int next = cost + kMoveCost + (trav ? kTraversalCost : 0);
            const std::size_t d = static_cast<std::size_t>(dest);
            if (stamp_[d] == epoch_ && dist_[d] <= next) continue;
            const int h = estimate(dest);
            if (next + h > maxCost) continue;
            stamp_[d] = epoch_;
            dist_[d] = next;
            parent_[d] = cell;
            via_[d] = static_cast<std::uint8_t>(m);
            trav_[d] = trav;
            queue.push({key(next + h, h), dest, next});
        }
    }
    g.set(home, slot);
    return found;
}

std::vector<Step> TripSearch::path(int slot, int cell) const
{
    std::vector<Step> out;
    for (int c = cell; c != home_; c = parent_[static_cast<std::size_t>(c)])
        out.push_back({slot, parent_[static_cast<std::size_t>(c)], c, via_[static_cast<std::size_t>(c)],
                       trav_[static_cast<std::size_t>(c)] != 0});
    std::reverse(out.begin(), out.end());
    return out;
}

} // namespace evmc::core::planner_detail
