// A minimum-cost assignment of rows (cubes) to columns (cells) that is kept as rows and columns
// come and go: the Hungarian method with potentials, which adds one row at a time by a shortest
// augmenting path (O(n^2) each). Private to the planner.
#pragma once

#include "evmc/core/vec3.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

namespace evmc::core::planner_detail {

// One maneuver changes a cell by at most one along any axis and at most two in L1 (a pivot goes
// to i + j, a traversal to j), so no path is shorter than this. It is a metric.
inline int fewestManeuvers(const Vec3i& a, const Vec3i& b)
{
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y), dz = std::abs(a.z - b.z);
    return std::max({dx, dy, dz, (dx + dy + dz + 1) / 2});
}

// Closer to what the constructive method's trips take (a cube crawling over a surface moves about
// one cell of L1 per maneuver), though not a bound.
inline int cellsL1(const Vec3i& a, const Vec3i& b)
{
    return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z);
}

class Assignment {
public:
    using Metric = int (*)(const Vec3i&, const Vec3i&);
    // Rows and columns are numbered 0..rows-1 and 0..cols-1 and start out absent; the cost of a
    // pair is metric(row's cell, column's cell) * scale.
    Assignment(int rows, int cols, Metric metric, int scale);

    // A row at `cell`, unmatched until augment().
    void addRow(int r, const Vec3i& cell);
    // Its column becomes free.
    void removeRow(int r);
    // A free column (potential 0; rows that its cost undercuts lose their match, freeColumn()).
    void addColumn(int c, const Vec3i& cell);
    // Its row becomes unmatched.
    void removeColumn(int c);
    // Matches every present unmatched row by a shortest augmenting path in reduced costs; false
    // when one finds no free column (more rows than columns).
    bool augment();

    bool hasRow(int r) const { return rowCell_[r + 1].has; }
    bool hasColumn(int c) const { return colCell_[c + 1].has; }
    const Vec3i& rowCell(int r) const { return rowCell_[r + 1].cell; }
    int columnOf(int r) const { return colOf_[r + 1] - 1; } // -1 when unmatched
    // The potentials: cost(r, c) >= rowPotential(r) + columnPotential(c) for every present pair,
    // with equality for the matched ones.
    long long rowPotential(int r) const { return u_[r + 1]; }
    long long columnPotential(int c) const { return v_[c + 1]; }
    long long cost(int r, int c) const
    {
        return static_cast<long long>(metric_(rowCell_[r + 1].cell, colCell_[c + 1].cell)) * scale_;
    }

private:
    struct Place {
        Vec3i cell;
        bool has = false;
    };
    bool augmentRow(int i);
    void freeColumn(int j); // 1-based

    Metric metric_;
    int scale_;
    // 1-based, as the method is usually written: column 0 stands for the row being added.
    std::vector<Place> rowCell_, colCell_;
    std::vector<long long> u_, v_, minv_;
    std::vector<int> rowOfCol_, colOf_, way_;
    std::vector<char> used_;
};

} // namespace evmc::core::planner_detail
