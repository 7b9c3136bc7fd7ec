// The shape the first phase of "clear the target first" moves the cubes to (planner.cpp:
// clearTheTarget(), docs/planner.md).
#include "planner_problem.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>
#include <queue>
#include <set>
#include <tuple>

namespace evmc::core {

namespace planner_detail {

namespace {

// The bounding box of the start and the target, one cell wider: a way that leaves it is never
// shorter than one round its rim (clamping a way to the box keeps each step or drops it), so the
// searches stay in it and end (before, they spread through the open space round 10,000-cube
// shapes until their bound of a million cells and gave up, after 6-8 s). Flat indices, with
// per-search stamps so a search need not clear the arrays.
class Box {
public:
    explicit Box(const std::vector<Vec3i>& cells)
    {
        lo_ = hi_ = cells.front();
        for (const Vec3i& c : cells)
            for (int k = 0; k < 3; ++k) {
                lo_[k] = std::min(lo_[k], c[k] - 1);
                hi_[k] = std::max(hi_[k], c[k] + 1);
            }
        n_ = hi_ - lo_ + Vec3i{1, 1, 1};
        const std::size_t size =
            static_cast<std::size_t>(n_.x) * static_cast<std::size_t>(n_.y) * static_cast<std::size_t>(n_.z);
        flags_.assign(size, 0);
        stamp_.assign(size, 0);
        link_.assign(size, -1);
        dist_.assign(size, 0);
    }
    bool inside(const Vec3i& c) const
    {
        return c.x >= lo_.x && c.y >= lo_.y && c.z >= lo_.z && c.x <= hi_.x && c.y <= hi_.y && c.z <= hi_.z;
    }
    int index(const Vec3i& c) const { return (c.x - lo_.x) + n_.x * ((c.y - lo_.y) + n_.y * (c.z - lo_.z)); }
    Vec3i cell(int i) const { return {lo_.x + i % n_.x, lo_.y + (i / n_.x) % n_.y, lo_.z + i / (n_.x * n_.y)}; }
    // f(index) for each face neighbour of cell `i` inside the box, in kFaceDirections' order.
    template <class F> void forNeighbours(int i, F f) const
    {
        for (const Vec3i& d : kFaceDirections)
            if (const Vec3i n = cell(i) + d; inside(n)) f(index(n));
    }

