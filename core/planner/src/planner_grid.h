// The planner's working state: a dense occupancy grid over the region the cubes may use, with the
// same move rules as maneuver.h evaluated on flat indices (the planner asks millions of them, and
// resolve() builds vectors for its reports). Plans are always re-checked with resolve() at the end.
#pragma once

#include "evmc/core/lattice.h"
#include "evmc/core/maneuver.h"
#include "evmc/core/split_search.h"

#include <array>
#include <cstdint>
#include <vector>

namespace evmc::core::planner_detail {

// One of the 24 (axis, direction, pivot side) combinations, as flat index offsets.
struct MoveShape {
    Axis axis;
    Direction direction;
    int di = 0, dj = 0;               // towards the pivot, direction of motion
    int trav_dest = 0;                // j
    int pivot_dest = 0;               // i + j
    std::array<int, 3> trav_empty{};  // j, -i, -i + j
    std::array<int, 5> pivot_empty{}; // j, 2j, i + 2j, -i, -i + j (the destination i + j apart)
};

struct Step {
    int slot = 0;          // the moving cube
    int from = 0, to = 0;  // flat cells
    std::uint8_t move = 0; // 0..5: axis * 2 + direction
    bool traversal = false;
};

// Checks reach two cells beyond a cube (C + 2j), so the grid reaches that far beyond the region
// (and StepCheck's blocks round a usable cell no farther).
inline constexpr int kCheckReach = 2;

class Grid {
public:
    // The grid is dense over the bounding box, so its memory follows the box, not the cubes: plan()
    // refuses up front when the box would have more cells than this (about 140 bytes a cell over
    // all the planner's per-cell arrays: some 600 MB at the limit).
    static constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;
    // The cells a grid for `cells` and `roam` would have (64-bit, so far-apart cells do not overflow).
    static std::int64_t cellsFor(const std::vector<Vec3i>& cells, int roam, Vec3i* extent = nullptr);

    // Cells within `roam` of the bounding box of `cells` may hold cubes.
    Grid(const std::vector<Vec3i>& cells, int roam);

    int index(const Vec3i& c) const { return (c.x - lo_.x) + nx_ * ((c.y - lo_.y) + ny_ * (c.z - lo_.z)); }
    Vec3i cell(int idx) const { return {lo_.x + idx % nx_, lo_.y + (idx / nx_) % ny_, lo_.z + idx / (nx_ * ny_)}; }
    bool contains(const Vec3i& c) const; // inside the region cubes may use
    bool usable(int idx) const { return usable_[idx] != 0; }
    int size() const { return static_cast<int>(occ_.size()); }

    int at(int idx) const { return occ_[idx]; } // cube slot or -1
    bool occupied(int idx) const { return occ_[idx] >= 0; }
    void set(int idx, int slot) { occ_[idx] = slot; }
    void clear(int idx) { occ_[idx] = -1; }

    const std::array<int, 6>& faceOffsets() const { return face_; }
    const std::array<MoveShape, 24>& shapes() const { return shapes_; }

    // The legal move of the cube at `from` for move m (axis * 2 + direction), the others as in the
    // grid (`from` itself is ignored). Returns the destination or -1. At most one pivot side can
    // give a legal move (maneuver.h), so the first that holds is the one core resolves.
    int legal(int from, int m, bool* traversal = nullptr) const;
    // Every move of a cube at `from` for move m whose cells other than the destination hold;
    // onMove(dest, traversal) decides about the destination (empty, or holding a cube that could come
    // from there: moves are reversible, the same cells swept, so the reverse searches use this).
    template <class OnMove> void movesInto(int from, int m, OnMove&& onMove) const;

private:
    Vec3i lo_;
    int nx_ = 0, ny_ = 0, nz_ = 0;
    std::vector<int> occ_;
    std::vector<std::uint8_t> usable_;
    std::array<int, 6> face_{};
    std::array<MoveShape, 24> shapes_{};
};

template <class OnMove> void Grid::movesInto(int from, int m, OnMove&& onMove) const
{
    for (int k = 0; k < 4; ++k) {
        const MoveShape& s = shapes_[m * 4 + k];
        if (occ_[from + s.di] < 0) continue;
        // A traversal: P + j held by a cube that stays.
        const int pj = from + s.di + s.dj;
        if (occ_[pj] >= 0 && occ_[from - s.di] < 0 && occ_[from - s.di + s.dj] < 0) {
            const int dest = from + s.trav_dest;
            if (usable_[dest]) onMove(dest, true);
        }
        // A pivot: P + j empty, or held by the cube that would come from there (it is not there
        // while it moves).
        bool ok = usable_[pj] != 0;
        for (int off : s.pivot_empty)
            if (occ_[from + off] >= 0) {
                ok = false;
                break;
            }
        if (ok) onMove(pj, false);
    }
}

// Articulation points of the cubes' face-adjacency graph (slot -> 1 when removing it splits).
std::vector<char> articulationPoints(const Grid& g, const std::vector<int>& cellOfSlot);

// Flat cell -> 1 for the empty cells joined through empty cells to the border of the usable region
// (where cubes roam).
std::vector<char> outsideCells(const Grid& g);

// Flat cell -> 1 for the empty cells whose filling would cut an empty target cell (want >= 0) off
// from the space outside (the empty cells on the border of the usable region): the articulation
// points of the empty space, seen from outside, with a target cell behind them.
std::vector<char> sealingCells(const Grid& g, const std::vector<int>& want);
// Whether the cubes of a grid stay face-connected without the one at `cell` (no articulation point),
// where the block round it does not show a way round it (core's SplitSearch over the grid's cells):
// 1 yes, 0 no, -1 undecided after `most` cells.
class SplitSearch {
public:
    explicit SplitSearch(int cells) : search_(cells) {}
    int joinedWithout(const Grid& g, int cell, int most)
    {
        const auto& face = g.faceOffsets();
        return search_.joinedWithout(
            cell,
            [&](int u, int k) {
                const int v = u + face[static_cast<std::size_t>(k)];
                return g.occupied(v) ? v : -1;
            },
            most);
    }

private:
    core::SplitSearch search_;
};

// articulationPoints() and sealingCells() asked about a few cubes or cells of one state: each
// answered from the block of 3 x 3 x 3 cells round it where that shows a way round it (the
// cubes', or the empty cells', face neighbours joined within it: no cut there), else from the
// whole computation, made once for the state (at 10,000 cubes 0.5 and 2 ms a call; the relay of
// migrate() and the repairs' moves, a cube at a time, asked for both for every state they tried).
// The grid must not change while the object is used, except for the cell of the cube whose trip
// is being searched (TripSearch takes it out while it searches): `home`, counted occupied.
class LocalCuts {
public:
    LocalCuts(Grid& g, const std::vector<int>& cellOfSlot, const std::vector<int>& want)
        : g_(g), cellOf_(cellOfSlot), want_(want)
    {}
    bool articulation(int slot); // articulationPoints(g, cellOfSlot)[slot]
    bool seals(int cell);        // sealingCells(g, want)[cell]
    int home = -1;               // a cell counted occupied (by the cube at cellOfSlot) while it is empty

private:
    bool open(int c) const { return c != home && g_.usable(c) && !g_.occupied(c); }
    Grid& g_;
    const std::vector<int>& cellOf_;
    const std::vector<int>& want_;
    std::vector<char> art_, seal_;
    bool artKnown_ = false, sealKnown_ = false;
};

} // namespace evmc::core::planner_detail
