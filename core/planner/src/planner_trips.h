// One cube's trips over the fixed others: a Dijkstra over its single maneuvers with its own cell
// empty, so every move is checked as it will be made (a traversal that leaned on the cube's own
// cell becomes a pivot or nothing). Because the others stay put, every configuration on the way
// is connected when the cube may leave at all. The constructive method, the beam search and the
// shortening of finished plans all travel this way.
#pragma once

#include "planner_grid.h"
#include "planner_monotone_queue.h"

#include <climits>
#include <vector>

namespace evmc::core::planner_detail {

// Path costs: maneuvers first, then fewer traversals, then random ties.
constexpr int kMoveCost = 256;
constexpr int kTraversalCost = 4;

class TripSearch {
public:
    // From the cube at `home`, lifted off the grid while searching. settled(cell, cost) sees the
    // cells in order of cost (home excluded) and returns true to stop there; extra() adds to the
    // cost of each move (random tie-breaks), never less than 0 (the queue's order needs it).
    // Moves dearer than maxCost are not followed. Returns the cell it stopped at, or -1.
    template <class Settled, class Extra>
    int run(Grid& g, int home, Settled&& settled, Extra&& extra, int maxCost = INT_MAX);
    template <class Settled> int run(Grid& g, int home, Settled&& settled)
    {
        return run(g, home, settled, [] { return 0; });
    }

    // The cheapest trip of the cube at `home` to `goal`, no dearer than maxCost: an A* search with
    // the move bound max(Linf, ceil(L1/2)) as its estimate (a move changes a cell by at most one
    // along an axis and two in L1, and costs at least kMoveCost, so the estimate is consistent),
    // plus one traversal where L1 is odd: a pivot changes two coordinates by one each, so only a
    // traversal changes L1's parity (still consistent: the parity changes only with a traversal,
    // which costs that much more). Of cells with equal cost plus estimate, the one with the
    // smaller estimate (farther along) is expanded first. True when found; path() and cost()
    // then give it.
    bool toward(Grid& g, int home, int goal, int maxCost = INT_MAX);
    // Tests: the move bound alone as the estimate and ties by cell (off: as before session 12).
    void sharpEstimate(bool on) { sharp_ = on; }

    // The steps of cube `slot` from the last run's home to `cell`, a cell that run reached.
    std::vector<Step> path(int slot, int cell) const;
    int cost(int cell) const { return dist_[static_cast<std::size_t>(cell)]; }
    // The cells toward() has taken from its queue so far (tests).
    std::size_t expanded() const { return expanded_; }

private:
    void size(const Grid& g);

    std::vector<int> dist_, stamp_, parent_;
    std::vector<std::uint8_t> via_, trav_;
    MonotoneQueue queue_; // run()'s
    int epoch_ = 0;
    int home_ = -1;
    std::size_t expanded_ = 0;
    bool sharp_ = true;
};

template <class Settled, class Extra>
int TripSearch::run(Grid& g, int home, Settled&& settled, Extra&& extra, int maxCost)
{
    size(g);
    const int slot = g.at(home);
    g.clear(home);
    home_ = home;
    ++epoch_;
    queue_.clear();
    stamp_[home] = epoch_;
    dist_[home] = 0;
    parent_[home] = -1;
    queue_.push(0, home);
    int reached = -1;
    while (!queue_.empty()) {
        const auto [cost, cell] = queue_.take();
        if (cost != dist_[cell]) continue;
        if (cell != home && settled(cell, cost)) {
            reached = cell;
            break;
        }
        for (int m = 0; m < 6; ++m) {
            bool trav = false;
            const int dest = g.legal(cell, m, &trav);
            if (dest < 0) continue;
            const int next = cost + kMoveCost + (trav ? kTraversalCost : 0) + extra();
            if (next > maxCost || (stamp_[dest] == epoch_ && dist_[dest] <= next)) continue;
            stamp_[dest] = epoch_;
            dist_[dest] = next;
            parent_[dest] = cell;
            via_[dest] = static_cast<std::uint8_t>(m);
            trav_[dest] = trav;
            queue_.push(next, dest);
        }
    }
    g.set(home, slot);
    return reached;
}

} // namespace evmc::core::planner_detail
