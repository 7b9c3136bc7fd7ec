#include "planner_grid.h"

#include "evmc/core/articulation_points.h"

#include <algorithm>
#include <limits>

namespace evmc::core::planner_detail {

std::int64_t Grid::cellsFor(const std::vector<Vec3i>& cells, int roam, Vec3i* extent)
{
    if (cells.empty()) return 0;
    std::int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = cells.front()[k];
    for (const Vec3i& c : cells)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min<std::int64_t>(lo[k], c[k]);
            hi[k] = std::max<std::int64_t>(hi[k], c[k]);
        }
    const std::int64_t pad = 2 * (roam + kCheckReach);
    std::int64_t n = 1;
    for (int k = 0; k < 3; ++k) {
        const std::int64_t side = hi[k] - lo[k] + 1;
        if (extent) (*extent)[k] = static_cast<int>(std::min<std::int64_t>(side, std::numeric_limits<int>::max()));
        // Saturate: three sides of 2^32 would overflow 64 bits.
        constexpr std::int64_t kHuge = std::int64_t{1} << 62;
        n = n > kHuge / (side + pad) ? kHuge : n * (side + pad);
    }
    return n;
}

Grid::Grid(const std::vector<Vec3i>& cells, int roam)
{
    Vec3i lo = cells.empty() ? Vec3i{} : cells.front(), hi = lo;
    for (const Vec3i& c : cells)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], c[k]);
            hi[k] = std::max(hi[k], c[k]);
        }
    const int pad = roam + kCheckReach;
    lo_ = lo - Vec3i{pad, pad, pad};
    nx_ = hi.x - lo.x + 1 + 2 * pad;
    ny_ = hi.y - lo.y + 1 + 2 * pad;
    nz_ = hi.z - lo.z + 1 + 2 * pad;
    occ_.assign(static_cast<std::size_t>(nx_) * ny_ * nz_, -1);
    usable_.assign(occ_.size(), 0);
    for (int z = kCheckReach; z < nz_ - kCheckReach; ++z)
        for (int y = kCheckReach; y < ny_ - kCheckReach; ++y)
            for (int x = kCheckReach; x < nx_ - kCheckReach; ++x) usable_[x + nx_ * (y + ny_ * z)] = 1;

    auto flat = [&](const Vec3i& v) { return v.x + nx_ * (v.y + ny_ * v.z); };
    for (int k = 0; k < 6; ++k) face_[k] = flat(kFaceDirections[k]);
    for (int m = 0; m < 6; ++m) {
        const Axis axis = axisFromIndex(m / 2);
        const Direction dir = (m % 2 == 0) ? Direction::CCW : Direction::CW;
        const auto sides = inPlaneDirections(axis);
        for (int k = 0; k < 4; ++k) {
            const Vec3i i = sides[k];
            const Vec3i j = motionDirection(axis, dir, i);
            MoveShape& s = shapes_[m * 4 + k];
            s.axis = axis;
            s.direction = dir;
            s.di = flat(i);
            s.dj = flat(j);
            s.trav_dest = flat(j);
            s.pivot_dest = flat(i + j);
            s.trav_empty = {flat(j), flat(-i), flat(j - i)};
            s.pivot_empty = {flat(j), flat(j * 2), flat(i + j * 2), flat(-i), flat(j - i)};
        }
    }
}

bool Grid::contains(const Vec3i& c) const
{
    const Vec3i d = c - lo_;
    if (d.x < kCheckReach || d.y < kCheckReach || d.z < kCheckReach) return false;
    if (d.x >= nx_ - kCheckReach || d.y >= ny_ - kCheckReach || d.z >= nz_ - kCheckReach) return false;
    return true;
}

int Grid::legal(int from, int m, bool* traversal) const
{
    for (int k = 0; k < 4; ++k) {
        const MoveShape& s = shapes_[m * 4 + k];
        if (occ_[from + s.di] < 0) continue;
        if (occ_[from + s.di + s.dj] >= 0) {
            bool ok = true;
            for (int off : s.trav_empty)
                if (occ_[from + off] >= 0) {
                    ok = false;
                    break;
                }
            if (!ok || !usable_[from + s.trav_dest]) continue;
            if (traversal) *traversal = true;
            return from + s.trav_dest;
        }
        bool ok = true;
        for (int off : s.pivot_empty)
            if (occ_[from + off] >= 0) {
                ok = false;
                break;
            }
        if (!ok || !usable_[from + s.pivot_dest]) continue;
        if (traversal) *traversal = false;
        return from + s.pivot_dest;
    }
    return -1;
}

