// The planner's internal occupancy helpers (core/src/planner_grid.h): which empty cells would seal
// target cells off from the outside.
#include "planner_grid.h"

#include <gtest/gtest.h>

#include <memory>
#include <set>

namespace evmc::core::planner_detail {
namespace {

std::set<Vec3i> sealing(const Grid& g, const std::vector<int>& want)
{
    std::set<Vec3i> out;
    const std::vector<char> s = sealingCells(g, want);
    for (int c = 0; c < g.size(); ++c)
        if (s[c]) out.insert(g.cell(c));
    return out;
}

// A 3x3x3 block of cubes with its centre and the cell above the centre empty: a chimney. `slot`
// counts the cubes placed.
struct Chimney {
    explicit Chimney(bool centreIsTarget)
    {
        for (int x = 0; x < 3; ++x)
            for (int y = 0; y < 3; ++y)
                for (int z = 0; z < 3; ++z) cells.push_back({x, y, z});
        grid = std::make_unique<Grid>(cells, 3);
        want.assign(grid->size(), -1);
        for (const Vec3i& c : cells) {
            if (centreIsTarget) want[grid->index(c)] = 0;
            if (c == Vec3i{1, 1, 1} || c == Vec3i{1, 1, 2}) continue;
            grid->set(grid->index(c), slot++);
        }
    }
    std::vector<Vec3i> cells;
    std::unique_ptr<Grid> grid;
    std::vector<int> want;
    int slot = 0;
};

TEST(SealingCells, TheOnlyWayIntoAHollowCubeSealsIt)
{
    // Filling the chimney's cell, or the cell on top of it outside the block, cuts the centre off.
    Chimney ch(true);
    Grid& g = *ch.grid;
    EXPECT_EQ(sealing(g, ch.want), (std::set<Vec3i>{{1, 1, 2}, {1, 1, 3}}));

    // Open a side of the chimney's top: the cell above no longer seals, the chimney still does.
    g.clear(g.index({0, 1, 2}));
    EXPECT_EQ(sealing(g, ch.want), (std::set<Vec3i>{{1, 1, 2}}));

    // A closed cavity is already cut off: nothing more to seal.
    g.set(g.index({0, 1, 2}), ch.slot++);
    g.set(g.index({1, 1, 2}), ch.slot++);
    EXPECT_TRUE(sealing(g, ch.want).empty());
}

TEST(SealingCells, CellsWithoutTargetBehindThemDoNotSeal)
{
    // The same chimney, but no target cell in it: nothing to protect.
    Chimney ch(false);
    EXPECT_TRUE(sealing(*ch.grid, ch.want).empty());
}

} // namespace
} // namespace evmc::core::planner_detail
