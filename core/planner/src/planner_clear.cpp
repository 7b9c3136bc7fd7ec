// The shape the first phase of "clear the target first" moves the cubes to (planner.cpp:
// clearTheTarget(), docs/planner.md).
#include "planner_problem.h"

#include <deque>
#include <map>
#include <optional>
#include <set>

namespace evmc::core {

namespace planner_detail {

namespace {

// The cells joining `piece` to `main` that cross the fewest cells of `onTarget` (a 0-1
// breadth-first search: a target cell costs one, any other nothing), the ends left out; nullopt
// when the search, bounded to a million cells, finds no way.
std::optional<std::vector<Vec3i>> throughFewestTargetCells(const std::set<Vec3i>& piece, const std::set<Vec3i>& main,
                                                           const std::set<Vec3i>& onTarget)
{
    // Level by level (target cells crossed), breadth-first within a level, so the nearest way
    // wins and the search does not wander off into the open space around.
    std::map<Vec3i, int> dist;
    std::map<Vec3i, Vec3i> parent;
    std::deque<Vec3i> level, next;
    for (const Vec3i& c : piece) {
        dist[c] = 0;
        parent[c] = c;
        level.push_back(c);
    }
    for (int d = 0; !level.empty(); ++d) {
        while (!level.empty()) {
            const Vec3i c = level.front();
            level.pop_front();
            if (dist[c] != d) continue;
            if (main.contains(c)) {
                std::vector<Vec3i> way;
                for (Vec3i w = parent[c]; !piece.contains(w); w = parent[w]) way.push_back(w);
                return way;
            }
            for (const Vec3i& f : kFaceDirections) {
                const Vec3i n = c + f;
                const int w = onTarget.contains(n) ? 1 : 0;
                const auto it = dist.find(n);
                if (it != dist.end() && it->second <= d + w) continue;
                if (dist.size() >= 1'000'000) return std::nullopt;
                dist[n] = d + w;
                parent[n] = c;
                (w ? next : level).push_back(n);
            }
        }
        std::swap(level, next);
    }
    return std::nullopt;
}

} // namespace

// The cells of the first phase of clearTheTarget(): the start's cells off the target, joined where
// target cells held them together (the shortest way over cells off the target), filled up with
// the nearest cells off the target. Empty when that cannot be done.
std::vector<TargetCell> clearedShape(const Lattice& start, const std::vector<TargetCell>& target,
                                     const std::vector<Vec3i>& keep)
{
    // The kept cells count as off the target: their cubes stay, the others join them.
    const std::set<Vec3i> kept(keep.begin(), keep.end());
    std::set<Vec3i> onTarget;
    for (const TargetCell& t : target)
        if (!kept.contains(t.cell)) onTarget.insert(t.cell);
    std::set<Vec3i> cells;
    for (const Cube& c : start.cubes())
        if (!onTarget.contains(c.cell)) cells.insert(c.cell);
    if (cells.empty() || cells.size() == start.size()) return {};
    for (;;) {
        Lattice l;
        int id = 1;
        for (const Vec3i& c : cells) l.add({id++, c, {}, 0});
        const auto pieces = l.components();
        if (pieces.size() <= 1) break;
        std::set<Vec3i> main, piece;
        for (int i : pieces[0]) main.insert(l.find(i)->cell);
        for (int i : pieces[1]) piece.insert(l.find(i)->cell);
        std::map<Vec3i, Vec3i> parent;
        std::deque<Vec3i> queue(piece.begin(), piece.end());
        for (const Vec3i& c : piece) parent[c] = c;
        std::optional<Vec3i> hit;
        while (!queue.empty() && !hit) {
            const Vec3i c = queue.front();
            queue.pop_front();
            for (const Vec3i& d : kFaceDirections) {
                const Vec3i n = c + d;
                if (parent.contains(n) || onTarget.contains(n)) continue;
                parent[n] = c;
                if (main.contains(n)) {
                    hit = c;
                    break;
                }
                if (parent.size() < 1'000'000) queue.push_back(n); // bounded: the pieces are near each other
            }
        }
        if (hit) {
            for (Vec3i c = *hit; !piece.contains(c); c = parent[c]) cells.insert(c);
        } else if (const auto way = throughFewestTargetCells(piece, main, onTarget)) {
            // The piece sits in a hollow the target encloses: joined through the target's shell,
            // whose cells on the way stay filled while the rest is cleared.
            cells.insert(way->begin(), way->end());
        } else {
            return {};
        }
        if (cells.size() > start.size()) return {};
    }
    std::deque<Vec3i> queue(cells.begin(), cells.end());
    std::set<Vec3i> seen(cells.begin(), cells.end());
    while (!queue.empty() && cells.size() < start.size()) {
        const Vec3i c = queue.front();
        queue.pop_front();
        for (const Vec3i& d : kFaceDirections) {
            const Vec3i n = c + d;
            if (seen.contains(n) || onTarget.contains(n)) continue;
            seen.insert(n);
            if (cells.size() < start.size()) {
                cells.insert(n);
                queue.push_back(n);
            }
        }
    }
    std::vector<TargetCell> out;
    for (const Vec3i& c : cells) out.push_back({c, 0});
    return out;
}

} // namespace planner_detail

} // namespace evmc::core