std::vector<char> articulationPoints(const Grid& g, const std::vector<int>& cellOfSlot)
{
    std::vector<char> art;
    const auto& face = g.faceOffsets();
    core::articulationPoints(
        static_cast<int>(cellOfSlot.size()), [&](int u, int k) { return g.at(cellOfSlot[u] + face[k]); }, art);
    return art;
}

std::vector<char> outsideCells(const Grid& g)
{
    // Empty cells joined through empty cells to the border of the region (where cubes roam).
    std::vector<char> outside(g.size(), 0);
    std::vector<int> queue;
    for (int c = 0; c < g.size(); ++c)
        if (g.usable(c) && !g.occupied(c))
            for (int f : g.faceOffsets())
                if (!g.usable(c + f)) {
                    outside[c] = 1;
                    queue.push_back(c);
                    break;
                }
    for (std::size_t k = 0; k < queue.size(); ++k)
        for (int f : g.faceOffsets()) {
            const int q = queue[k] + f;
            if (g.usable(q) && !g.occupied(q) && !outside[q]) {
                outside[q] = 1;
                queue.push_back(q);
            }
        }
    return outside;
}

std::vector<char> sealingCells(const Grid& g, const std::vector<int>& want)
{
    // Iterative Tarjan over the empty usable cells and one extra node, the outside, joined to every
    // empty cell on the border of the usable region. Counting the empty target cells in each DFS
    // subtree tells which cut cells hold target cells behind them.
    const int n = g.size();
    const int outside = n;
    const auto& face = g.faceOffsets();
    // Only over the box of the cubes and the target cells, one cell wider (within the usable
    // region): the empty cells beyond it, off the target, each walk straight out to the border, and
    // none is a cut cell (the box's empty layer round the cubes joins round it), so they stand for
    // the outside. The same cut cells, over fewer cells where the cubes stay clear of the border
    // (the planner asks once per round, and once per cube that the repairs take out).
    const Vec3i lo = g.cell(0), hi = g.cell(n - 1);
    const int dims[3] = {hi.x - lo.x + 1, hi.y - lo.y + 1, hi.z - lo.z + 1};
    int b0[3] = {dims[0], dims[1], dims[2]}, b1[3] = {-1, -1, -1};
    for (int z = 0, c = 0; z < dims[2]; ++z)
        for (int y = 0; y < dims[1]; ++y)
            for (int x = 0; x < dims[0]; ++x, ++c)
                if (g.occupied(c) || want[c] >= 0) {
                    const int v[3] = {x, y, z};
                    for (int k = 0; k < 3; ++k) {
                        b0[k] = std::min(b0[k], v[k]);
                        b1[k] = std::max(b1[k], v[k]);
                    }
                }
    const bool any = b1[0] >= 0;
    for (int k = 0; k < 3; ++k) {
        b0[k] = any ? std::max(b0[k] - 1, kCheckReach) : 0;
        b1[k] = any ? std::min(b1[k] + 1, dims[k] - 1 - kCheckReach) : dims[k] - 1;
    }
    // The work arrays live on between calls (the planner asks once per round).
    thread_local std::vector<int> cells, border, disc, low, parent, next, behind, stack;
    thread_local std::vector<char> isBorder, inBox;
    inBox.assign(n, 0);
    cells.clear();
    for (int z = b0[2]; z <= b1[2]; ++z)
        for (int y = b0[1]; y <= b1[1]; ++y) {
            const int row = dims[0] * (y + dims[1] * z);
            for (int x = b0[0]; x <= b1[0]; ++x) {
                const int c = row + x;
                inBox[c] = 1;
                if (g.usable(c) && !g.occupied(c)) cells.push_back(c);
            }
        }
    auto open = [&](int c) { return inBox[c] && g.usable(c) && !g.occupied(c); };
    if (isBorder.size() != static_cast<std::size_t>(n)) isBorder.assign(n, 0);
    if (disc.size() != static_cast<std::size_t>(n) + 1) {
        disc.assign(n + 1, -1);
        low.assign(n + 1, 0);
        parent.assign(n + 1, -1);
        next.assign(n + 1, 0);
        behind.assign(n + 1, 0);
    }
    border.clear();
    for (int c : cells) {
        isBorder[c] = 0;
        disc[c] = -1;
        parent[c] = -1;
        next[c] = 0;
        behind[c] = 0;
        for (int f : face)
            if (!g.usable(c + f) || !inBox[c + f]) {
                border.push_back(c);
                isBorder[c] = 1;
                break;
            }
    }
    disc[outside] = -1;
    parent[outside] = -1;
    next[outside] = 0;
    behind[outside] = 0;
    std::vector<char> seal(n, 0);
    stack.clear();
    int timer = 0;
    disc[outside] = low[outside] = timer++;
    stack.push_back(outside);
    while (!stack.empty()) {
        const int u = stack.back();
        int v = -1;
        if (u == outside) {
            if (next[u] < static_cast<int>(border.size())) v = border[next[u]++];
        } else if (next[u] < 7) {
            const int k = next[u]++;
            if (k == 6) {
                // A border cell also touches the outside.
                v = isBorder[u] ? outside : -2;
            } else {
                v = open(u + face[k]) ? u + face[k] : -2;
            }
        }
        if (v == -2) continue;
        if (v >= 0) {
            if (disc[v] < 0) {
                parent[v] = u;
                disc[v] = low[v] = timer++;
                behind[v] = (v != outside && want[v] >= 0) ? 1 : 0;
                stack.push_back(v);
            } else if (v != parent[u]) {
                low[u] = std::min(low[u], disc[v]);
            }
            continue;
        }
        stack.pop_back();
        const int p = parent[u];
        if (p < 0) continue;
        low[p] = std::min(low[p], low[u]);
        behind[p] += behind[u];
        if (p != outside && low[u] >= disc[p] && behind[u] > 0) seal[p] = 1;
    }
    return seal;
}

