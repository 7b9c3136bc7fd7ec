// The build order "the reverse of taking the target apart" (ConstructiveSettings::order 7).
#include "planner_problem.h"

#include "evmc/core/articulation_points.h"

#include <algorithm>
#include <cstdint>
#include <set>
#include <tuple>

namespace evmc::core::planner_detail {

namespace {

// How far beyond the target's low end the point of PeelFrom::LowEnd stands, in cells: the build's
// front is then a sphere round that point, not a plane. Measured with the sweep in every
// reverse-peel attempt (hull seed 3, the target cleared at once): at 3 cells the first clearing's
// build completed, at 1 and at 100 it stopped at 1,633 and 1,625 of 1,641 (docs/planner-history.md,
// "Session 19").
constexpr int kPeelBeyond = 3;

// Far from the point `from` names first (built last), with random ties when `rng` is given. The
// distances are scaled by the number of cubes (the centre is their sum), in 64 bits.
std::vector<long> farness(const Problem& p, const std::vector<int>& cells, std::mt19937* rng, PeelFrom from)
{
    const std::int64_t m = static_cast<std::int64_t>(p.cell_of.size());
    std::int64_t point[3] = {0, 0, 0}; // times m
    if (from == PeelFrom::LowEnd && !cells.empty()) {
        Vec3i lo = p.grid.cell(cells.front()), hi = lo;
        for (int c : cells) {
            const Vec3i v = p.grid.cell(c);
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], v[a]);
                hi[a] = std::max(hi[a], v[a]);
            }
        }
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
        // The middle of the other two axes rounded down wherever the target stands.
        for (int a = 0; a < 3; ++a) point[a] = m * (lo[a] + (hi[a] - lo[a]) / 2);
        point[axis] = m * (lo[axis] - kPeelBeyond);
    } else {
        for (int c : p.cell_of)
            for (int a = 0; a < 3; ++a) point[a] += p.grid.cell(c)[a];
    }
    std::vector<long> far(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        const Vec3i v = p.grid.cell(cells[k]);
        std::int64_t d2 = 0;
        for (int a = 0; a < 3; ++a) {
            const std::int64_t d = m * v[a] - point[a];
            d2 += d * d;
        }
        far[k] = static_cast<long>(d2);
        if (rng) far[k] += static_cast<long>((*rng)() % static_cast<std::uint64_t>(m * m + 1));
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

std::vector<int> peelRanks(const Problem& p, bool keep_placed, std::mt19937* rng, PeelFrom from)
{
    std::vector<int> rank = p.depth;
    // Take the target apart on its own, one cell at a time: a cell may go when it has a legal move
    // out (by the same rules, the rest of the target as the only cubes) and its leaving keeps the
    // rest connected; far from the cubes (or `from`'s point) first. Built the other way round,
    // every cell then has a way in while the cells after it are still open, and the part built so
    // far stays connected.
    // Each step takes the first cell in the order (free to move, not in place, far, lowest index)
    // that is no articulation point. The order changes only round the cell taken (a move looks at
    // most two cells away), and most cells show locally that the rest joins round them; the whole
    // rest's articulation points are found only in a step where the block round a candidate does
    // not show it. Recomputing everything every step made this quadratic: 3-4 s for 10,000 cubes,
    // spent again by every attempt of that order.
    const int n = p.grid.size();
    Grid g = p.grid;
    std::vector<int> cell_of;
    for (int c = 0; c < n; ++c) {
        if (g.occupied(c)) g.clear(c);
        if (p.want[c] >= 0) cell_of.push_back(c);
    }
    const int total = static_cast<int>(cell_of.size());
    // Cells whose cube is already in place are taken apart last, so they come first in the build
    // order: the build then works round them instead of around a cell it would have to empty.
    std::vector<char> keep(cell_of.size()), free(cell_of.size());
    for (int k = 0; k < total; ++k) {
        g.set(cell_of[k], k);
        keep[k] = keep_placed && p.grid.occupied(cell_of[k]) && p.matched(p.grid.at(cell_of[k])) ? 1 : 0;
    }
    const std::vector<long> far = farness(p, cell_of, rng, from);
    // Ordered best first: free, then not kept, then farthest, then the lowest index.
    using Key = std::tuple<int, int, long, int>;
    auto keyOf = [&](int k) { return Key{free[k] ? 0 : 1, keep[k], -far[k], k}; };
    std::set<Key> order;
    for (int k = 0; k < total; ++k) {
        free[k] = canMove(g, cell_of[k]) ? 1 : 0;
        order.insert(keyOf(k));
    }
    // The cells within `reach` of c (-1 for those off the grid), in the order of a 3x3x3 block.
    const Vec3i lo = g.cell(0), hi = g.cell(n - 1);
    auto around = [&](int c, int reach, auto&& onCell) {
        const Vec3i v = g.cell(c);
        for (int dz = -reach; dz <= reach; ++dz)
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const Vec3i w{v.x + dx, v.y + dy, v.z + dz};
                    const bool inside =
                        w.x >= lo.x && w.y >= lo.y && w.z >= lo.z && w.x <= hi.x && w.y <= hi.y && w.z <= hi.z;
                    onCell(inside ? g.index(w) : -1);
                }
    };
    // Where the block round a cell shows no way round it (SplitSearch: most of the whole rest's
    // articulation points spared, which made the peel take 1.3-1.5 s at 10,000 cubes, spent again
    // after every repair that takes cubes out, the first cells in the order being articulation
    // points step after step).
    SplitSearch split(n);
    const int most = std::max(512, total / 8);
    std::vector<char> art;
    for (int peeled = 0; peeled < total; ++peeled) {
        bool artKnown = false;
        int pick = -1;
        for (const Key& key : order) {
            const int k = std::get<3>(key);
            bool block[27];
            int i = 0;
            around(cell_of[k], 1, [&](int c) { block[i++] = c >= 0 && c != cell_of[k] && g.occupied(c); });
            if (reconnectsLocally(block)) {
                pick = k;
                break;
            }
            if (!artKnown) {
                const int way = split.joinedWithout(g, cell_of[k], most);
                if (way == 1) {
                    pick = k;
                    break;
                }
                if (way == 0) continue;
                const auto& face = g.faceOffsets();
                core::articulationPoints(
                    total, [&](int u, int f) { return g.occupied(cell_of[u]) ? g.at(cell_of[u] + face[f]) : -1; }, art);
                artKnown = true;
            }
            if (!art[k]) {
                pick = k;
                break;
            }
        }
        if (pick < 0)
            pick = std::get<3>(*order.begin()); // a connected rest always has a cell that is no articulation point
        rank[cell_of[pick]] = peeled;
        order.erase(keyOf(pick));
        g.clear(cell_of[pick]);
        around(cell_of[pick], 2, [&](int c) {
            if (c < 0 || !g.occupied(c)) return;
            const int k = g.at(c);
            const char now = canMove(g, c) ? 1 : 0;
            if (now == free[k]) return;
            order.erase(keyOf(k));
            free[k] = now;
            order.insert(keyOf(k));
        });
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
