// The Hungarian method with potentials, one row at a time (planner_assignment.h). Kept across
// changes: taking a row or a column out leaves every reduced cost non-negative and every matched
// pair's zero, so only the rows left unmatched need an augmenting path again.
#include "planner_assignment.h"

#include <algorithm>
#include <climits>

namespace evmc::core::planner_detail {

Assignment::Assignment(int rows, int cols, Metric metric, int scale)
    : metric_(metric), scale_(scale), rowCell_(static_cast<std::size_t>(rows) + 1),
      colCell_(static_cast<std::size_t>(cols) + 1), u_(static_cast<std::size_t>(rows) + 1, 0),
      v_(static_cast<std::size_t>(cols) + 1, 0), minv_(static_cast<std::size_t>(cols) + 1),
      rowOfCol_(static_cast<std::size_t>(cols) + 1, 0), colOf_(static_cast<std::size_t>(rows) + 1, 0),
      way_(static_cast<std::size_t>(cols) + 1, 0), used_(static_cast<std::size_t>(cols) + 1, 0)
{}

void Assignment::addRow(int r, const Vec3i& cell)
{
    rowCell_[r + 1] = {cell, true};
    colOf_[r + 1] = 0;
}

void Assignment::removeRow(int r)
{
    const int i = r + 1;
    if (colOf_[i] > 0) rowOfCol_[colOf_[i]] = 0;
    colOf_[i] = 0;
    rowCell_[i].has = false;
}

void Assignment::addColumn(int c, const Vec3i& cell)
{
    const int j = c + 1;
    colCell_[j] = {cell, true};
    rowOfCol_[j] = 0;
    long long best = LLONG_MAX;
    for (std::size_t i = 1; i < rowCell_.size(); ++i)
        if (rowCell_[i].has && colOf_[i] > 0) best = std::min(best, cost(static_cast<int>(i) - 1, c) - u_[i]);
    v_[j] = best == LLONG_MAX ? 0 : best;
}

void Assignment::removeColumn(int c)
{
    const int j = c + 1;
    if (rowOfCol_[j] > 0) colOf_[rowOfCol_[j]] = 0;
    rowOfCol_[j] = 0;
    colCell_[j].has = false;
}

bool Assignment::augment()
{
    for (std::size_t i = 1; i < rowCell_.size(); ++i)
        if (rowCell_[i].has && colOf_[i] == 0 && !augmentRow(static_cast<int>(i))) return false;
    return true;
}

bool Assignment::augmentRow(int i)
{
    const int m = static_cast<int>(colCell_.size()) - 1;
    rowOfCol_[0] = i;
    int j0 = 0;
    std::fill(minv_.begin(), minv_.end(), LLONG_MAX);
    std::fill(used_.begin(), used_.end(), 0);
    do {
        used_[j0] = 1;
        const int i0 = rowOfCol_[j0];
        long long delta = LLONG_MAX;
        int j1 = 0;
        for (int j = 1; j <= m; ++j) {
            if (used_[j] || !colCell_[j].has) continue;
            const long long cur = cost(i0 - 1, j - 1) - u_[i0] - v_[j];
            if (cur < minv_[j]) {
                minv_[j] = cur;
                way_[j] = j0;
            }
            if (minv_[j] < delta) {
                delta = minv_[j];
                j1 = j;
            }
        }
        if (j1 == 0) {
            rowOfCol_[0] = 0;
            return false;
        }
        for (int j = 0; j <= m; ++j) {
            if (j > 0 && !colCell_[j].has) continue;
            if (used_[j]) {
                u_[rowOfCol_[j]] += delta;
                v_[j] -= delta;
            } else {
                minv_[j] -= delta;
            }
        }
        j0 = j1;
    } while (rowOfCol_[j0] != 0);
    do {
        const int j1 = way_[j0];
        rowOfCol_[j0] = rowOfCol_[j1];
        j0 = j1;
    } while (j0 != 0);
    for (int j = 1; j <= m; ++j)
        if (colCell_[j].has && rowOfCol_[j] > 0) colOf_[rowOfCol_[j]] = j;
    rowOfCol_[0] = 0;
    return true;
}

} // namespace evmc::core::planner_detail
