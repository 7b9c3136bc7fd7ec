// Beam search over whole cube trips, for small cases: which cube goes to which unfilled cell, in
// which order. A trip is one cube's exact shortest path over the fixed others (a forward search
// with its own cell empty), so, as in the constructive method, every configuration on the way is
// connected. The hand plans' quality comes from these choices, which the constructive method makes
// greedily.
#include "planner_problem.h"
#include "planner_trips.h"

#include <algorithm>
#include <cstdlib>
#include <unordered_set>

namespace evmc::core::planner_detail {

namespace {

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

void Beam::trips(const BeamState& from, int slot, std::vector<BeamState>& out)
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

std::vector<Step> Beam::run(int width, int limitCost, double deadline_s)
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

} // namespace

std::vector<Step> beamTrips(Problem& p, int width, int limitCost, double deadline_cpu_s, Watch& watch)
{
    Beam beam(p, watch);
    return beam.run(width, limitCost, deadline_cpu_s);
}

bool beamShorter(Problem& p, std::vector<Step>& best, double budget_s, Watch& watch)
{
    auto costOf = [](const std::vector<Step>& s) {
        int c = 0;
        for (const Step& x : s) c += kMoveCost + (x.traversal ? kTraversalCost : 0);
        return c;
    };
    Beam beam(p, watch);
    const double deadline = watch.cpu() + budget_s;
    bool improved = false;
    for (int width : {50, 200, 800, 3200}) {
        if (watch.cpu() > deadline || watch.cancelled()) break;
        std::vector<Step> plan = beam.run(width, costOf(best), deadline);
        if (!plan.empty() && costOf(plan) < costOf(best)) {
            best = std::move(plan);
            improved = true;
        }
    }
    return improved;
}

} // namespace evmc::core::planner_detail
