// Re-planning windows of a complete plan (anytime shortening, docs/planner.md): a window is a few
// consecutive trips; the cubes that move in it are planned again from the window's first
// configuration to its last by the beam search over whole trips (planner_beam.cpp), each cube in
// one trip to any of the window's end cells of its type. The constructive method chose the trips
// one at a time, each the cheapest at its turn; the beam weighs their order and assignment
// together. Cubes of a type are interchangeable, so when the window ends with other cubes on the
// cells, the later steps move whichever cube now stands where theirs stood: the configuration
// after the window is the same as before, so the rest of the plan stays legal.
#include "planner_problem.h"
#include "planner_trips.h"

#include <algorithm>

namespace evmc::core::planner_detail {

namespace {

int costOf(const Step* a, const Step* b)
{
    int c = 0;
    for (; a != b; ++a) c += kMoveCost + (a->traversal ? kTraversalCost : 0);
    return c;
}

// Rounds of window lengths (trips) and beam widths, cheapest first: wider windows and beams find
// more, at a cost. Windows with more cubes than a round's limit are left alone (the beam's work
// grows with them); each window gets at most a round's processor time.
struct Round {
    int trips, width;
    std::size_t maxCubes;
    double window_s;
};
constexpr Round kRounds[] = {{6, 24, 14, 2.0},  {10, 24, 14, 2.0}, {16, 24, 14, 2.0},
                             {10, 96, 20, 4.0}, {16, 96, 20, 4.0}, {24, 96, 20, 4.0}};

// One pass over `steps` with windows of `trips` trips starting at trip `offset`; true when some
// window got shorter.
bool pass(const Problem& base, std::vector<Step>& steps, const Round& round, int offset, double deadline, Watch& watch)
{
    const int n = static_cast<int>(base.cell_of.size());
    std::vector<std::size_t> starts;
    for (std::size_t k = 0; k < steps.size(); ++k)
        if (k == 0 || steps[k].slot != steps[k - 1].slot) starts.push_back(k);
    starts.push_back(steps.size());
    const int tripCount = static_cast<int>(starts.size()) - 1;

    Problem cur = base;
    std::vector<Step> out;
    out.reserve(steps.size());
    std::vector<int> label(static_cast<std::size_t>(n)); // slot in `steps` -> slot in `out`
    for (int s = 0; s < n; ++s) label[static_cast<std::size_t>(s)] = s;
    auto relabelled = [&](Step st) {
        st.slot = label[static_cast<std::size_t>(st.slot)];
        return st;
    };
    bool changed = false;
    std::vector<int> endCell(static_cast<std::size_t>(n)), remap(static_cast<std::size_t>(n));
    std::vector<char> moving(static_cast<std::size_t>(n));
    std::size_t pos = 0;
    auto copyTo = [&](std::size_t end) {
        for (; pos < end; ++pos) {
            const Step st = relabelled(steps[pos]);
            cur.move(st);
            out.push_back(st);
        }
    };
    copyTo(starts[static_cast<std::size_t>(std::min(offset, tripCount))]);
    const int trips = round.trips;
    for (int t = offset; t < tripCount; t += trips) {
        const std::size_t a = starts[static_cast<std::size_t>(t)];
        const std::size_t b = starts[static_cast<std::size_t>(std::min(t + trips, tripCount))];
        if (watch.cpu() > deadline || watch.cancelled()) break;
        watch.poll(n, static_cast<int>(steps.size()));
        // The window in the current labels, and where its cubes end.
        std::vector<Step> window;
        for (std::size_t k = a; k < b; ++k) window.push_back(relabelled(steps[k]));
        std::fill(moving.begin(), moving.end(), 0);
        std::vector<int> cubes;
        for (const Step& st : window) {
            if (!moving[static_cast<std::size_t>(st.slot)]) cubes.push_back(st.slot);
            moving[static_cast<std::size_t>(st.slot)] = 1;
            endCell[static_cast<std::size_t>(st.slot)] = st.to;
        }
        if (cubes.size() >= 2 && cubes.size() <= round.maxCubes) {
            Problem sub = cur;
            std::fill(sub.want.begin(), sub.want.end(), -1);
            for (int s = 0; s < n; ++s)
                sub.want[moving[static_cast<std::size_t>(s)] ? endCell[static_cast<std::size_t>(s)] : cur.cell_of[s]] =
                    cur.type_of[s];
            const int limit = costOf(window.data(), window.data() + window.size());
            const std::vector<Step> better =
                beamTrips(sub, round.width, limit, std::min(deadline, watch.cpu() + round.window_s), watch);
            if (!better.empty() && costOf(better.data(), better.data() + better.size()) < limit) {
                for (const Step& st : better) {
                    cur.move(st);
                    out.push_back(st);
                }
                // The later steps of a cube of the window go to the cube now on its end cell.
                for (int s = 0; s < n; ++s) remap[static_cast<std::size_t>(s)] = s;
                for (int s : cubes)
                    remap[static_cast<std::size_t>(s)] = cur.grid.at(endCell[static_cast<std::size_t>(s)]);
                for (int& l : label) l = remap[static_cast<std::size_t>(l)];
                pos = b;
                changed = true;
                watch.offerPlan(static_cast<int>(out.size() + (steps.size() - b)));
                continue;
            }
        }
        copyTo(b);
    }
    copyTo(steps.size());
    if (changed) steps = std::move(out);
    return changed;
}

} // namespace

int windowRounds() { return static_cast<int>(std::size(kRounds)); }

int replanWindowsOnce(const Problem& p, std::vector<Step>& steps, int round, double deadline_cpu_s, Watch& watch,
                      bool* cheaper)
{
    const std::size_t before = steps.size();
    const Round& r = kRounds[static_cast<std::size_t>(std::clamp(round, 0, windowRounds() - 1))];
    // Windows at two offsets, so every pair of neighbouring trips shares a window once.
    bool any = pass(p, steps, r, 0, deadline_cpu_s, watch);
    any = pass(p, steps, r, r.trips / 2, deadline_cpu_s, watch) || any;
    if (cheaper) *cheaper = any;
    return static_cast<int>(before - steps.size());
}

int replanWindows(const Problem& p, std::vector<Step>& steps, double deadline_cpu_s, Watch& watch)
{
    const std::size_t before = steps.size();
    for (int round = 0; round < windowRounds(); ++round) {
        // Again while they find something.
        for (bool any = true; any && watch.cpu() < deadline_cpu_s && !watch.cancelled();)
            replanWindowsOnce(p, steps, round, deadline_cpu_s, watch, &any);
    }
    return static_cast<int>(before - steps.size());
}

} // namespace evmc::core::planner_detail
