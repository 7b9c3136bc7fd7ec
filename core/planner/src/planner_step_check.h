// Whether a planned step still holds in a configuration other than the one it was planned in:
// the shortening passes move, drop or re-time other cubes' moves and check the steps they leave
// alone against the new configurations.
#pragma once

#include "planner_problem.h"

#include <array>
#include <vector>

namespace evmc::core::planner_detail {

class StepCheck {
public:
    explicit StepCheck(const Grid& g);

    // The cubes but the one at `cell` stay face-connected without it (`cubes` of them in all,
    // that one included): a 3x3x3 local check, else a breadth-first pass.
    bool leavesConnected(const Grid& g, int cell, std::size_t cubes);

    // Step `s` is the move core would make for its request here (same destination, same kind)
    // and the others stay connected while the cube moves.
    bool holds(const Problem& p, const Step& s)
    {
        if (p.cell_of[s.slot] != s.from) return false;
        bool trav = false;
        if (p.grid.legal(s.from, s.move, &trav) != s.to || trav != s.traversal) return false;
        return leavesConnected(p.grid, s.from, p.cell_of.size());
    }

private:
    std::array<int, 27> near_{};
    std::vector<int> stamp_, queue_;
    int epoch_ = 0;
};

} // namespace evmc::core::planner_detail
