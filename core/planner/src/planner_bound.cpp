// The lower bound on a plan's maneuvers that the figures in docs/planner.md are measured against:
// every cube matched to a target cell (of its type) by a minimum-cost assignment, each pair
// costing the fewest maneuvers any path between them could take.
#include "evmc/planner/planner.h"

#include "evmc/core/cell_map.h"

#include "planner_assignment.h"
#include "planner_problem.h"

#include <algorithm>
#include <cstdlib>
#include <map>

namespace evmc::core {

namespace planner_detail {

std::vector<int> minimumAssignment(const std::vector<Vec3i>& from, const std::vector<Vec3i>& to,
                                   Assignment::Metric cost)
{
    const int n = static_cast<int>(from.size());
    Assignment a(n, n, cost, 1);
    for (int j = 0; j < n; ++j) a.addColumn(j, to[static_cast<std::size_t>(j)]);
    for (int i = 0; i < n; ++i) a.addRow(i, from[static_cast<std::size_t>(i)]);
    a.augment();
    std::vector<int> of(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i) of[static_cast<std::size_t>(i)] = a.columnOf(i);
    return of;
}

} // namespace planner_detail

long long maneuverLowerBound(const Lattice& start, const std::vector<TargetCell>& target, bool useTypes)
{
    if (start.size() != target.size()) return -1;
    // A cube already on a cell of its type keeps it: the cost is a metric, so some optimal
    // assignment does (swapping it in never costs more), and the rest is a smaller problem.
    CellMap onTarget;
    for (std::size_t k = 0; k < target.size(); ++k) onTarget.set(target[k].cell, static_cast<int>(k));
    std::vector<char> taken(target.size(), 0);
    std::map<int, std::pair<std::vector<Vec3i>, std::vector<Vec3i>>> byType; // type -> cubes, cells
    for (const Cube& c : start.cubes()) {
        const int k = onTarget.find(c.cell);
        if (k != CellMap::kNone && (!useTypes || target[static_cast<std::size_t>(k)].type == c.type)) {
            taken[static_cast<std::size_t>(k)] = 1;
            continue;
        }
        byType[useTypes ? c.type : 0].first.push_back(c.cell);
    }
    for (std::size_t k = 0; k < target.size(); ++k)
        if (!taken[k]) byType[useTypes ? target[k].type : 0].second.push_back(target[k].cell);
    long long total = 0;
    for (const auto& [type, sides] : byType) {
        if (sides.first.size() != sides.second.size()) return -1;
        if (sides.first.size() > kMaxBoundCubesPerType) return -1;
        const std::vector<int> of =
            planner_detail::minimumAssignment(sides.first, sides.second, planner_detail::fewestManeuvers);
        for (std::size_t k = 0; k < of.size(); ++k)
            total += planner_detail::fewestManeuvers(sides.first[k], sides.second[static_cast<std::size_t>(of[k])]);
    }
    return total;
}

long long endCellsLowerBound(const Lattice& start, const Lattice& end)
{
    if (start.size() != end.size()) return -1;
    long long total = 0;
    for (const Cube& c : start.cubes()) {
        const Cube* there = end.find(c.id);
        if (!there) return -1;
        total += planner_detail::fewestManeuvers(c.cell, there->cell);
    }
    return total;
}

} // namespace evmc::core
