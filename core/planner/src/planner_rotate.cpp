// Re-assigning the end cells of several cubes of a type at once (the journeys pass,
// planner_reroute.cpp; docs/planner.md). Swaps of two keep the assignment near where the
// constructive method put it: a rotation along a cycle of three or four cubes, each going to the
// next one's end, can shorten a plan that every swap of two would make dearer (or cannot do with
// one trip each: each of the two must leave before the other arrives). Every cube of the cycle
// makes its new trip once; which of them have made it is a subset, so the cheapest order and
// points come from a dynamic programme over the subsets and the points of the plan, each
// subset's configuration scored exactly the way the pass scores one cube (two passes over the
// plan per subset).
#include "planner_reroute.h"

namespace evmc::core::planner_detail::reroute {

bool Rerouter::reassign(const std::vector<int>& cubes, const std::vector<int>& ends)
{
    const std::size_t k = cubes.size();
    if (k < 2 || k > kMaxTaken || ends.size() != k) return false;
    int unusedA = -1, unusedB = -1;
    split(cubes[0], 0, tripsOf(cubes[0]), std::vector<int>(cubes.begin() + 1, cubes.end()), unusedA, unusedB);
    const std::size_t n = others_.size();
    const std::size_t subsets = std::size_t{1} << k, full = subsets - 1;
    std::vector<int> starts(k);
    for (std::size_t m = 0; m < k; ++m) starts[m] = base_.cell_of[cubes[m]];
    // The configuration once the cubes of S have made their trip: those on their new ends, the
    // others on their starts (no two on one cell, else there is no such configuration).
    auto standsOf = [&](std::size_t S) {
        std::vector<Stand> out;
        for (std::size_t m = 0; m < k; ++m) out.push_back({cubes[m], (S >> m) & 1 ? ends[m] : starts[m]});
        return out;
    };
    Cost least = 0;
    for (std::size_t m = 0; m < k; ++m) least += bound(starts[m], ends[m]);
    limitRepairs(least);
    std::vector<char> ok(subsets, 0);
    std::vector<Phase> ph(subsets);
    for (std::size_t S = 0; S < subsets; ++S) {
        const std::vector<Stand> st = standsOf(S);
        bool distinct = true;
        for (std::size_t x = 0; x < k; ++x)
            for (std::size_t y = x + 1; y < k; ++y) distinct = distinct && st[x].cell != st[y].cell;
        if (!distinct) continue;
        if (timeUp()) return false;
        ph[S] = phase(st, S == 0);
        ok[S] = 1;
    }
    auto add = [](Cost x, Cost y) { return std::min(kHuge, x + y); };
    auto with = [](std::size_t S, std::size_t m) { return S | (std::size_t{1} << m); };
    // A state (S, t): the cubes of S have made their new trip, the other trips before t are made.
    // low[S][t]: what the rest of the plan costs at least from there (new trips at their bound).
    std::vector<std::vector<Cost>> low(subsets, std::vector<Cost>(n + 1, kHuge));
    for (std::size_t S = subsets; S-- > 0;) {
        if (!ok[S]) continue;
        for (std::size_t t = n + 1; t-- > 0;) {
            Cost v = S == full && t == n ? 0 : kHuge;
            if (t < n) v = std::min(v, add(ph[S].cost[t], low[S][t + 1]));
            for (std::size_t m = 0; m < k; ++m)
                if (with(S, m) != S && ok[with(S, m)] && t >= lo_ && t <= hi_)
                    v = std::min(v, add(bound(starts[m], ends[m]), low[with(S, m)][t]));
            low[S][t] = v;
        }
    }
    if (low[0][0] >= cost_) return false;
    // Exactly, forwards over the subsets in increasing order (a subset's own subsets come first):
    // cost[S][t] is the cheapest way to (S, t), how[S][t] the last thing done on it (-1: the other
    // trip t - 1; m: cube m's new trip at t). ins[S * k + m]: cube m's trip at each point once
    // the cubes of S have made theirs.
    std::vector<std::vector<Cost>> cost(subsets, std::vector<Cost>(n + 1, kHuge));
    std::vector<std::vector<int>> how(subsets, std::vector<int>(n + 1, -2));
    std::vector<std::vector<Insertion>> ins(subsets * k);
    for (std::size_t S = 0; S < subsets; ++S) {
        if (!ok[S]) continue;
        for (std::size_t t = 0; t <= n; ++t) {
            Cost v = S == 0 && t == 0 ? 0 : kHuge;
            int h = -2;
            if (t > 0 && add(cost[S][t - 1], ph[S].cost[t - 1]) < v) {
                v = add(cost[S][t - 1], ph[S].cost[t - 1]);
                h = -1;
            }
            for (std::size_t m = 0; m < k; ++m) {
                const std::size_t P = S & ~(std::size_t{1} << m);
                if (P == S || ins[P * k + m].empty() || ins[P * k + m][t].cost >= kNone) continue;
                const Cost c = add(cost[P][t], ins[P * k + m][t].cost);
                if (c < v) {
                    v = c;
                    h = static_cast<int>(m);
                }
            }
            cost[S][t] = v;
            how[S][t] = h;
        }
        for (std::size_t m = 0; m < k; ++m) {
            const std::size_t T = with(S, m);
            if (T == S || !ok[T]) continue;
            if (timeUp()) return false;
            std::vector<Cost> limit(n + 1, -1);
            for (std::size_t t = lo_; t <= hi_; ++t)
                if (cost[S][t] < kHuge && low[T][t] < kHuge) limit[t] = cost_ - 1 - cost[S][t] - low[T][t];
            ins[S * k + m] = insertions(starts[m], ends[m], standsOf(S), limit);
        }
    }
    if (cost[full][n] >= cost_) return false;
    // Back from (full, n): the trips in reverse.
    std::vector<Trip> next;
    for (std::size_t S = full, t = n; S != 0 || t != 0;) {
        const int h = how[S][t];
        if (h == -1) {
            --t;
            next.push_back(*others_[t]);
            if (!ph[S].repaired[t].empty()) next.back().steps = ph[S].repaired[t];
        } else {
            const std::size_t m = static_cast<std::size_t>(h);
            S &= ~(std::size_t{1} << m);
            const std::vector<Step>& trip = ins[S * k + m][t].trip;
            if (!trip.empty()) next.push_back({trip.front().slot, trip});
        }
    }
    std::reverse(next.begin(), next.end());
    commit(next);
    return true;
}

// The cycles: cube[0] goes to cube[1]'s end, cube[1] to cube[2]'s, ..., the last to cube[0]'s;
// those whose L1 travel falls most are tried first. The candidates for the cube after a (a goes
// to its end) are the kNearEnds cubes of a's type whose end cells are nearest to a's start.
bool rotateEnds(Rerouter& r, const Problem& p, Watch& watch, int before, const std::function<void()>& improved)
{
    const int n = static_cast<int>(p.cell_of.size());
    std::vector<int> end(static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s) end[static_cast<std::size_t>(s)] = r.endOf(s);
    auto travel = [&](int s, int cell) {
        const Vec3i d = p.grid.cell(cell) - p.grid.cell(p.cell_of[s]);
        return std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    };
    std::vector<std::vector<int>> near(static_cast<std::size_t>(n));
    for (int a = 0; a < n && !r.timeUp(); ++a) {
        std::vector<std::pair<int, int>> byDistance;
        for (int b = 0; b < n; ++b)
            if (b != a && p.type_of[b] == p.type_of[a])
                byDistance.push_back({travel(a, end[static_cast<std::size_t>(b)]), b});
        const std::size_t keep = std::min(kNearEnds, byDistance.size());
        std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<std::ptrdiff_t>(keep), byDistance.end());
        for (std::size_t q = 0; q < keep; ++q) near[static_cast<std::size_t>(a)].push_back(byDistance[q].second);
    }
    struct Rotation {
        int gain;
        std::vector<int> cube;
    };
    std::vector<Rotation> rotations;
    // Depth-first along the near lists from each cube a, the smallest of its cycle (each cycle
    // once); `chain` the cubes so far, `gain` the L1 travel saved by its links so far.
    std::vector<int> chain;
    auto extend = [&](auto&& self, int gain) -> void {
        const int a = chain.front(), last = chain.back();
        const std::size_t ulast = static_cast<std::size_t>(last);
        for (int next : near[ulast]) {
            if (next < a || (next != a && std::find(chain.begin(), chain.end(), next) != chain.end())) continue;
            const int link = gain + travel(last, end[ulast]) - travel(last, end[static_cast<std::size_t>(next)]);
            if (next == a) {
                if (chain.size() >= 3 && link > 0) rotations.push_back({link, chain});
                continue;
            }
            if (chain.size() >= kMaxTaken) continue;
            chain.push_back(next);
            self(self, link);
            chain.pop_back();
        }
    };
    for (int a = 0; a < n && !r.timeUp(); ++a) {
        chain.assign(1, a);
        extend(extend, 0);
    }
    std::stable_sort(rotations.begin(), rotations.end(),
                     [](const Rotation& x, const Rotation& y) { return x.gain > y.gain; });
    bool any = false;
    // A cube an earlier rotation moved has another end now: its other rotations' gains are stale.
    std::vector<char> moved(static_cast<std::size_t>(n), 0);
    std::vector<int> ends;
    for (const Rotation& q : rotations) {
        if (r.timeUp() || !watch.poll(n, before)) break;
        if (std::any_of(q.cube.begin(), q.cube.end(), [&](int s) { return moved[static_cast<std::size_t>(s)]; }))
            continue;
        ends.clear();
        for (std::size_t m = 0; m < q.cube.size(); ++m)
            ends.push_back(end[static_cast<std::size_t>(q.cube[(m + 1) % q.cube.size()])]);
        if (r.reassign(q.cube, ends)) {
            improved();
            any = true;
            for (int s : q.cube) moved[static_cast<std::size_t>(s)] = 1;
        }
    }
    return any;
}

} // namespace evmc::core::planner_detail::reroute
