// Shortening a complete plan with the time left after it was found (anytime: the plan is complete
// and legal after every change, so it can stop at any point).
//
// 1. Runs: consecutive moves of one cube start and end in the same configuration of the others,
//    so any legal path between the run's ends can replace it: the shortest trip (planner_trips.h)
//    does, and a run that comes back to where it started goes.
// 2. Merges: a cube's trip and its next one, with other cubes' moves in between (a cube parked
//    off the target and later brought in, moved out of the way and back): either the cube stays
//    where the first started until the second, or goes straight to where the second ends at once.
//    The plan after the second trip then sees the same configuration as before, so only the moves
//    in between are checked again (same destination, the others connected without the mover).
#include "planner_problem.h"
#include "planner_step_check.h"
#include "planner_trips.h"

#include <algorithm>

namespace evmc::core::planner_detail {

namespace {

// The most moves between two trips of one cube that a merge re-checks.
constexpr std::size_t kMaxInterval = 4000;

class Shortener {
public:
    Shortener(const Problem& base, Watch& watch, double deadline)
        : base_(base), watch_(watch), deadline_(deadline), check_(base.grid)
    {}

    bool timeUp() { return watch_.cpu() > deadline_ || watch_.cancelled(); }
    bool runs(std::vector<Step>& steps);
    bool merges(std::vector<Step>& steps);

private:
    bool holds(const Problem& p, const Step& s) { return check_.holds(p, s); }
    // Trip of `slot` from where it stands in `p` to `goal`, shorter than `than` maneuvers.
    bool trip(Problem& p, int slot, int goal, std::size_t than, std::vector<Step>& out)
    {
        if (than == 0) return false;
        const int maxCost = static_cast<int>(than) * (kMoveCost + kTraversalCost);
        if (!trips_.toward(p.grid, p.cell_of[slot], goal, maxCost)) return false;
        out = trips_.path(slot, goal);
        return out.size() < than;
    }

    const Problem& base_;
    Watch& watch_;
    double deadline_;
    TripSearch trips_;
    StepCheck check_;
};

bool Shortener::runs(std::vector<Step>& steps)
{
    Problem p = base_;
    std::vector<Step> out, path;
    out.reserve(steps.size());
    bool changed = false;
    for (std::size_t k = 0; k < steps.size();) {
        std::size_t e = k + 1;
        while (e < steps.size() && steps[e].slot == steps[k].slot) ++e;
        const int slot = steps[k].slot, home = steps[k].from, goal = steps[e - 1].to;
        if (home == goal) {
            changed = true; // a round trip: the others saw nothing of it
        } else if (e - k >= 2 && !timeUp() && trip(p, slot, goal, e - k, path)) {
            for (const Step& s : path) {
                p.move(s);
                out.push_back(s);
            }
            changed = true;
        } else {
            for (std::size_t i = k; i < e; ++i) {
                p.move(steps[i]);
                out.push_back(steps[i]);
            }
        }
        k = e;
    }
    if (changed) steps = std::move(out);
    return changed;
}

bool Shortener::merges(std::vector<Step>& steps)
{
    Problem p = base_; // the configuration before step k
    Problem scratch = base_;
    bool changed = false;
    std::vector<Step> direct;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        if ((k & 63) == 0) {
            if (timeUp()) break;
            watch_.poll(static_cast<int>(base_.cell_of.size()), static_cast<int>(steps.size()));
        }
        if (k > 0 && steps[k - 1].slot == steps[k].slot) {
            p.move(steps[k]);
            continue;
        } // not a run's start
        const int slot = steps[k].slot;
        std::size_t e1 = k + 1;
        while (e1 < steps.size() && steps[e1].slot == slot) ++e1;
        std::size_t k2 = e1;
        while (k2 < steps.size() && steps[k2].slot != slot && k2 - e1 < kMaxInterval) ++k2;
        if (k2 >= steps.size() || steps[k2].slot != slot) {
            p.move(steps[k]);
            continue;
        }
        std::size_t e2 = k2 + 1;
        while (e2 < steps.size() && steps[e2].slot == slot) ++e2;
        const std::size_t both = (e1 - k) + (e2 - k2);
        const int goal = steps[e2 - 1].to;
        std::vector<Step> merged;
        // (a) At once: straight to the second trip's end, the moves in between with it there.
        scratch.grid = p.grid;
        scratch.cell_of = p.cell_of;
        bool ok = false;
        if (goal != steps[k].from && trip(scratch, slot, goal, both, direct)) {
            for (const Step& s : direct) scratch.move(s);
            ok = true;
            for (std::size_t i = e1; i < k2 && ok; ++i) {
                ok = holds(scratch, steps[i]);
                if (ok) scratch.move(steps[i]);
            }
            if (ok) {
                merged = direct;
                merged.insert(merged.end(), steps.begin() + static_cast<std::ptrdiff_t>(e1),
                              steps.begin() + static_cast<std::ptrdiff_t>(k2));
            }
        }
        // (b) Later: it waits where the first trip started, then goes in one trip.
        if (!ok) {
            scratch.grid = p.grid;
            scratch.cell_of = p.cell_of;
            ok = true;
            for (std::size_t i = e1; i < k2 && ok; ++i) {
                ok = holds(scratch, steps[i]);
                if (ok) scratch.move(steps[i]);
            }
            if (ok && goal == steps[k].from) {
                direct.clear(); // both trips together a round trip
            } else if (ok) {
                ok = trip(scratch, slot, goal, both, direct);
            }
            if (ok) {
                merged.assign(steps.begin() + static_cast<std::ptrdiff_t>(e1),
                              steps.begin() + static_cast<std::ptrdiff_t>(k2));
                merged.insert(merged.end(), direct.begin(), direct.end());
            }
        }
        if (ok) {
            std::vector<Step> next(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(k));
            next.insert(next.end(), merged.begin(), merged.end());
            next.insert(next.end(), steps.begin() + static_cast<std::ptrdiff_t>(e2), steps.end());
            steps = std::move(next);
            changed = true;
            watch_.offerPlan(static_cast<int>(steps.size()));
            --k; // look at step k again: it is another now (k > 0 or the loop's unsigned wrap-around returns to 0)
            continue;
        }
        p.move(steps[k]);
    }
    return changed;
}

} // namespace

int shortenPlan(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch)
{
    const std::size_t before = steps.size();
    Shortener s(p, watch, deadline_cpu_s);
    watch.offerPlan(static_cast<int>(steps.size()));
    for (bool any = true; any && !s.timeUp();) {
        any = s.runs(steps);
        watch.offerPlan(static_cast<int>(steps.size()));
        if (s.timeUp()) break;
        any = s.merges(steps) || any;
    }
    return static_cast<int>(before - steps.size());
}

} // namespace evmc::core::planner_detail
