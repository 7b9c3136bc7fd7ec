// The build order "the reverse of taking the target apart" (ConstructiveSettings::order 7).
#include "planner_problem.h"

#include <algorithm>

namespace evmc::core::planner_detail {

namespace {

// Far from the cubes' centre first (built last), with random ties when `rng` is given.
std::vector<long> farness(const Problem& p, const std::vector<int>& cells, std::mt19937* rng)
{
    Vec3i sum{};
    for (int c : p.cell_of) sum += p.grid.cell(c);
    const int m = static_cast<int>(p.cell_of.size());
    std::vector<long> far(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const Vec3i d = p.grid.cell(cells[k]) * m - sum;
        far[k] = static_cast<long>(d.x) * d.x + static_cast<long>(d.y) * d.y + static_cast<long>(d.z) * d.z;
        if (rng) far[k] += static_cast<long>((*rng)() % static_cast<unsigned>(m * m + 1));
    }
    return far;
}

bool canMove(const Grid& g, int c)
{
    for (int mv = 0; mv < 6; ++mv)
        if (g.legal(c, mv) >= 0) return true;
    return false;
}

} // namespace

std::vector<int> peelRanks(const Problem& p, bool keep_placed, std::mt19937* rng)
{
    std::vector<int> rank = p.depth;
    // Take the target apart on its own, one cell at a time: a cell may go when it has a legal move
    // out (by the same rules, the rest of the target as the only cubes) and its leaving keeps the
    // rest connected; far from the cubes first. Built the other way round, every cell then has a
    // way in while the cells after it are still open, and the part built so far stays connected.
    const int n = p.grid.size();
    Grid g = p.grid;
    std::vector<int> cell_of;
    for (int c = 0; c < n; ++c) {
        if (g.occupied(c)) g.clear(c);
        if (p.want[c] >= 0) cell_of.push_back(c);
    }
    // Cells whose cube is already in place are taken apart last, so they come first in the build
    // order: the build then works round them instead of around a cell it would have to empty.
    std::vector<char> keep;
    for (std::size_t k = 0; k < cell_of.size(); ++k) {
        g.set(cell_of[k], static_cast<int>(k));
        keep.push_back(keep_placed && p.grid.occupied(cell_of[k]) && p.matched(p.grid.at(cell_of[k])) ? 1 : 0);
    }
    const std::vector<long> far = farness(p, cell_of, rng);
    const int total = static_cast<int>(cell_of.size());
    std::vector<int> rest(total); // rest[k]: index into cell_of of the k-th remaining cell
    for (int k = 0; k < total; ++k) rest[k] = k;
    std::vector<int> restCells;
    for (int peeled = 0; peeled < total; ++peeled) {
        restCells.clear();
        for (std::size_t k = 0; k < rest.size(); ++k) {
            restCells.push_back(cell_of[rest[k]]);
            g.set(cell_of[rest[k]], static_cast<int>(k));
        }
        const std::vector<char> art = articulationPoints(g, restCells);
        int pick = -1;
        bool pickFree = false, pickKeep = false;
        for (std::size_t k = 0; k < rest.size(); ++k) {
            if (art[k]) continue;
            const bool free = canMove(g, restCells[k]);
            const bool kept = keep[rest[k]] != 0;
            if (pick < 0 || (free && !pickFree) ||
                (free == pickFree && ((pickKeep && !kept) || (kept == pickKeep && far[rest[k]] > far[rest[pick]])))) {
                pick = static_cast<int>(k);
                pickFree = free;
                pickKeep = kept;
            }
        }
        if (pick < 0) pick = 0; // a connected rest always has a cell that is no articulation point
        rank[restCells[pick]] = peeled;
        g.clear(restCells[pick]);
        rest.erase(rest.begin() + pick);
    }
    return rank;
}

std::vector<int> keptCore(const Problem& p)
{
    // In the peel that takes the cells whose cube is in place last, those taken after every other
    // cell form a connected part that the build order builds first: their cubes are in no cell's
    // way. A cell in place taken earlier stands in the way of a cell built after it.
    const std::vector<int> rank = peelRanks(p, true, nullptr);
    auto inPlace = [&](int c) { return p.grid.occupied(c) && p.matched(p.grid.at(c)); };
    int lastOther = -1;
    for (int c = 0; c < p.grid.size(); ++c)
        if (p.want[c] >= 0 && !inPlace(c)) lastOther = std::max(lastOther, rank[c]);
    std::vector<int> out;
    for (int c = 0; c < p.grid.size(); ++c)
        if (p.want[c] >= 0 && rank[c] > lastOther) out.push_back(c);
    return out;
}

} // namespace evmc::core::planner_detail
