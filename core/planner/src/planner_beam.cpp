// Beam search over whole cube trips, for small cases: which cube goes to which unfilled cell, in
// which order. A trip is one cube's exact shortest path over the fixed others (a forward search
// with its own cell empty), so, as in the constructive method, every configuration on the way is
// connected. The hand plans' quality comes from these choices, which the constructive method makes
// greedily.
#include "planner_problem.h"
#include "planner_trips.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <unordered_set>

namespace evmc::core::planner_detail {

namespace {

struct BeamState {
    std::vector<int> cells; // slot -> cell
    std::vector<Step> steps;
    int cost = 0;     // moves * kMoveCost + traversals * kTraversalCost
    int estimate = 0; // cost + lower bound of what remains
};

// The Zobrist keys of (cell, type), the same for every beam (seed 777): made once for the largest
// grid so far (each window of the shortening has a beam of its own, and making them for the whole
// grid was a millisecond a window on a hull problem).
const std::vector<std::uint64_t>& zobristKeys(std::size_t count)
{
    thread_local std::vector<std::uint64_t> keys;
    if (keys.size() < count) {
        std::mt19937_64 rng(777);
        keys.resize(count);
        for (auto& z : keys) z = rng();
    }
    return keys;
}

// Only the cubes not in place where a run starts ever move (a trip is only for a cube not in
// place, and one in place stays there), so the run's states differ only in theirs: the loads,
// counts, keys and bounds below look at those cubes and at the target cells no cube in place from
// the start holds (a window of a large plan has a dozen such cubes among thousands), with the same
// results as over all of them (session 22: the windows and beams of 32 random cases move for move
// as before).
class Beam {
public:
    Beam(Problem& p, Watch& w)
        : p_(p), watch_(w), n_(static_cast<int>(p.cell_of.size())),
          zobrist_(zobristKeys(static_cast<std::size_t>(p.grid.size()) * 8))
    {}

    std::vector<Step> run(int width, int limitCost, double deadline_s);

private:
    // The cubes that may move from the state the run starts in, and the cells they may fill.
    void setUp()
    {
        moving_.clear();
        targets_.clear();
        fixedMatched_ = 0;
        fixedKey_ = 0;
        for (int s = 0; s < n_; ++s) {
            if (!p_.matched(s)) {
                moving_.push_back(s);
                continue;
            }
            ++fixedMatched_;
            fixedKey_ ^= zobristOf(s, p_.cell_of[s]);
        }
        for (int c = 0; c < p_.grid.size(); ++c) {
            if (p_.want[c] < 0) continue;
            const int holder = p_.grid.at(c);
            if (holder >= 0 && p_.matched(holder)) continue;
            targets_.push_back({c, p_.want[c], p_.grid.cell(c)});
        }
    }
    // The cubes of the state standing on its cells (the others stand where they started).
    void load(const std::vector<int>& cells)
    {
        for (int s : moving_) p_.grid.clear(p_.cell_of[s]);
        for (int s : moving_) {
            p_.cell_of[s] = cells[s];
            p_.grid.set(cells[s], s);
        }
    }
    int countMatched() const
    {
        int n = fixedMatched_;
        for (int s : moving_) n += p_.matched(s);
        return n;
    }
    std::uint64_t zobristOf(int slot, int cell) const
    {
        return zobrist_[static_cast<std::size_t>(cell) * 8 + (p_.type_of[slot] & 7)];
    }
    std::uint64_t key(const std::vector<int>& cells) const
    {
        std::uint64_t h = fixedKey_;
        for (int s : moving_) h ^= zobristOf(s, cells[s]);
        return h;
    }
    int lowerBound() const
    {
        int b = 0;
        for (int s : moving_) {
            if (p_.matched(s)) continue;
            int best = 1 << 20;
            const Vec3i c = p_.grid.cell(p_.cell_of[s]);
            for (const OpenCell& t : targets_) {
                if (t.type != p_.type_of[s]) continue;
                const int holder = p_.grid.at(t.index);
                if (holder >= 0 && p_.matched(holder)) continue;
                const Vec3i d = t.cell - c;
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
    const std::vector<std::uint64_t>& zobrist_;
    std::vector<int> moving_; // the cubes not in place where the run started, in slot order
    int fixedMatched_ = 0;    // the cubes in place there (they never move)
    std::uint64_t fixedKey_ = 0;
    // The target cells no cube in place from the run's start holds.
    struct OpenCell {
        int index, type;
        Vec3i cell;
    };
    std::vector<OpenCell> targets_;
};

void Beam::trips(const BeamState& from, int slot, std::vector<BeamState>& out)
{
    std::vector<int> goals;
    // The search stops once every unfilled cell of the type is reached: on a large grid (windows
    // of a large plan) the free space around is much larger than the way to a few cells.
    int open = 0;
    for (const OpenCell& t : targets_) open += t.type == p_.type_of[slot] && !p_.grid.occupied(t.index);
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
    setUp();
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
            if (countMatched() == n_) continue;
            std::vector<BeamState> children;
            {
                // Which cubes hold the others together: the block round each shows most (the
                // whole computation at most once a state, as before for every state). The grid
                // stays as loaded while it is used (each trip's search puts its cube back).
                LocalCuts cuts(p_.grid, p_.cell_of, p_.want);
                for (int s : moving_)
                    if (!p_.matched(s) && !cuts.articulation(s)) trips(st, s, children);
            }
            for (BeamState& c : children) {
                if (c.cost >= bestCost || !seen.insert(key(c.cells)).second) continue;
                load(c.cells);
                if (countMatched() == n_) {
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
