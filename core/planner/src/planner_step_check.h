// Whether a planned step still holds in a configuration other than the one it was planned in:
// the shortening passes move, drop or re-time other cubes' moves and check the steps they leave
// alone against the new configurations.
#pragma once

#include "planner_problem.h"

#include <array>
#include <limits>
#include <vector>

namespace evmc::core::planner_detail {

class StepCheck {
public:
    explicit StepCheck(const Grid& g);

    // The cubes but the one at `cell` stay face-connected without it (`cubes` of them in all,
    // that one included) in a configuration that is connected with it (the plans' configurations
    // all are): a 3x3x3 local check, else a 5x5x5 one (joinsNear()), else breadth-first searches
    // from each of its neighbours (pass()).
    bool leavesConnected(const Grid& g, int cell, std::size_t cubes);

    // A cube that stood on `was` in a configuration where the others stayed connected without the
    // cube at `cell`, and stands on `now` here (was < 0: not known).
    struct Moved {
        int was = -1, now = -1;
    };
    // As leavesConnected(), in a configuration that differs from such a known one only by the cubes
    // of `moved` (at most kMaxMoved): a cube taken off where it was with a way round it (3x3x3)
    // and put down next to another one keeps the others connected, so the breadth-first pass runs
    // only where these local checks do not show it (the journeys pass asks this of every other
    // trip with the cubes it re-plans standing elsewhere, and the passes were two thirds of its
    // time on JWST).
    static constexpr std::size_t kMaxMoved = 4;
    bool leavesConnectedAfter(const Grid& g, int cell, std::size_t cubes, const Moved* moved, std::size_t count);

    // Step `s` is the move core would make for its request here (same destination, same kind)
    // and the others stay connected while the cube moves.
    bool holds(const Problem& p, const Step& s)
    {
        if (p.cell_of[s.slot] != s.from) return false;
        bool trav = false;
        if (p.grid.legal(s.from, s.move, &trav) != s.to || trav != s.traversal) return false;
        return leavesConnected(p.grid, s.from, p.cell_of.size());
    }

    // Applies the steps of one cube's trip to `p` while each holds; returns how many did. The
    // others stand still during a trip and the cube stays next to one of them after every legal
    // move (next to the pivot cube, or to the one it traversed along), so whether they stay
    // connected without it is the same at every step: that is checked once per trip (the journeys
    // pass spent three quarters of its time in these checks, step by step). It stops at a step of
    // another cube. As holds(), it asks only whether the others stay connected without the cube.
    // With `moved` (count of them), the trip was legal where those cubes stood on their `was`
    // cells (leavesConnectedAfter()).
    // `connected` (when given) says what the connectivity check found: 1 the others stay
    // connected, 0 not, -1 not checked (the first step did not hold).
    std::size_t applyTrip(Problem& p, const std::vector<Step>& steps, const Moved* moved = nullptr,
                          std::size_t count = 0, int* connected = nullptr);

    // The 3x3x3 block round `cell` alone shows a way round it (reconnectsLocally()).
    bool reconnectsAround(const Grid& g, int cell) const;

    // How many connectivity checks (leavesConnected) ran so far, and how many of them needed the
    // breadth-first pass.
    std::size_t checks() const { return checks_; }
    std::size_t passes() const { return passes_; }
    // The cells those passes have taken from their searches.
    std::size_t visited() const { return visited_; }

    // The block round a cell that joinsNear() looks in before the breadth-first pass over all cubes:
    // cells within this many (Chebyshev) of it. No more than the grid's padding beyond the cells
    // cubes may use (planner_grid.cpp), so the block never leaves the grid.
    static constexpr int kRegion = 2;
    static_assert(kRegion <= kCheckReach, "the block round a usable cell must stay inside the grid's padding");
    // The cubes of the block round `c` (`occupied` says which cells hold one; c left out) join all
    // of c's face neighbours: as reconnectsLocally() with a wider block. Removing c from a
    // connected configuration then disconnects nothing; false says only that the block does not
    // show it. The breadth-first pass over all cubes it spares was most of the journeys pass's
    // time on JWST (session 11).
    template <class Occupied> bool joinsNear(int c, Occupied&& occupied);
    bool joinsNear(const Grid& g, int c)
    {
        return joinsNear(c, [&g](int at) { return g.occupied(at); });
    }

private:
    static constexpr int kSide = 2 * kRegion + 1, kBlock = kSide * kSide * kSide;
    std::array<int, 27> near_{};
    // The block's flat offsets, and each block cell's face neighbours in the block (-1: outside).
    std::array<int, kBlock> region_{};
    std::array<std::array<int, 6>, kBlock> regionNext_{};
    std::array<int, kBlock> regionSeen_{};
    std::array<int, kBlock> regionQueue_{};
    int regionEpoch_ = 0;
    std::vector<int> stamp_;
    // The breadth-first searches from each neighbour (pass()): their cells, how far each has got,
    // and per cell which search reached it.
    std::array<std::vector<int>, 6> lane_;
    std::array<std::size_t, 6> head_{};
    std::vector<std::uint8_t> colour_;
    int epoch_ = 0;
    std::size_t checks_ = 0, passes_ = 0, visited_ = 0;

    bool pass(const Grid& g, int cell);
    // Where the 3x3x3 block does not tell: the wider block, else the pass.
    bool wider(const Grid& g, int cell) { return joinsNear(g, cell) || pass(g, cell); }
};

template <class Occupied> bool StepCheck::joinsNear(int c, Occupied&& occupied)
{
    constexpr int centre = kBlock / 2;
    int targets = 0, start = -1;
    for (int nb : regionNext_[centre])
        if (occupied(c + region_[static_cast<std::size_t>(nb)])) {
            if (start < 0) start = nb;
            ++targets;
        }
    if (targets <= 1) return true;
    if (++regionEpoch_ == std::numeric_limits<int>::max()) { // before the marks could repeat
        regionSeen_.fill(0);
        regionEpoch_ = 1;
    }
    regionSeen_[centre] = regionEpoch_;
    regionSeen_[static_cast<std::size_t>(start)] = regionEpoch_;
    int head = 0, tail = 0, reached = 1;
    regionQueue_[static_cast<std::size_t>(tail++)] = start;
    while (head < tail) {
        const int i = regionQueue_[static_cast<std::size_t>(head++)];
        for (int nb : regionNext_[static_cast<std::size_t>(i)]) {
            if (nb < 0 || regionSeen_[static_cast<std::size_t>(nb)] == regionEpoch_) continue;
            if (!occupied(c + region_[static_cast<std::size_t>(nb)])) continue;
            regionSeen_[static_cast<std::size_t>(nb)] = regionEpoch_;
            regionQueue_[static_cast<std::size_t>(tail++)] = nb;
            for (int f : regionNext_[centre])
                if (f == nb && ++reached == targets) return true;
        }
    }
    return false;
}

} // namespace evmc::core::planner_detail