    static constexpr std::uint8_t kTarget = 1, kCell = 2, kMain = 4, kPiece = 8, kHollow = 16;
    std::vector<std::uint8_t> flags_; // kTarget: on the target (not kept); kCell: in the shape;
                                      // kHollow: in a hollow the target encloses
    // One search's marks: stamp_ == epoch_ when seen, with link_ the cell it was reached from and
    // dist_ its distance.
    std::vector<int> stamp_, link_, dist_;
    int epoch_ = 0;

private:
    Vec3i lo_, hi_, n_;
};

// The shape's pieces (face-connected), largest first and, of equal size, in the order of their
// smallest cell: the order Lattice::components() gives for cubes added in cell order.
std::vector<std::vector<int>> piecesOf(Box& box, const std::set<Vec3i>& cells)
{
    std::vector<std::vector<int>> out;
    ++box.epoch_;
    for (const Vec3i& c0 : cells) {
        const int i0 = box.index(c0);
        if (box.stamp_[i0] == box.epoch_) continue;
        box.stamp_[i0] = box.epoch_;
        std::vector<int> piece{i0};
        for (std::size_t k = 0; k < piece.size(); ++k)
            box.forNeighbours(piece[k], [&](int i) {
                if ((box.flags_[i] & Box::kCell) && box.stamp_[i] != box.epoch_) {
                    box.stamp_[i] = box.epoch_;
                    piece.push_back(i);
                }
            });
        out.push_back(std::move(piece));
    }
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    return out;
}

// The cells joining the piece to the main part over cells off the target, the ends left out
// (breadth-first from the piece's cells in cell order); nullopt when there is none.
std::optional<std::vector<Vec3i>> roundTheTarget(Box& box, const std::vector<Vec3i>& piece)
{
    ++box.epoch_;
    std::deque<int> queue;
    for (const Vec3i& c : piece) {
        const int i = box.index(c);
        box.stamp_[i] = box.epoch_;
        box.link_[i] = -1;
        queue.push_back(i);
    }
    while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        for (const Vec3i& d : kFaceDirections) {
            const Vec3i n = box.cell(c) + d;
            if (!box.inside(n)) continue;
            const int i = box.index(n);
            if (box.stamp_[i] == box.epoch_ || (box.flags_[i] & (Box::kTarget | Box::kHollow))) continue;
            box.stamp_[i] = box.epoch_;
            box.link_[i] = c;
            if (box.flags_[i] & Box::kMain) {
                std::vector<Vec3i> way;
                for (int w = c; box.link_[w] >= 0; w = box.link_[w]) way.push_back(box.cell(w));
                return way;
            }
            queue.push_back(i);
        }
    }
    return std::nullopt;
}

// The cells joining the piece to the main part that cross the fewest cells of the target (a 0-1
// breadth-first search: a target cell costs one, any other nothing; hollow cells, where they are
// marked, cannot be crossed), the ends left out; nullopt when there is none (the main part is
// reachable through the box unless hollows wall the piece in).
std::optional<std::vector<Vec3i>> throughFewestTargetCells(Box& box, const std::vector<Vec3i>& piece)
{
    // Level by level (target cells crossed), breadth-first within a level, so the nearest way
    // wins.
    ++box.epoch_;
    std::deque<int> level, next;
    for (const Vec3i& c : piece) {
        const int i = box.index(c);
        box.stamp_[i] = box.epoch_;
        box.dist_[i] = 0;
        box.link_[i] = -1;
        level.push_back(i);
    }
    for (int d = 0; !level.empty(); ++d) {
        while (!level.empty()) {
            const int c = level.front();
            level.pop_front();
            if (box.dist_[c] != d) continue;
            if (box.flags_[c] & Box::kMain) {
                std::vector<Vec3i> way;
                for (int w = box.link_[c]; box.link_[w] >= 0; w = box.link_[w]) way.push_back(box.cell(w));
                return way;
            }
            for (const Vec3i& f : kFaceDirections) {
                const Vec3i n = box.cell(c) + f;
                if (!box.inside(n)) continue;
                const int i = box.index(n);
                if (box.flags_[i] & Box::kHollow) continue;
                const int w = (box.flags_[i] & Box::kTarget) ? 1 : 0;
                if (box.stamp_[i] == box.epoch_ && box.dist_[i] <= d + w) continue;
                box.stamp_[i] = box.epoch_;
                box.dist_[i] = d + w;
                box.link_[i] = c;
                (w ? next : level).push_back(i);
            }
        }
        std::swap(level, next);
    }
    return std::nullopt;
}

// Per box cell: 1 where a way over cells off the target joins it to the box's rim (the box is one
// cell wider than the start and the target, so its rim is off the target and joined all round).
std::vector<char> openToTheRim(const Box& box, const std::vector<TargetCell>& target)
{
    std::vector<char> wall(box.flags_.size(), 0);
    for (const TargetCell& t : target) wall[static_cast<std::size_t>(box.index(t.cell))] = 1;
    std::vector<char> open(box.flags_.size(), 0);
    std::deque<int> queue;
    const Vec3i lo = box.cell(0), hi = box.cell(static_cast<int>(box.flags_.size()) - 1);
    for (int i = 0; i < static_cast<int>(box.flags_.size()); ++i) {
        const Vec3i c = box.cell(i);
        if (c.x == lo.x || c.y == lo.y || c.z == lo.z || c.x == hi.x || c.y == hi.y || c.z == hi.z) {
            open[static_cast<std::size_t>(i)] = 1;
            queue.push_back(i);
        }
    }
    while (!queue.empty()) {
        const int c = queue.front();
        queue.pop_front();
        box.forNeighbours(c, [&](int n) {
            const std::size_t i = static_cast<std::size_t>(n);
            if (open[i] || wall[i]) return;
            open[i] = 1;
            queue.push_back(n);
        });
    }
    return open;
}

} // namespace

// The cells of the first phase of clearTheTarget(): the start's cells off the target, joined where
// target cells held them together (the shortest way over cells off the target), filled up with
// the cells off the target nearest the target. Empty when that cannot be done.
std::vector<TargetCell> clearedShape(const Lattice& start, const std::vector<TargetCell>& target,
                                     const std::vector<Vec3i>& keep, bool hollowFree)
{
    if (start.size() == 0 || target.empty()) return {};
    // The kept cells count as off the target: their cubes stay, the others join them.
    const std::set<Vec3i> kept(keep.begin(), keep.end());
    std::set<Vec3i> onTarget;
    for (const TargetCell& t : target)
        if (!kept.contains(t.cell)) onTarget.insert(t.cell);
    std::vector<Vec3i> all;
    for (const Cube& c : start.cubes()) all.push_back(c.cell);
    for (const TargetCell& t : target) all.push_back(t.cell);
    Box box(all);
    for (const Vec3i& c : onTarget) box.flags_[static_cast<std::size_t>(box.index(c))] |= Box::kTarget;
    // hollowFree: the hollows the target encloses (cells off the target that no way off the
    // target joins to the box's rim) hold no cell of the shape: their cubes leave them in this
    // phase, while the target round them is being emptied, and no cube that leaves the target
    // stops in them. The build after this phase closes the target round its hollows, and a cube
    // left in one is walled in for good (a hull problem, 1,378 cubes: three cubes of the type of
    // the last three cells stayed in its rooms). Otherwise a hollow's piece is joined to the rest
    // through the fewest cells of the shell, which stay filled (what completes the other two hull
    // problems measured: plan() tries the hollow-free shape where this one leaves a cube still to
    // place in a hollow).
    const std::vector<char> open = hollowFree ? openToTheRim(box, target) // the kept cells enclose too
                                              : std::vector<char>(box.flags_.size(), 1);
    for (std::size_t i = 0; hollowFree && i < open.size(); ++i)
        if (!open[i] && !(box.flags_[i] & Box::kTarget) && !kept.contains(box.cell(static_cast<int>(i))))
            box.flags_[i] |= Box::kHollow;
    std::set<Vec3i> cells;
    for (const Cube& c : start.cubes())
        if (kept.contains(c.cell) || (!onTarget.contains(c.cell) && open[static_cast<std::size_t>(box.index(c.cell))]))
            cells.insert(c.cell);
    // Every cube on the target or in its hollows: the shape grows from a cell off the target
    // next to it.
    if (cells.empty() && hollowFree)
        for (const TargetCell& t : target) {
            for (const Vec3i& d : kFaceDirections)
                if (const Vec3i n = t.cell + d; box.inside(n) && !onTarget.contains(n) && !kept.contains(n) &&
                                                open[static_cast<std::size_t>(box.index(n))]) {
                    cells.insert(n);
                    break;
                }
            if (!cells.empty()) break;
        }
    if (cells.empty() || cells.size() == start.size()) return {};
    for (const Vec3i& c : cells) box.flags_[static_cast<std::size_t>(box.index(c))] |= Box::kCell;
    for (;;) {
        const std::vector<std::vector<int>> pieces = piecesOf(box, cells);
        if (pieces.size() <= 1) break;
        for (int i : pieces[0]) box.flags_[static_cast<std::size_t>(i)] |= Box::kMain;
        std::vector<Vec3i> piece;
        for (int i : pieces[1]) piece.push_back(box.cell(i));
        std::sort(piece.begin(), piece.end());
        std::optional<std::vector<Vec3i>> way = roundTheTarget(box, piece);
        // A piece in a hollow the target encloses (not with hollowFree), or kept cells walled in
        // by it: joined through the fewest target cells, which stay filled while the rest is
        // cleared.
        if (!way) way = throughFewestTargetCells(box, piece);
        for (int i : pieces[0]) box.flags_[static_cast<std::size_t>(i)] &= static_cast<std::uint8_t>(~Box::kMain);
        if (!way) return {};
        for (const Vec3i& c : *way) {
            cells.insert(c);
            box.flags_[static_cast<std::size_t>(box.index(c))] |= Box::kCell;
        }
        if (cells.size() > start.size()) return {};
    }
    // Filled up with the cells off the target nearest the target, grown from the shape: the
    // cubes leaving the target stop next to it, and the build fetches them from there (the
    // held-out-like problems, docs/planner-history.md "Session 9"). Before, the cells next to the shape
    // were taken in the order of their coordinates, on whatever side of the start that was.
    ++box.epoch_;
    std::deque<int> bfs;
    for (const TargetCell& t : target) {
        const int i = box.index(t.cell);
        box.stamp_[i] = box.epoch_;
        box.dist_[i] = 0;
        bfs.push_back(i);
    }
    while (!bfs.empty()) {
        const int c = bfs.front();
        bfs.pop_front();
        box.forNeighbours(c, [&](int i) {
            if (box.stamp_[i] == box.epoch_) return;
            box.stamp_[i] = box.epoch_;
            box.dist_[i] = box.dist_[c] + 1;
            bfs.push_back(i);
        });
    }
    // Nearest the target first, then in the order the cells came next to the shape.
    using Item = std::tuple<int, long, int>; // distance to the target, order, box index
    std::priority_queue<Item, std::vector<Item>, std::greater<>> frontier;
    long order = 0;
    std::set<Vec3i> seen(cells.begin(), cells.end());
    auto offer = [&](const Vec3i& c) {
        for (const Vec3i& d : kFaceDirections) {
            const Vec3i n = c + d;
            if (!box.inside(n) || seen.contains(n) || onTarget.contains(n)) continue;
            seen.insert(n);
            const int i = box.index(n);
            if (!open[static_cast<std::size_t>(i)]) continue;
            frontier.push({box.dist_[static_cast<std::size_t>(i)], order++, i});
        }
    };
    for (const Vec3i& c : cells) offer(c);
    while (!frontier.empty() && cells.size() < start.size()) {
        const Vec3i c = box.cell(std::get<2>(frontier.top()));
        frontier.pop();
        cells.insert(c);
        offer(c);
    }
    // The box can hold fewer free cells than there are cubes (a solid block mostly on its
    // target): the rest grow outside it, next to the shape, breadth first.
    for (std::deque<Vec3i> grow(cells.begin(), cells.end()); !grow.empty() && cells.size() < start.size();) {
        const Vec3i c = grow.front();
        grow.pop_front();
        for (const Vec3i& d : kFaceDirections) {
            const Vec3i n = c + d;
            if (cells.size() >= start.size()) break;
            if (seen.contains(n) || onTarget.contains(n)) continue;
            seen.insert(n);
            cells.insert(n);
            grow.push_back(n);
        }
    }
    std::vector<TargetCell> out;
    for (const Vec3i& c : cells) out.push_back({c, 0});
    return out;
}

int cubesInHollows(const Lattice& l, const std::vector<TargetCell>& target)
{
    if (target.empty()) return 0;
    std::vector<Vec3i> all;
    for (const Cube& c : l.cubes()) all.push_back(c.cell);
    for (const TargetCell& t : target) all.push_back(t.cell);
    const Box box(all);
    const std::vector<char> open = openToTheRim(box, target);
    std::set<Vec3i> onTarget;
    for (const TargetCell& t : target) onTarget.insert(t.cell);
    int n = 0;
    for (const Cube& c : l.cubes())
        n += !onTarget.contains(c.cell) && !open[static_cast<std::size_t>(box.index(c.cell))];
    return n;
}

} // namespace planner_detail

} // namespace evmc::core