namespace {
// The 3 x 3 x 3 block round `c`, centre left out, as articulation_points.h reads it.
template <class Holds> bool joinedRound(const Grid& g, int c, Holds&& holds)
{
    const auto& face = g.faceOffsets();
    const int dx = face[0], dy = face[2], dz = face[4];
    bool block[27];
    int i = 0;
    for (int z = -1; z <= 1; ++z)
        for (int y = -1; y <= 1; ++y)
            for (int x = -1; x <= 1; ++x, ++i) block[i] = i != 13 && holds(c + x * dx + y * dy + z * dz);
    return reconnectsLocally(block);
}
} // namespace

bool LocalCuts::articulation(int slot)
{
    if (joinedRound(g_, cellOf_[slot], [&](int c) { return g_.occupied(c); })) return false;
    if (!artKnown_) {
        art_ = articulationPoints(g_, cellOf_);
        artKnown_ = true;
    }
    return art_[slot] != 0;
}

bool LocalCuts::seals(int cell)
{
    if (!open(cell)) return false;
    bool border = false;
    for (int f : g_.faceOffsets()) border |= !g_.usable(cell + f);
    // A border cell also touches the outside, which the block does not show.
    if (!border && joinedRound(g_, cell, [&](int c) { return open(c); })) return false;
    if (!sealKnown_) {
        // Where the cube of `home` is out on its search, it is put back for the computation.
        const bool out = home >= 0 && !g_.occupied(home);
        int slot = -1;
        if (out) {
            for (std::size_t s = 0; s < cellOf_.size() && slot < 0; ++s)
                if (cellOf_[s] == home) slot = static_cast<int>(s);
            g_.set(home, slot);
        }
        seal_ = sealingCells(g_, want_);
        if (out) g_.clear(home);
        sealKnown_ = true;
    }
    return seal_[cell] != 0;
}

} // namespace evmc::core::planner_detail
