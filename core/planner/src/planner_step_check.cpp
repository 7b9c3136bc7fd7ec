#include "planner_step_check.h"

#include "evmc/core/articulation_points.h"

namespace evmc::core::planner_detail {

StepCheck::StepCheck(const Grid& g)
{
    // Flat offsets of the 3x3x3 block around a cell (the grid is dense, so they are the same
    // everywhere).
    const Vec3i o = g.cell(0);
    int k = 0;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) near_[k++] = g.index(o + Vec3i{dx, dy, dz}) - g.index(o);
    stamp_.assign(static_cast<std::size_t>(g.size()), 0);
}

bool StepCheck::leavesConnected(const Grid& g, int c, std::size_t cubes)
{
    ++checks_;
    bool occ[27] = {};
    for (int k = 0; k < 27; ++k) occ[k] = k != 13 && g.occupied(c + near_[k]);
    if (reconnectsLocally(occ)) return true;
    // Otherwise every other cube must be reached from one neighbour.
    ++epoch_;
    queue_.clear();
    stamp_[static_cast<std::size_t>(c)] = epoch_;
    for (int f : g.faceOffsets())
        if (g.occupied(c + f)) {
            queue_.push_back(c + f);
            stamp_[static_cast<std::size_t>(c + f)] = epoch_;
            break;
        }
    for (std::size_t k = 0; k < queue_.size(); ++k)
        for (int f : g.faceOffsets()) {
            const int q = queue_[k] + f;
            if (!g.occupied(q) || stamp_[static_cast<std::size_t>(q)] == epoch_) continue;
            stamp_[static_cast<std::size_t>(q)] = epoch_;
            queue_.push_back(q);
        }
    return queue_.size() + 1 == cubes;
}

std::size_t StepCheck::applyTrip(Problem& p, const std::vector<Step>& steps)
{
    std::size_t done = 0;
    int connected = -1; // not checked yet
    for (; done < steps.size(); ++done) {
        const Step& s = steps[done];
        // One cube's trip only: the check once per trip holds for nothing else.
        if (s.slot != steps.front().slot || p.cell_of[s.slot] != s.from) break;
        bool trav = false;
        if (p.grid.legal(s.from, s.move, &trav) != s.to || trav != s.traversal) break;
        if (connected < 0) connected = leavesConnected(p.grid, s.from, p.cell_of.size()) ? 1 : 0;
        if (connected == 0) break;
        p.move(s);
    }
    return done;
}

} // namespace evmc::core::planner_detail
