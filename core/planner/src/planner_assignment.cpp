// The Hungarian method with potentials, one row at a time (planner_assignment.h). Kept across
// changes: every reduced cost stays non-negative, every matched pair's zero and every free
// column's potential 0 (freeColumn()), so only the rows left unmatched need an augmenting path
// again.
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
    // Every column potential is at most 0 and every cost at least 0: a row at 0 keeps every
    // reduced cost non-negative.
    rowCell_[r + 1] = {cell, true};
    colOf_[r + 1] = 0;
    u_[r + 1] = 0;
}

void Assignment::removeRow(int r)
{
    const int i = r + 1;
    rowCell_[i].has = false;
    const int j = colOf_[i];
    colOf_[i] = 0;
    if (j > 0) {
        rowOfCol_[j] = 0;
        freeColumn(j);
    }
}

void Assignment::addColumn(int c, const Vec3i& cell)
{
    const int j = c + 1;
    colCell_[j] = {cell, true};
    rowOfCol_[j] = 0;
    freeColumn(j);
}

void Assignment::freeColumn(int j)
{
    // With more columns than rows, the potentials prove the matching cheapest only if every free
    // column's is 0 and no column's is above (the dual of "every row matched, a column at most
    // once"). A column that becomes free goes to 0; a row whose reduced cost with it would then
    // fall below 0 drops its match (its column is freed the same way) and takes the highest
    // potential it can have, so only it needs an augmenting path again.
    std::vector<int> work{j};
    while (!work.empty()) {
        const int col = work.back();
        work.pop_back();
        v_[col] = 0;
        for (std::size_t i = 1; i < rowCell_.size(); ++i) {
            if (!rowCell_[i].has || cost(static_cast<int>(i) - 1, col - 1) >= u_[i]) continue;
            const int own = colOf_[i];
            colOf_[i] = 0;
            if (own > 0) {
                rowOfCol_[own] = 0;
                work.push_back(own);
            }
            long long least = LLONG_MAX;
            for (std::size_t k = 1; k < colCell_.size(); ++k)
                if (colCell_[k].has)
                    least = std::min(least, cost(static_cast<int>(i) - 1, static_cast<int>(k) - 1) - v_[k]);
            u_[i] = least == LLONG_MAX ? 0 : least;
        }
    }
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
