// The planner's internal occupancy helpers (core/src/planner_grid.h): which empty cells would seal
// target cells off from the outside.
#include "planner_assignment.h"
#include "planner_grid.h"
#include "planner_monotone_queue.h"
#include "planner_problem.h"
#include "planner_reroute.h"
#include "planner_step_check.h"
#include "planner_trips.h"

#include "../planner/plan_check.h"
#include "reference_searches.h"

#include "evmc/core/maneuver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <memory>
#include <optional>
#include <queue>
#include <random>
#include <set>
#include <tuple>
#include <ctime>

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

// sealingCells() by its definition: the empty cells joined to the outside whose filling leaves an
// empty target cell joined to the outside before cut off from it.
std::set<Vec3i> sealingByDefinition(const Grid& g, const std::vector<int>& want)
{
    auto reached = [&](int filled) {
        std::vector<char> seen(g.size(), 0);
        std::vector<int> queue;
        auto open = [&](int c) { return c != filled && g.usable(c) && !g.occupied(c); };
        for (int c = 0; c < g.size(); ++c)
            if (open(c))
                for (int f : g.faceOffsets())
                    if (!g.usable(c + f) && !seen[c]) {
                        seen[c] = 1;
                        queue.push_back(c);
                    }
        for (std::size_t k = 0; k < queue.size(); ++k)
            for (int f : g.faceOffsets())
                if (open(queue[k] + f) && !seen[queue[k] + f]) {
                    seen[queue[k] + f] = 1;
                    queue.push_back(queue[k] + f);
                }
        return seen;
    };
    const std::vector<char> before = reached(-1);
    std::set<Vec3i> out;
    for (int p = 0; p < g.size(); ++p) {
        if (!before[p]) continue;
        const std::vector<char> after = reached(p);
        for (int t = 0; t < g.size(); ++t)
            if (t != p && want[t] >= 0 && before[t] && !after[t]) {
                out.insert(g.cell(p));
                break;
            }
    }
    return out;
}

// 260 random cells of [lo, hi]^3 (those on the grid): a third target cells, the rest cubes (slot
// by slot in `cellOf`).
void randomCluster(Grid& g, std::vector<int>& want, std::vector<int>& cellOf, int lo, int hi, std::mt19937& rng)
{
    for (int k = 0; k < 260; ++k) {
        const Vec3i c{lo + static_cast<int>(rng() % (hi - lo + 1)), lo + static_cast<int>(rng() % (hi - lo + 1)),
                      lo + static_cast<int>(rng() % (hi - lo + 1))};
        if (!g.contains(c)) continue;
        const int i = g.index(c);
        if (rng() % 3 == 0)
            want[i] = 0;
        else if (!g.occupied(i)) {
            g.set(i, static_cast<int>(cellOf.size()));
            cellOf.push_back(i);
        }
    }
}

TEST(SealingCells, AreTheCellsTheDefinitionGivesWhereverTheCubesStand)
{
    // Random clusters with random target cells in and round them, the cubes also out to the edge
    // of the usable region, all round or on one or two sides (where the box round them meets it).
    std::mt19937 rng(7);
    int sealed = 0;
    for (int trial = 0; trial < 24; ++trial) {
        std::vector<Vec3i> box{{0, 0, 0}, {5, 5, 5}};
        Grid g(box, 3);
        std::vector<int> want(g.size(), -1), cellOf;
        const bool toTheEdge = trial % 4 == 3;
        randomCluster(g, want, cellOf, toTheEdge ? -3 : 0, toTheEdge ? 8 : 5, rng);
        int slot = static_cast<int>(cellOf.size());
        // Or only a few out there, on one or two sides: the box round them reaches the edge there.
        for (int k = 0; trial % 4 == 2 && k < 8; ++k) {
            Vec3i c{static_cast<int>(rng() % 6), static_cast<int>(rng() % 6), static_cast<int>(rng() % 6)};
            const int axis = static_cast<int>(rng() % 2);
            c[axis] = trial % 8 == 2 ? -3 + static_cast<int>(rng() % 3) : 6 + static_cast<int>(rng() % 3);
            if (!g.occupied(g.index(c))) g.set(g.index(c), slot++);
        }
        const std::set<Vec3i> fast = sealing(g, want);
        EXPECT_EQ(fast, sealingByDefinition(g, want)) << "trial " << trial;
        sealed += static_cast<int>(fast.size());
    }
    EXPECT_GT(sealed, 0);
}

TEST(LocalCuts, AnswerAsTheWholeComputationsDo)
{
    // Random clusters: every cube and every cell asked, also with a cube taken out on its search
    // (counted in its cell, as the whole computation made before the search sees it).
    std::mt19937 rng(11);
    int arts = 0, seals = 0;
    for (int trial = 0; trial < 30; ++trial) {
        std::vector<Vec3i> box{{0, 0, 0}, {5, 5, 5}};
        Grid g(box, 3);
        std::vector<int> want(g.size(), -1), cellOf;
        randomCluster(g, want, cellOf, trial % 3 == 2 ? -3 : 0, trial % 3 == 2 ? 8 : 5, rng);
        const std::vector<char> art = articulationPoints(g, cellOf), seal = sealingCells(g, want);
        LocalCuts cuts(g, cellOf, want);
        for (std::size_t s = 0; s < cellOf.size(); ++s) {
            EXPECT_EQ(cuts.articulation(static_cast<int>(s)), art[s] != 0) << "trial " << trial;
            arts += art[s];
        }
        for (int c = 0; c < g.size(); ++c) {
            EXPECT_EQ(cuts.seals(c), seal[c] != 0) << "trial " << trial;
            seals += seal[c];
        }
        if (cellOf.empty()) continue;
        const int home = cellOf[rng() % cellOf.size()];
        LocalCuts out(g, cellOf, want);
        out.home = home;
        const int slot = g.at(home);
        g.clear(home);
        for (int c = 0; c < g.size(); ++c) EXPECT_EQ(out.seals(c), seal[c] != 0) << "trial " << trial << " out";
        EXPECT_EQ(g.at(home), -1);
        g.set(home, slot);
    }
    EXPECT_GT(arts, 0);
    EXPECT_GT(seals, 0);
}

// A cell on the usable region's border can be a target's only way out: its face neighbours in
// the block round it do not join it to the outside (the review's case; the random trials above
// seldom put a sealing cell on the border).
TEST(LocalCuts, ACellOnTheUsableBorderThatIsATargetsOnlyWayOutSeals)
{
    std::vector<Vec3i> box{{0, 0, 0}, {2, 2, 2}};
    Grid g(box, 0);
    std::vector<int> want(g.size(), -1), cellOf;
    want[g.index({1, 1, 1})] = 0;
    // The target's other five sides, and the four sides of (0, 1, 1) in its own x layer.
    for (const Vec3i& c : std::vector<Vec3i>{
             {2, 1, 1}, {1, 0, 1}, {1, 2, 1}, {1, 1, 0}, {1, 1, 2}, {0, 0, 1}, {0, 2, 1}, {0, 1, 0}, {0, 1, 2}}) {
        g.set(g.index(c), static_cast<int>(cellOf.size()));
        cellOf.push_back(g.index(c));
    }
    const int way = g.index({0, 1, 1});
    ASSERT_FALSE(g.contains({-1, 1, 1}) && g.usable(g.index({-1, 1, 1})));
    EXPECT_TRUE(sealingCells(g, want)[way]);
    LocalCuts cuts(g, cellOf, want);
    EXPECT_TRUE(cuts.seals(way));
}

// SplitSearch (the peel's and digPocket's question whether a cube's leaving splits the others)
// answers as the articulation points do wherever it answers, at any limit on the cells it walks.
TEST(SplitSearch, AnswersAsTheArticulationPointsDo)
{
    std::mt19937 rng(23);
    int answered = 0, cuts = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int side = 2 + trial % 5;
        std::vector<Vec3i> box{{0, 0, 0}, {side - 1, side - 1, side - 1}};
        Grid g(box, trial % 3);
        std::vector<int> cellOf;
        const int lo = -(trial % 3), hi = side - 1 + trial % 3;
        const auto density = 20 + rng() % 70; // per cent of the cells
        for (int z = lo; z <= hi; ++z)
            for (int y = lo; y <= hi; ++y)
                for (int x = lo; x <= hi; ++x)
                    if (rng() % 100 < density) {
                        const int i = g.index({x, y, z});
                        g.set(i, static_cast<int>(cellOf.size()));
                        cellOf.push_back(i);
                    }
        const std::vector<char> art = articulationPoints(g, cellOf);
        SplitSearch split(g.size());
        for (std::size_t s = 0; s < cellOf.size(); ++s)
            for (int most : {1, 3, 10, 1 << 30}) {
                const int joined = split.joinedWithout(g, cellOf[s], most);
                if (joined < 0) continue;
                ++answered;
                cuts += joined == 0;
                EXPECT_EQ(joined == 1, art[s] == 0) << "trial " << trial << " cube " << s << " most " << most;
            }
    }
    // Both answers, many times each.
    EXPECT_GT(answered, 1000);
    EXPECT_GT(cuts, 50);
}

TEST(OutsideCells, ACavityIsNotOutsideUntilItsChimneyOpens)
{
    // The chimney's centre and chimney cell join the outside; with the chimney filled the centre
    // is a cavity (what the constructive method digs open), and with it open again it is not.
    Chimney ch(true);
    Grid& g = *ch.grid;
    const int centre = g.index({1, 1, 1});
    EXPECT_TRUE(outsideCells(g)[centre]);
    EXPECT_TRUE(outsideCells(g)[g.index({1, 1, 2})]);
    EXPECT_FALSE(outsideCells(g)[g.index({0, 0, 0})]); // a cube's cell
    g.set(g.index({1, 1, 2}), ch.slot++);
    EXPECT_FALSE(outsideCells(g)[centre]);
    EXPECT_TRUE(outsideCells(g)[g.index({1, 1, 3})]);
    g.clear(g.index({1, 1, 2}));
    EXPECT_TRUE(outsideCells(g)[centre]);
}

// A planner problem over `l`'s cubes with no target (shortening needs none).
Problem problemOf(const Lattice& l)
{
    std::vector<Vec3i> cells;
    for (const Cube& c : l.cubes()) cells.push_back(c.cell);
    Problem p{Grid(cells, 3)};
    p.want.assign(p.grid.size(), -1);
    for (std::size_t s = 0; s < l.size(); ++s) {
        const int cell = p.grid.index(l.cubes()[s].cell);
        p.grid.set(cell, static_cast<int>(s));
        p.cell_of.push_back(cell);
        p.type_of.push_back(0);
        p.id_of.push_back(l.cubes()[s].id);
    }
    return p;
}

std::vector<ManeuverRequest> requestsOf(const Problem& p, const std::vector<Step>& steps)
{
    std::vector<ManeuverRequest> out;
    for (const Step& s : steps)
        out.push_back({p.id_of[s.slot], axisFromIndex(s.move / 2), s.move % 2 ? Direction::CW : Direction::CCW, 0});
    return out;
}

std::optional<Lattice> replayed(Lattice l, const std::vector<ManeuverRequest>& steps)
{
    for (const ManeuverRequest& q : steps) {
        const Resolution r = resolve(l, q);
        if (!r.ok()) return std::nullopt;
        apply(l, *r.maneuver);
    }
    return l;
}

TEST(ShortenPlan, MergesACubesTripsAcrossOtherMovesAndKeepsTheEnd)
{
    // Random legal plans by core's rules with a detour put in: cube X leaves, other cubes move,
    // X comes back. Shortening must drop the detour (the moves in between stay legal with X at
    // home) or at least not lengthen the plan, and the result must replay by core's rules to the
    // same configuration.
    std::mt19937 rng(31);
    int shortened = 0, cases = 0;
    for (int trial = 0; trial < 40 && cases < 12; ++trial) {
        const Lattice start = test::randomShape(14, rng);
        Problem p = problemOf(start);
        // X's trip out and its way back (the reverse move sweeps the same cells).
        const int x = static_cast<int>(rng() % start.size());
        std::vector<Step> steps;
        {
            const std::vector<char> art = articulationPoints(p.grid, p.cell_of);
            if (art[x]) continue;
            int m = -1, to = -1;
            bool trav = false;
            for (int k = 0; k < 6 && to < 0; ++k) {
                m = static_cast<int>((rng() + k) % 6);
                to = p.grid.legal(p.cell_of[x], m, &trav);
            }
            if (to < 0) continue;
            steps.push_back({x, p.cell_of[x], to, static_cast<std::uint8_t>(m), trav});
        }
        Problem q = p;
        q.move(steps.back());
        // A few moves of other cubes, each legal and keeping the rest connected.
        for (int k = 0; k < 6; ++k) {
            const std::vector<char> art = articulationPoints(q.grid, q.cell_of);
            const int y = static_cast<int>(rng() % start.size());
            if (y == x || art[y]) continue;
            const int m = static_cast<int>(rng() % 6);
            bool trav = false;
            const int to = q.grid.legal(q.cell_of[y], m, &trav);
            if (to < 0) continue;
            steps.push_back({y, q.cell_of[y], to, static_cast<std::uint8_t>(m), trav});
            q.move(steps.back());
        }
        {
            const Step& out = steps.front();
            const std::vector<char> art = articulationPoints(q.grid, q.cell_of);
            bool trav = false;
            if (art[x] || q.grid.legal(out.to, out.move ^ 1, &trav) != out.from) continue;
            steps.push_back({x, out.to, out.from, static_cast<std::uint8_t>(out.move ^ 1), trav});
        }
        const std::optional<Lattice> before = replayed(start, requestsOf(p, steps));
        if (!before) continue; // the random moves split the cubes somewhere: not a legal plan
        ++cases;
        PlanOptions o;
        Watch watch(o, static_cast<int>(start.size()));
        std::vector<Step> shorter = steps;
        const int dropped = shortenPlan(p, shorter, 10.0, watch);
        EXPECT_EQ(dropped, static_cast<int>(steps.size() - shorter.size()));
        EXPECT_LE(shorter.size(), steps.size());
        const std::optional<Lattice> after = replayed(start, requestsOf(p, shorter));
        ASSERT_TRUE(after.has_value()) << "trial " << trial;
        // The same cells for every cube (other moves may leave other orientations).
        for (const Cube& c : before->cubes()) {
            ASSERT_NE(after->find(c.id), nullptr);
            EXPECT_EQ(after->find(c.id)->cell, c.cell) << "trial " << trial << " cube " << c.id;
        }
        shortened += shorter.size() + 2 <= steps.size();
    }
    EXPECT_GE(cases, 6);
    EXPECT_GE(shortened, cases / 2) << "the detour went in " << shortened << " of " << cases;
}

// Cube k of a random shape of n cubes gets type k % 2.
Lattice typedShape(int n, std::mt19937& rng)
{
    Lattice out;
    int k = 0;
    const Lattice plain = test::randomShape(n, rng);
    for (const Cube& c : plain.cubes()) out.add({c.id, c.cell, {}, k++ % 2});
    return out;
}

// The planner's problem from `start` to the cells of `shape`, typed as the cubes are.
Problem problemFor(const Lattice& start, const Lattice& shape)
{
    std::vector<Vec3i> cells;
    for (const Cube& c : start.cubes()) cells.push_back(c.cell);
    for (const Cube& c : shape.cubes()) cells.push_back(c.cell);
    Problem p{Grid(cells, 3)};
    p.want.assign(p.grid.size(), -1);
    std::vector<int> targetCells;
    for (const Cube& c : shape.cubes()) {
        p.want[p.grid.index(c.cell)] = c.type;
        targetCells.push_back(p.grid.index(c.cell));
    }
    for (std::size_t s = 0; s < start.size(); ++s) {
        const Cube& c = start.cubes()[s];
        p.grid.set(p.grid.index(c.cell), static_cast<int>(s));
        p.cell_of.push_back(p.grid.index(c.cell));
        p.type_of.push_back(c.type);
        p.id_of.push_back(c.id);
    }
    p.computeDepth(targetCells);
    return p;
}

// The end game's bounded search (searchOneMore()) moves only the cubes off the target and those
// near the unfilled cells, and its nodes keep only their cells: at 10,000 cubes a node of every
// cube's cell took 40 kB, its 5,000 nodes 200 MB, the planner's peak memory.
TEST(Search, OneMoreKeepsOnlyTheCellsOfTheCubesThatMayMove)
{
    Lattice start, shape;
    int id = 1;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) {
            start.add({id, {x, y, 0}, {}, 0});
            shape.add({id++, {x, y, 0}, {}, 0});
        }
    start.add({id, {0, 15, 1}, {}, 0});
    shape.add({id, {3, 15, 1}, {}, 0});
    Problem p = problemFor(start, shape);
    PlanOptions o;
    Watch watch(o, static_cast<int>(p.cell_of.size()));
    std::vector<Step> out;
    searchNodeCells = 0;
    ASSERT_TRUE(searchOneMore(p, out, 8, 5'000, watch));
    EXPECT_EQ(p.countMatched(), static_cast<int>(p.cell_of.size()));
    // The cube on top and the slab's cubes within two cells of its target cell (5 x 5 of them).
    EXPECT_GT(searchNodeCells.load(), 1u);
    EXPECT_LE(searchNodeCells.load(), 26u);
}

// The peel order by its definition, recomputed from scratch at every step: of the cells that are
// no articulation point of what is left, the first that can move, is not in place (keep_placed),
// lies farthest from the cubes' centre (plus the random ties), lowest cell first.
std::vector<int> peelByDefinition(const Problem& p, bool keepPlaced, std::mt19937* rng)
{
    Grid g = p.grid;
    std::vector<int> cells;
    for (int c = 0; c < g.size(); ++c) {
        if (p.want[c] >= 0) cells.push_back(c);
        g.clear(c);
    }
    Vec3i sum{};
    for (int c : p.cell_of) sum += p.grid.cell(c);
    const int m = static_cast<int>(p.cell_of.size());
    std::map<int, long> far;
    std::map<int, bool> kept;
    for (int c : cells) {
        const Vec3i d = p.grid.cell(c) * m - sum;
        far[c] = static_cast<long>(d.x) * d.x + static_cast<long>(d.y) * d.y + static_cast<long>(d.z) * d.z;
        if (rng) far[c] += static_cast<long>((*rng)() % static_cast<unsigned>(m * m + 1));
        kept[c] = keepPlaced && p.grid.occupied(c) && p.matched(p.grid.at(c));
    }
    std::vector<int> rank = p.depth;
    std::vector<int> rest = cells;
    for (int peeled = 0; !rest.empty(); ++peeled) {
        for (std::size_t k = 0; k < rest.size(); ++k) g.set(rest[k], static_cast<int>(k));
        const std::vector<char> art = articulationPoints(g, rest);
        std::optional<std::tuple<int, int, long, int>> best;
        std::size_t pick = 0;
        for (std::size_t k = 0; k < rest.size(); ++k) {
            if (art[k]) continue;
            bool moves = false;
            for (int mv = 0; mv < 6; ++mv) moves |= g.legal(rest[k], mv) >= 0;
            const std::tuple<int, int, long, int> key{!moves, kept[rest[k]], -far[rest[k]], rest[k]};
            if (!best || key < *best) {
                best = key;
                pick = k;
            }
        }
        rank[rest[pick]] = peeled;
        g.clear(rest[pick]);
        rest.erase(rest.begin() + static_cast<long>(pick));
    }
    return rank;
}

TEST(PeelRanks, TakeTheCellTheDefinitionTakesAtEveryStep)
{
    // The fast peel updates its order only round the cell taken and looks for articulation points
    // only when the block round a candidate does not show the rest joins; it must take the very
    // cells the definition takes, in every variant (cubes in place kept last, random ties).
    std::mt19937 rng(4242);
    for (int trial = 0; trial < 40; ++trial) {
        const int n = 20 + 15 * (trial % 20);
        const Lattice start = typedShape(n, rng);
        // Half the targets are solid boxes, where few cells can move and the order changes most.
        Lattice shape = typedShape(n, rng);
        if (trial >= 20) {
            shape = Lattice{};
            const int side = 2 + trial % 4;
            for (int z = 0; z < side; ++z)
                for (int y = 0; y < side; ++y)
                    for (int x = 0; x < side + trial % 3; ++x)
                        shape.add({static_cast<int>(shape.size()) + 1, {x, y, z}, {}, (x + y + z) % 2});
        }
        const Problem p = problemFor(start, shape);
        const bool keepPlaced = trial % 2 == 0;
        const bool random = trial % 3 == 0;
        std::mt19937 a(static_cast<unsigned>(trial)), b(static_cast<unsigned>(trial));
        const std::vector<int> fast = peelRanks(p, keepPlaced, random ? &a : nullptr);
        const std::vector<int> slow = peelByDefinition(p, keepPlaced, random ? &b : nullptr);
        ASSERT_EQ(fast, slow) << "trial " << trial << " (" << n << " cubes)";
    }
}

// A bar 12 long along y (2 x 2 across) as the target, its cubes as the same bar beside it in x.
std::pair<Lattice, Lattice> barBeside()
{
    Lattice start, shape;
    for (int y = 0; y < 12; ++y)
        for (int z = 0; z < 2; ++z)
            for (int x = 0; x < 2; ++x) {
                shape.add({static_cast<int>(shape.size()) + 1, {x, y, z}, {}, 0});
                start.add({static_cast<int>(start.size()) + 1, {x + 2, y, z}, {}, 0});
            }
    return {start, shape};
}

TEST(PeelRanks, FromTheLowEndTheBuildStartsAtThatEnd)
{
    // A bar 12 long along y, the cubes as a bar beside it (their centre beside the bar's middle).
    // The build order (the highest ranks first) starts in the middle from the cubes' centre, and
    // at the bar's low end along its longest axis from PeelFrom::LowEnd.
    const auto [start, shape] = barBeside();
    const Problem p = problemFor(start, shape);
    // The mean y of the first eight cells the build order takes.
    auto firstBuilt = [&](PeelFrom from) {
        const std::vector<int> rank = peelRanks(p, false, nullptr, from);
        std::vector<int> cells;
        for (int c = 0; c < p.grid.size(); ++c)
            if (p.want[c] >= 0) cells.push_back(c);
        std::sort(cells.begin(), cells.end(), [&](int a, int b) { return rank[a] > rank[b]; });
        double y = 0;
        for (int k = 0; k < 8; ++k) y += p.grid.cell(cells[static_cast<std::size_t>(k)]).y;
        return y / 8;
    };
    EXPECT_GT(firstBuilt(PeelFrom::CubesCentre), 3.0);
    EXPECT_LT(firstBuilt(PeelFrom::CubesCentre), 8.0);
    EXPECT_LT(firstBuilt(PeelFrom::LowEnd), 1.5);
}

// One constructive attempt from `start` to the cells of `shape`: the cubes on the target after
// its steps, replayed from the start by the grid's move rules one cube at a time (-1 when one of
// them is illegal there, -2 when the attempt was cancelled).
int placedByOneAttempt(const Lattice& start, const Lattice& shape, const ConstructiveSettings& settings)
{
    Problem p = problemFor(start, shape);
    PlanOptions o;
    Watch watch(o, static_cast<int>(start.size()));
    std::vector<Step> steps;
    bool capped = false;
    if (!constructive(p, settings, watch, steps, capped)) return -2;
    Problem q = problemFor(start, shape);
    for (const Step& st : steps) {
        if (q.grid.legal(st.from, st.move) != st.to) return -1;
        q.move(st);
    }
    return q.countMatched();
}

TEST(Constructive, FromTheLowEndTheFirstCubesGoToThatEnd)
{
    // The bar of PeelRanks.FromTheLowEndTheBuildStartsAtThatEnd built by one attempt in order 7:
    // the first eight cubes placed go to the bar's middle from the cubes' centre, to its low end
    // with PeelFrom::LowEnd (Constructive::peelOrder passes it on).
    const auto [start, shape] = barBeside();
    auto firstPlaced = [&](PeelFrom from) {
        Problem p = problemFor(start, shape);
        ConstructiveSettings s;
        s.order = 7;
        s.depth_weight = 1;
        s.peel_from = from;
        PlanOptions o;
        Watch watch(o, static_cast<int>(start.size()));
        std::vector<Step> steps;
        bool capped = false;
        EXPECT_TRUE(constructive(p, s, watch, steps, capped));
        Problem q = problemFor(start, shape);
        double y = 0;
        int placed = 0;
        for (const Step& st : steps) {
            const bool was = q.matched(st.slot);
            q.move(st);
            if (!was && q.matched(st.slot) && placed < 8) {
                y += q.grid.cell(st.to).y;
                ++placed;
            }
        }
        EXPECT_EQ(placed, 8);
        return y / 8;
    };
    const double centre = firstPlaced(PeelFrom::CubesCentre), low = firstPlaced(PeelFrom::LowEnd);
    EXPECT_GT(centre, 3.0);
    EXPECT_LT(low, 1.5) << "from the cubes' centre: " << centre;
}

TEST(Constructive, ACubeWalledInByTheCubesInPlaceIsDugOut)
{
    // A solid block whose target leaves one inner cell out, and a start that has a cube there but
    // none on one corner: every other cube is in place, and the only one still to place cannot
    // move. Random 1,000-cube pairs ended like this (their last cubes off the target were start
    // cubes inside the part built round them). One attempt, in each build order, digs it out and
    // completes; before session 7 none did (the plan came from later attempts, if at all).
    for (int side : {3, 4, 5}) {
        Lattice start, shape;
        for (int z = 0; z < side; ++z)
            for (int y = 0; y < side; ++y)
                for (int x = 0; x < side; ++x) {
                    const Vec3i c{x, y, z};
                    if (c != Vec3i{1, 1, 1}) shape.add({static_cast<int>(shape.size()) + 1, c, {}, 0});
                    if (c != Vec3i{side - 1, side - 1, side - 1})
                        start.add({static_cast<int>(start.size()) + 1, c, {}, 0});
                }
        for (int order : {0, 7}) {
            ConstructiveSettings settings;
            settings.order = order;
            EXPECT_EQ(placedByOneAttempt(start, shape, settings), static_cast<int>(start.size()))
                << "side " << side << ", order " << order;
        }
    }
}

TEST(Constructive, ACubeWalledInDeepIsDugOutByAFunnel)
{
    // The centre of a solid 5 x 5 x 5 block (two cells deep) holds the only cube still to place;
    // its cell is off the target, which is the rest of the block and one cell beside it. A shaft
    // dug as wide at the bottom as at the top (the cubes within one cell of the way out) leaves a
    // flat face at every layer, from which no cube can leave, and the cube stayed walled in (the
    // block with an empty centre, planned backwards, stopped at 124 of 125 so). A funnel, wider
    // towards its mouth, has cubes with two open axes on every layer's rim: one attempt, in each
    // build order, digs it out and completes.
    for (int side : {5, 6}) {
        Lattice start, shape;
        const Vec3i centre{side / 2, side / 2, side / 2};
        for (int z = 0; z < side; ++z)
            for (int y = 0; y < side; ++y)
                for (int x = 0; x < side; ++x) {
                    const Vec3i c{x, y, z};
                    start.add({static_cast<int>(start.size()) + 1, c, {}, 0});
                    if (c != centre) shape.add({static_cast<int>(shape.size()) + 1, c, {}, 0});
                }
        shape.add({static_cast<int>(shape.size()) + 1, {side, side / 2, side / 2}, {}, 0});
        for (int order : {0, 7}) {
            ConstructiveSettings settings;
            settings.order = order;
            settings.deadline_cpu_s = 20; // well under a second; only a stuck attempt would get near this
            EXPECT_EQ(placedByOneAttempt(start, shape, settings), static_cast<int>(start.size()))
                << "side " << side << ", order " << order;
            // Without the deep digs (ConstructiveSettings::dig_deep, off where plan() may clear the
            // target first) the cube stays in: this shows what the setting holds, and would need
            // revising if the shallow dig ever freed such a cube.
            settings.dig_deep = false;
            settings.deadline_cpu_s = 3;
            EXPECT_LT(placedByOneAttempt(start, shape, settings), static_cast<int>(start.size()))
                << "side " << side << ", order " << order;
        }
    }
}

// The settings of plan()'s first attempt (the peel order, the cubes in place first), with a
// deadline of 20 s (an attempt at a few hundred cubes takes about a second; only a stuck attempt
// would get near it).
ConstructiveSettings firstAttemptSettings()
{
    ConstructiveSettings settings;
    settings.order = 7;
    settings.depth_weight = 1;
    settings.keep_placed = true;
    settings.deadline_cpu_s = 20;
    return settings;
}

TEST(Constructive, TheRebuildAfterALooseningFollowsAFreshPeel)
{
    // A random 300-cube pair whose first attempt (the peel order, the cubes in place first) gets
    // stuck and loosens: the rebuild used to follow the old order, refilling the cells taken out
    // before the pocket they were taken out for, and that attempt stopped at 297 of 300 (also
    // with the rebuild counting its own progress but the old order). Now it completes.
    std::mt19937 rng(16);
    const Lattice start = test::randomShape(300, rng);
    const Lattice shape = test::randomShape(300, rng);
    ConstructiveSettings settings = firstAttemptSettings();
    ConstructiveStats stats;
    settings.stats = &stats;
    EXPECT_EQ(placedByOneAttempt(start, shape, settings), 300);
    // What the test is about: the attempt loosened (which peels afresh) and rebuilt (a pair that
    // completes without destroy and repair would say nothing about it).
    EXPECT_GT(stats.loosenings, 0);
    EXPECT_GT(stats.fresh_peels, 0);
}

TEST(Constructive, AnAttemptTheMoveCapStopsKeepsItsPlanUpToWhereItPlacedTheMost)
{
    // A random 150-cube pair whose attempt (the peel order, the cubes in place first) completes in
    // 749 maneuvers, on the way taking out cubes it had placed (destroy and repair), 48 at most.
    // A move cap where it has taken them out stopped it there, and that plan stood, capped, with
    // nothing planned on from it (a hull problem's build after clearing: 1,638 of 1,656 placed at
    // 23,757 maneuvers, 1,181 at the cap 17,030 later). Now it keeps its plan up to where it had
    // placed the most, as a stuck attempt does, and that plan is not capped.
    std::mt19937 rng(19);
    const Lattice start = test::randomShape(150, rng);
    const Lattice shape = test::randomShape(150, rng);
    bool hit = false;
    auto attempt = [&](int cap, std::vector<Step>& steps, bool& capped) {
        Problem p = problemFor(start, shape);
        PlanOptions o;
        Watch watch(o, static_cast<int>(start.size()));
        ConstructiveSettings s = firstAttemptSettings();
        s.move_cap = cap;
        EXPECT_TRUE(constructive(p, s, watch, steps, capped, &hit));
        return p.countMatched();
    };
    std::vector<Step> whole;
    bool capped = false;
    ASSERT_EQ(attempt(0, whole, capped), 150);
    EXPECT_FALSE(hit);
    // The cubes in place along the plan: the deepest dip below the most placed before it.
    Problem q = problemFor(start, shape);
    int most = 0, dip = 0, mostBeforeDip = 0;
    std::size_t dipAt = 0;
    for (std::size_t i = 0; i < whole.size(); ++i) {
        q.move(whole[i]);
        const int m = q.countMatched();
        most = std::max(most, m);
        if (most - m > dip) {
            dip = most - m;
            dipAt = i + 1;
            mostBeforeDip = most;
        }
    }
    ASSERT_GE(dip, 20) << "a pair whose attempt takes out no more than a few cubes it placed";
    std::vector<Step> steps;
    const int placed = attempt(static_cast<int>(dipAt), steps, capped);
    EXPECT_FALSE(capped);
    EXPECT_TRUE(hit) << "the cap was reached, and the plan says so";
    EXPECT_LT(steps.size(), dipAt);
    EXPECT_GE(placed, mostBeforeDip - 1) << "at the cap " << mostBeforeDip - dip;
    // The same plan as uncapped, up to where it stops.
    ASSERT_LE(steps.size(), whole.size());
    EXPECT_TRUE(std::equal(steps.begin(), steps.end(), whole.begin(), [](const Step& a, const Step& b) {
        return a.slot == b.slot && a.from == b.from && a.to == b.to && a.move == b.move;
    }));
    // A whole plan() at that cap that falls short says the cap stopped it, not that it was stuck.
    // Its first attempt only (a seam): with all of them, on a faster machine, its other attempts
    // completed within the cap in the 3 s (CI of session 21: 150 placed, "the test cannot tell").
    PlanOptions o;
    o.move_cap = static_cast<int>(dipAt);
    o.time_s = 3;
    planFirstAttemptOnly = true;
    const PlanResult r = plan(start, targetFromLattice(shape), o);
    planFirstAttemptOnly = false;
    EXPECT_EQ(test::checkPlan(start, r, false, false), "");
    EXPECT_LE(r.steps.size(), static_cast<std::size_t>(o.move_cap));
    ASSERT_LT(r.matched, 150) << "the plan completes within the cap: the test cannot tell";
    EXPECT_EQ(r.status, PlanStatus::CapReached) << r.matched << " placed";
}

// One attempt of the first kind plan() makes (the peel order, the cubes in place first): how many
// cubes it places and in how many maneuvers (ConstructiveSettings: replay_s_per_step, plan_kept).
std::pair<int, int> firstKindOfAttempt(const Lattice& start, const Lattice& shape, bool digDeep,
                                       double replayPerStep = 0, std::size_t planKept = 0)
{
    Problem p = problemFor(start, shape);
    PlanOptions o;
    Watch watch(o, static_cast<int>(start.size()));
    std::vector<Step> steps;
    bool capped = false;
    ConstructiveSettings s;
    s.order = 7;
    s.depth_weight = 1;
    s.keep_placed = true;
    s.deadline_cpu_s = 10;
    s.dig_deep = digDeep;
    s.replay_s_per_step = replayPerStep;
    s.plan_kept = planKept;
    constructive(p, s, watch, steps, capped);
    return {p.countMatched(), static_cast<int>(steps.size())};
}

TEST(Planner, TheFirstAttemptsDoNotDigDeep)
{
    // A random 150-cube pair whose first attempt completes in 698 maneuvers without the deep digs
    // (walled-in cubes sent away at once, dug again as a funnel) and stops at 147 of 150 after
    // 3,206 with them. The deep digs complete what nothing else does, but by longer ways: plan()
    // keeps them out of its first forward and backward attempts (random 500-cube pairs at 60 s
    // took up to 3.5 times as many maneuvers with them), so its first complete plan is that
    // attempt's.
    std::mt19937 rng(20u * 7919u + 150u);
    const Lattice start = test::randomShape(150, rng);
    const Lattice shape = test::randomShape(150, rng);
    const auto [placedShallow, lengthShallow] = firstKindOfAttempt(start, shape, false);
    const auto [placedDeep, lengthDeep] = firstKindOfAttempt(start, shape, true);
    ASSERT_EQ(placedShallow, 150);
    ASSERT_TRUE(placedDeep < 150 || lengthDeep > lengthShallow) << "a pair where the deep digs cost nothing";
    PlanOptions o;
    o.time_s = 2; // the first attempt takes a fraction of this; the rest shortens
    const PlanResult r = plan(start, targetFromLattice(shape), o);
    ASSERT_TRUE(r.reached()) << r.matched << "/" << r.total;
    EXPECT_EQ(r.first_plan, lengthShallow);
    EXPECT_EQ(test::checkPlan(start, r, false), "");
}

// The first attempt of plan()'s in one direction: the peel order, without the deep digs; forwards
// the cubes in place first. How many cubes it places and in how many maneuvers.
std::pair<int, int> firstAttemptOneWay(Problem p, bool back)
{
    PlanOptions o;
    Watch watch(o, static_cast<int>(p.cell_of.size()));
    std::vector<Step> steps;
    bool capped = false;
    ConstructiveSettings s;
    s.order = 7;
    s.depth_weight = 1;
    s.keep_placed = !back;
    s.deadline_cpu_s = 10;
    s.dig_deep = false;
    constructive(p, s, watch, steps, capped);
    return {p.countMatched(), static_cast<int>(steps.size())};
}

TEST(Planner, WithABudgetToClearTheFirstBackwardAttemptRunsAfterACompleteForwardOne)
{
    // A budget of 100 s or more gives the attempts a share of their own before the target may be
    // cleared. A random 160-cube pair whose first forward attempt completes in 499 maneuvers and
    // its first backward one in 270: the first complete plan is the shorter, not the first.
    std::mt19937 rng(24u * 7919u + 160u);
    const Lattice start = test::randomShape(160, rng);
    const Lattice shape = test::randomShape(160, rng);
    const Problem p = problemFor(start, shape);
    const auto [placedForward, lengthForward] = firstAttemptOneWay(p, false);
    const auto [placedBackward, lengthBackward] = firstAttemptOneWay(reversed(p), true);
    ASSERT_EQ(placedForward, 160);
    ASSERT_EQ(placedBackward, 160);
    ASSERT_LT(lengthBackward, lengthForward) << "a pair where the forward attempt is the shorter";
    PlanOptions o;
    o.time_s = 100;
    // Stopped once there is a complete plan: what comes after it is the shortening.
    o.progress = [](const PlanProgress& q) { return q.best_plan == 0; };
    const PlanResult r = plan(start, targetFromLattice(shape), o);
    EXPECT_EQ(r.first_plan, lengthBackward);
    EXPECT_LT(r.processor_s, 20.0);
}

// Every constructive attempt's end in planning a random pair of n cubes (seed s * 104,729 + n),
// 30 s, until its first complete plan (the shortening after it is cancelled), with this process's
// processor time since the start at each end.
struct AttemptEnd {
    int level, attempt;
    bool backward;
    int placed;
    double cpu_s;
};
std::vector<AttemptEnd> attemptsToTheFirstCompletePlan(int n, unsigned s)
{
    std::vector<AttemptEnd> ends;
    const std::clock_t started = std::clock();
    onAttemptEnd = [&](int level, int attempt, bool backward, int placed) {
        ends.push_back(
            {level, attempt, backward, placed, static_cast<double>(std::clock() - started) / CLOCKS_PER_SEC});
    };
    std::mt19937 rng(s * 104'729u + static_cast<unsigned>(n));
    const Lattice start = test::randomShape(n, rng);
    const Lattice shape = test::randomShape(n, rng);
    PlanOptions o;
    o.time_s = 30;
    o.search_max_cubes = 0;
    o.progress = [](const PlanProgress& q) { return q.best_plan == 0; };
    const PlanResult r = plan(start, targetFromLattice(shape), o);
    onAttemptEnd = nullptr;
    EXPECT_TRUE(r.reached());
    return ends;
}

TEST(Constructive, TheFirstForwardAttemptStuckIsPlannedOnFromAtOnceForAsLongAsItTook)
{
    // A random 300-cube pair whose first forward attempt stops at 297: planned on from there, it
    // completes in under a third of the time that attempt took, and the plan stands without the
    // first backward attempt (random 500-cube pair 500004, 60 s: the first complete plan at
    // 6.1 s and 1,873 maneuvers after shortening, against 15.8 s and 2,674 with the backward
    // attempt and its bridge first).
    const std::vector<AttemptEnd> ends = attemptsToTheFirstCompletePlan(300, 5);
    ASSERT_GE(ends.size(), 2u);
    ASSERT_EQ(ends[0].level, 0);
    ASSERT_FALSE(ends[0].backward);
    ASSERT_LT(ends[0].placed, 300) << "the first forward attempt completes: not the case this test is about";
    for (std::size_t k = 1; k < ends.size(); ++k)
        EXPECT_GT(ends[k].level, 0) << "attempt " << ends[k].attempt << " of the plan itself ran";
    EXPECT_EQ(ends.back().placed, 300);
}

TEST(Constructive, TheFirstBackwardAttemptGetsItsTimeWhenTheContinuationFallsShort)
{
    // A random 400-cube pair whose first forward attempt stops at 399 and does not get further
    // in the time it took (its continuation's slice); the first backward attempt then runs from
    // scratch and completes. The slice stays that short, so the backward attempt gets its time
    // (a random 1,000-cube pair, 1000003, 60 s: a continuation that ran 15 s for nothing once
    // left the backward attempt's bridge stopped on its time at 999 of 1,000), and the rest of
    // the continuation does not run once the backward way has completed (1000003: it ran 11.6 s
    // more for nothing). The slice is cut to half a second here: at the time the first attempt
    // took (3.5-4 s), the continuation completed on one machine's run of the whole suite and not
    // on others.
    continuationSliceShare = 0.1;
    const std::vector<AttemptEnd> ends = attemptsToTheFirstCompletePlan(400, 6);
    continuationSliceShare = 1.0;
    ASSERT_GE(ends.size(), 2u);
    ASSERT_EQ(ends[0].level, 0);
    ASSERT_FALSE(ends[0].backward);
    ASSERT_LT(ends[0].placed, 400) << "the first forward attempt completes: not the case this test is about";
    std::size_t k = 1;
    for (; k < ends.size() && ends[k].level > 0; ++k) {
        // The continuation's slice ends on its deadline, the time the first attempt took (here
        // processor time since the start, which also counts setting the plan up).
        EXPECT_LE(ends[k].cpu_s - ends[0].cpu_s, ends[0].cpu_s + 0.5);
        ASSERT_LT(ends[k].placed, 400) << "the continuation completes: not the case this test is about";
    }
    EXPECT_GT(k, 1u) << "the first forward attempt was not planned on from at once";
    ASSERT_LT(k, ends.size());
    EXPECT_EQ(ends[k].level, 0);
    EXPECT_EQ(ends[k].attempt, 1);
    EXPECT_TRUE(ends[k].backward);
    // Nothing runs after the first complete plan (by the backward attempt or its bridge).
    std::size_t complete = k;
    while (complete < ends.size() && ends[complete].placed < 400) ++complete;
    EXPECT_EQ(complete + 1, ends.size());
}

TEST(Constructive, AnAttemptLeavesTheReplayOfTheBestPlanBeforeItItsTime)
{
    // Core's replay follows the deadline, and it replays the best plan kept so far when the
    // attempt gives no better one (a backward attempt, its own plan shorter than the first forward
    // one): the attempt stops earlier by the longer of the two plans' replay. A random 100-cube
    // pair whose first forward attempt completes in well under its deadline when nothing is kept.
    std::mt19937 rng(100'003);
    const Lattice start = test::randomShape(100, rng);
    const Lattice shape = test::randomShape(100, rng);
    // At a millisecond a maneuver (the attempt's deadline 10 s).
    ASSERT_EQ(firstKindOfAttempt(start, shape, true, 1e-3).first, 100);
    // A kept plan of 30,000 maneuvers takes more than the 10 s to replay: the attempt stops at once.
    EXPECT_LT(firstKindOfAttempt(start, shape, true, 1e-3, 30'000).first, 100);
}

TEST(Constructive, AStuckAttemptEndsWhereItFirstPlacedItsMost)
{
    // The same pair's first attempt with the deep digs stops short. What it did after it first
    // placed its most cubes (destroy and repair, rebuilt to no more) is cut off: the plans on
    // from there (continuations, bridges) start from the shorter plan. SpOC-3 JWST's first
    // forward attempt placed 639 of 643 at 5,887 maneuvers and stopped there at 7,639.
    std::mt19937 rng(20u * 7919u + 150u);
    const Lattice start = test::randomShape(150, rng);
    const Lattice shape = test::randomShape(150, rng);
    Problem p = problemFor(start, shape);
    PlanOptions o;
    Watch watch(o, static_cast<int>(start.size()));
    std::vector<Step> steps;
    bool capped = false;
    ConstructiveSettings s;
    s.order = 7;
    s.depth_weight = 1;
    s.keep_placed = true;
    // Far beyond what it takes (about 3.5 s): the attempt must end stuck, not on its deadline,
    // which would cut it back below its best either way.
    s.deadline_cpu_s = 60;
    constructive(p, s, watch, steps, capped);
    ASSERT_LT(watch.cpu(), s.deadline_cpu_s) << "the attempt ran to its deadline";
    const int placed = p.countMatched();
    ASSERT_LT(placed, 150) << "the attempt completes: not the case this test is about";
    Problem replay = problemFor(start, shape);
    std::size_t first = steps.size();
    for (std::size_t k = 0; k < steps.size(); ++k) {
        replay.move(steps[k]);
        if (replay.countMatched() >= placed) {
            first = k + 1;
            break;
        }
    }
    EXPECT_EQ(steps.size(), first);
}

// The cheapest total over every pairing of the present rows with distinct present columns (at
// least as many).
long long cheapestByBruteForce(const Assignment& a, int rows, int cols)
{
    std::vector<int> r, c;
    for (int i = 0; i < rows; ++i)
        if (a.hasRow(i)) r.push_back(i);
    for (int j = 0; j < cols; ++j)
        if (a.hasColumn(j)) c.push_back(j);
    long long best = -1;
    do {
        long long total = 0;
        for (std::size_t k = 0; k < r.size(); ++k) total += a.cost(r[k], c[k]);
        if (best < 0 || total < best) best = total;
    } while (std::next_permutation(c.begin(), c.end()));
    return best;
}

TEST(Assignment, StaysOptimalAsRowsAndColumnsComeAndGo)
{
    // The constructive method keeps one assignment per type across rounds: a cube placed in a
    // cell other than its own, or moved, leaves rows unmatched that one augmenting path each
    // matches again. After every change the total is the cheapest by brute force, every reduced
    // cost is non-negative and every matched pair's zero.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> coord(-4, 4);
    auto point = [&] { return Vec3i{coord(rng), coord(rng), coord(rng)}; };
    for (int round = 0; round < 20; ++round) {
        const int n = 7;
        Assignment a(n, n, cellsL1, 3);
        for (int j = 0; j < n; ++j) a.addColumn(j, point());
        for (int i = 0; i < n; ++i) a.addRow(i, point());
        std::vector<int> rows(n), cols(n);
        std::iota(rows.begin(), rows.end(), 0);
        std::iota(cols.begin(), cols.end(), 0);
        auto check = [&] {
            ASSERT_TRUE(a.augment());
            long long total = 0;
            for (int i : rows) {
                const int j = a.columnOf(i);
                ASSERT_GE(j, 0);
                ASSERT_TRUE(a.hasColumn(j));
                EXPECT_EQ(a.cost(i, j), a.rowPotential(i) + a.columnPotential(j));
                total += a.cost(i, j);
                for (int k : cols) EXPECT_GE(a.cost(i, k), a.rowPotential(i) + a.columnPotential(k));
            }
            EXPECT_EQ(total, cheapestByBruteForce(a, n, n));
        };
        check();
        // A row and a column go that are not each other's; a row moves; a column comes back.
        const int i = rows[static_cast<std::size_t>(round) % rows.size()];
        const int j = (a.columnOf(i) + 1) % n;
        a.removeRow(i);
        a.removeColumn(j);
        rows.erase(std::find(rows.begin(), rows.end(), i));
        cols.erase(std::find(cols.begin(), cols.end(), j));
        check();
        a.removeRow(rows.front());
        a.addRow(rows.front(), point());
        check();
        a.removeRow(rows.back());
        rows.pop_back();
        a.removeColumn(cols.back());
        cols.pop_back();
        a.addRow(i, point());
        rows.push_back(i);
        a.addColumn(j, point());
        cols.push_back(j);
        check();
    }
}

TEST(Assignment, StaysOptimalWithFewerRowsThanColumns)
{
    // The build's assignment has the cubes within reach as rows and every open cell of the type
    // as columns, so most columns stay free. A column freed by a row that went kept the potential
    // it had while matched, and a new column got the highest one the rows allowed; the search
    // then took the wrong free column. The smallest case: cells at x = 1 and 3, cubes at 5 and 3
    // that go, then a cube at 5: it was given the cell at 1 (cost 4, against 2).
    {
        Assignment a(3, 2, cellsL1, 1);
        a.addColumn(0, {1, 0, 0});
        a.addColumn(1, {3, 0, 0});
        a.addRow(0, {5, 0, 0});
        a.addRow(1, {3, 0, 0});
        ASSERT_TRUE(a.augment());
        a.removeRow(0);
        a.removeRow(1);
        a.addRow(2, {5, 0, 0});
        ASSERT_TRUE(a.augment());
        EXPECT_EQ(a.columnOf(2), 1);
    }
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> coord(-4, 4);
    auto point = [&] { return Vec3i{coord(rng), coord(rng), 0}; };
    const int rows = 8, cols = 6;
    for (int round = 0; round < 40; ++round) {
        Assignment a(rows, cols, cellsL1, 1);
        std::vector<char> present(rows, 0);
        for (int j = 0; j < cols; ++j) a.addColumn(j, point());
        for (int step = 0; step < 12; ++step) {
            // Rows come and go (at most cols - 1 present), a column moves now and then.
            const int i = static_cast<int>(rng() % rows);
            const int count = static_cast<int>(std::count(present.begin(), present.end(), 1));
            if (present[i]) {
                a.removeRow(i);
                present[i] = 0;
            } else if (count < cols - 1) {
                a.addRow(i, point());
                present[i] = 1;
            }
            if (step % 4 == 3) {
                const int j = static_cast<int>(rng() % cols);
                a.removeColumn(j);
                a.addColumn(j, point());
            }
            ASSERT_TRUE(a.augment());
            long long total = 0;
            for (int r = 0; r < rows; ++r) {
                if (!present[r]) continue;
                const int j = a.columnOf(r);
                ASSERT_GE(j, 0);
                EXPECT_EQ(a.cost(r, j), a.rowPotential(r) + a.columnPotential(j));
                total += a.cost(r, j);
                for (int k = 0; k < cols; ++k) EXPECT_GE(a.cost(r, k), a.rowPotential(r) + a.columnPotential(k));
            }
            EXPECT_EQ(total, cheapestByBruteForce(a, rows, cols)) << "round " << round << ", step " << step;
        }
    }
}

// The maneuvers of one constructive attempt from `start` to the cells of `shape` (-1 when it does
// not place every cube).
int stepsOfOneAttempt(const Lattice& start, const Lattice& shape, const ConstructiveSettings& settings)
{
    Problem p = problemFor(start, shape);
    PlanOptions o;
    Watch watch(o, static_cast<int>(start.size()));
    std::vector<Step> steps;
    bool capped = false;
    if (!constructive(p, settings, watch, steps, capped) || p.countMatched() != static_cast<int>(start.size()))
        return -1;
    return static_cast<int>(steps.size());
}

TEST(Constructive, TheFillFollowsAMinimumCostAssignment)
{
    // A bar of cubes in place with cubes of another type on top at x = 6, 12, 18, 24, for cells
    // on top at x = 7, 13, 19 and 1. The nearest cube fills each of the first three cells one
    // step away and leaves the last cell the cube farthest from it, 23 cells away and past the
    // three placed; the assignment sends every cube 5 cells to the left. Steered by it, the fill
    // takes the cube it assigns to the cell that the nearest pair chose.
    Lattice start, shape;
    for (int x = -2; x <= 27; ++x) {
        start.add({static_cast<int>(start.size()) + 1, {x, 0, 0}, {}, 0});
        shape.add({static_cast<int>(shape.size()) + 1, {x, 0, 0}, {}, 0});
    }
    for (int x : {6, 12, 18, 24}) start.add({static_cast<int>(start.size()) + 1, {x, 0, 1}, {}, 1});
    for (int x : {7, 13, 19, 1}) shape.add({static_cast<int>(shape.size()) + 1, {x, 0, 1}, {}, 1});
    ConstructiveSettings settings;
    const int nearest = stepsOfOneAttempt(start, shape, settings);
    settings.assign_permille = 1000;
    const int steered = stepsOfOneAttempt(start, shape, settings);
    EXPECT_GT(nearest, 0);
    EXPECT_GT(steered, 0);
    EXPECT_LE(steered, 20);
    EXPECT_LT(steered, nearest);
}

TEST(ClearedShape, KeepsTheCubesInPlaceThatStandInNoCellsWay)
{
    // A line of 12 cubes onto a 2 x 6 slab over its first half: the cubes on the slab's first
    // row are in place but the one at x = 2, of another type (its cell is at the slab's far
    // corner). The kept core is made of cubes in place, connected; the cleared shape keeps them on
    // their cells and moves the others off the target.
    Lattice start, shape;
    for (int x = 0; x < 12; ++x) start.add({x + 1, {x, 0, 0}, {}, x == 2 ? 1 : 0});
    for (int x = 0; x < 6; ++x)
        for (int y = 0; y < 2; ++y) shape.add({2 * x + y + 1, {x, y, 0}, {}, x == 5 && y == 1 ? 1 : 0});
    const Problem p = problemFor(start, shape);
    const std::vector<int> core = keptCore(p);
    ASSERT_FALSE(core.empty());
    std::vector<Vec3i> keep;
    Lattice kept;
    for (int c : core) {
        const Vec3i v = p.grid.cell(c);
        EXPECT_TRUE(v.y == 0 && v.x != 2) << toString(v) << ": only cubes in place are kept";
        keep.push_back(v);
        kept.add({static_cast<int>(keep.size()), v, {}, 0});
    }
    EXPECT_TRUE(kept.isConnected());
    const std::vector<TargetCell> cleared = clearedShape(start, targetFromLattice(shape), keep);
    ASSERT_EQ(cleared.size(), start.size());
    Lattice l;
    std::set<Vec3i> onTarget, keptCells(keep.begin(), keep.end());
    for (const Cube& c : shape.cubes()) onTarget.insert(c.cell);
    int keptOnIt = 0;
    for (const TargetCell& t : cleared) {
        l.add({static_cast<int>(l.size()) + 1, t.cell, {}, 0});
        if (onTarget.contains(t.cell)) {
            EXPECT_TRUE(keptCells.contains(t.cell)) << toString(t.cell) << " is on the target but not kept";
            ++keptOnIt;
        }
    }
    EXPECT_EQ(keptOnIt, static_cast<int>(keep.size()));
    EXPECT_TRUE(l.isConnected());
    // Without the core, nothing stays on the target.
    for (const TargetCell& t : clearedShape(start, targetFromLattice(shape))) EXPECT_FALSE(onTarget.contains(t.cell));
}

TEST(ClearedShape, HasACellForEveryCubeWhenTheBoxIsTooSmall)
{
    // A solid 10 x 10 x 10 block whose target is the block without one corner and with one cell
    // beside it: the box round both, one cell wider, has 728 free cells off the target for 1,000
    // cubes, so the shape grows outside the box too (it came out short, and clearing gave up).
    Lattice start;
    std::vector<TargetCell> target;
    for (int z = 0; z < 10; ++z)
        for (int y = 0; y < 10; ++y)
            for (int x = 0; x < 10; ++x) {
                start.add({static_cast<int>(start.size()) + 1, {x, y, z}, {}, 0});
                if (Vec3i{x, y, z} != Vec3i{9, 9, 9}) target.push_back({{x, y, z}, 0});
            }
    target.push_back({{10, 0, 0}, 0});
    const std::vector<TargetCell> shape = clearedShape(start, target);
    EXPECT_EQ(shape.size(), start.size());
    Lattice l;
    for (const TargetCell& t : shape) l.add({static_cast<int>(l.size()) + 1, t.cell, {}, 0});
    EXPECT_TRUE(l.isConnected());
}

TEST(ClearedShape, FillsUpWithTheCellsNextToTheTarget)
{
    // A line of 13 cubes, the last 3 on a 4 x 4 slab: the 3 must go off the target, and the
    // cells the shape adds for them are the ones next to the target (one cell from it, along the
    // slab's edge by the line), where the cubes leave and where the build fetches them from. The
    // cells next to the shape used to be taken in the order of their coordinates: next to the far
    // end of the line (x = -10), ten cells from the target.
    std::vector<TargetCell> target;
    for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) target.push_back({{x, y, 0}, 0});
    Lattice start;
    for (int x = -10; x < 3; ++x) start.add({x + 11, {x, 0, 0}, {}, 0});
    const std::vector<TargetCell> shape = clearedShape(start, target);
    ASSERT_EQ(shape.size(), start.size());
    std::set<Vec3i> onTarget;
    for (const TargetCell& t : target) onTarget.insert(t.cell);
    Lattice l;
    int k = 1, added = 0;
    for (const TargetCell& t : shape) {
        l.add({k++, t.cell, {}, 0});
        EXPECT_FALSE(onTarget.contains(t.cell)) << toString(t.cell);
        if (t.cell.y == 0 && t.cell.z == 0 && t.cell.x < 0) continue; // the line's own cells
        ++added;
        bool touches = false;
        for (const Vec3i& d : kFaceDirections) touches |= onTarget.contains(t.cell + d);
        EXPECT_TRUE(touches) << toString(t.cell) << " is not next to the target";
    }
    EXPECT_EQ(added, 3);
    EXPECT_TRUE(l.isConnected());
}

struct ShortenCount {
    int cases = 0, shortened = 0;
};

// Random typed pairs of `cubes` cubes (two types, so end cells go to other cubes of a type and the
// later steps must follow them): the constructive plan, then `shorten` on it (it returns the
// maneuvers it dropped). The result must replay by core's rules to a configuration with every cube
// on a cell of its type and be no longer. Counts the complete plans and the shortened ones.
template <class Shorten> void shortenRandomTypedPlans(unsigned seed, int cubes, Shorten shorten, ShortenCount& count)
{
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 30 && count.cases < 8; ++trial) {
        const Lattice start = typedShape(cubes, rng);
        const Lattice shape = typedShape(cubes, rng);
        Problem p = problemFor(start, shape);
        PlanOptions o;
        Watch watch(o, static_cast<int>(start.size()));
        Problem built = p;
        std::vector<Step> steps;
        bool capped = false;
        ConstructiveSettings settings;
        settings.seed = static_cast<unsigned>(trial + 1);
        ASSERT_TRUE(constructive(built, settings, watch, steps, capped));
        if (built.countMatched() != static_cast<int>(start.size())) continue;
        ++count.cases;
        std::vector<Step> shorter = steps;
        const int dropped = shorten(p, shorter, watch, trial);
        EXPECT_EQ(dropped, static_cast<int>(steps.size()) - static_cast<int>(shorter.size()));
        EXPECT_LE(shorter.size(), steps.size());
        PlanResult r;
        r.steps = requestsOf(p, shorter);
        r.placed_target = targetFromLattice(shape);
        const std::optional<Lattice> after = replayed(start, r.steps);
        ASSERT_TRUE(after.has_value()) << "trial " << trial;
        r.final = *after;
        r.matched = countMatched(*after, r.placed_target, true);
        EXPECT_EQ(test::checkPlan(start, r, true), "") << "trial " << trial;
        count.shortened += shorter.size() < steps.size();
    }
}

// shortenRandomTypedPlans() by the journeys pass, `seconds` of processor time a plan, each plan's
// counters handed to `seen` with its trial.
template <class Seen>
void rerouteRandomTypedPlans(unsigned seed, int cubes, double seconds, Seen seen, ShortenCount& count)
{
    shortenRandomTypedPlans(
        seed, cubes,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            RerouteStats stats;
            const int dropped =
                rerouteTrips(p, steps, watch.cpu() + seconds, watch, static_cast<unsigned>(trial), &stats);
            seen(stats, trial);
            return dropped;
        },
        count);
}

TEST(BeamTrips, PlansMoveForMoveAsTheBeamOverEveryCubeDid)
{
    // The beam looks only at the cubes not in place where it starts and the cells they may fill;
    // its plans must be the ones of the beam over every cube and cell (reference_searches.h), move
    // for move: whole small typed problems (as the small cases' search), and windows of a larger
    // shape where a few cubes go to other cells (of them, sometimes one to where another of its
    // type stands, which then stays), grids of different sizes in turn on one thread.
    std::mt19937 rng(8080);
    auto same = [](const std::vector<Step>& a, const std::vector<Step>& b) {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const Step& x, const Step& y) {
            return x.slot == y.slot && x.from == y.from && x.to == y.to && x.move == y.move &&
                   x.traversal == y.traversal;
        });
    };
    int plans = 0, empty = 0;
    for (int trial = 0; trial < 24; ++trial) {
        const bool window = trial % 2 == 1;
        const int n = window ? 40 + static_cast<int>(rng() % 80) : 8 + static_cast<int>(rng() % 5);
        const Lattice start = typedShape(n, rng);
        Problem p = problemFor(start, window ? start : typedShape(n, rng));
        if (window) {
            // A few cubes of the shape go to empty cells next to it, of their own type.
            const int k = 2 + static_cast<int>(rng() % 5);
            std::vector<int> chosen;
            for (int tries = 0; static_cast<int>(chosen.size()) < k && tries < 1000; ++tries) {
                const int s = static_cast<int>(rng() % p.cell_of.size());
                if (std::find(chosen.begin(), chosen.end(), s) == chosen.end()) chosen.push_back(s);
            }
            for (int s : chosen) p.want[p.cell_of[s]] = -1;
            for (std::size_t q = 0; q < chosen.size(); ++q) {
                const int s = chosen[q];
                int cell = -1;
                if (q == 1 && trial % 4 == 3 && p.type_of[chosen[0]] == p.type_of[s]) cell = p.cell_of[chosen[0]];
                for (int tries = 0; cell < 0 && tries < 10'000; ++tries) {
                    const int c =
                        p.cell_of[rng() % p.cell_of.size()] + p.grid.faceOffsets()[static_cast<std::size_t>(rng() % 6)];
                    if (p.grid.usable(c) && !p.grid.occupied(c) && p.want[c] < 0) cell = c;
                }
                ASSERT_GE(cell, 0);
                p.want[cell] = p.type_of[s];
            }
        }
        PlanOptions o;
        Watch watch(o, n);
        const Problem before = p;
        Problem q = p;
        const int width = trial % 3 == 0 ? 96 : 24;
        const std::vector<Step> got = beamTrips(p, width, 1 << 30, watch.cpu() + 1000.0, watch);
        reference::Beam old(q, watch);
        const std::vector<Step> want = old.run(width, 1 << 30, watch.cpu() + 1000.0);
        EXPECT_TRUE(same(got, want)) << "trial " << trial << ": " << got.size() << " steps against " << want.size();
        EXPECT_EQ(p.cell_of, before.cell_of) << "trial " << trial; // the beam leaves the problem as it was
        (got.empty() ? empty : plans) += 1;
    }
    EXPECT_GE(plans, 10);
    EXPECT_GE(empty, 1);
}

TEST(ReplanWindows, ShortensConstructivePlansAndEveryCubeStillEndsOnACellOfItsType)
{
    // The constructive plan, then its windows re-planned: shorter in at least half of the cases
    // (the trips were chosen one at a time).
    ShortenCount n;
    shortenRandomTypedPlans(
        44, 14,
        [](const Problem& p, std::vector<Step>& steps, Watch& watch, int) {
            return replanWindows(p, steps, watch.cpu() + 10.0, watch);
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(n.shortened, n.cases / 2) << "windows shortened only " << n.shortened << " of " << n.cases << " plans";
}

TEST(ReplanWindows, OneRoundAtATimeSaysWhetherThePlanGotCheaper)
{
    // plan() runs the windows one round at a time, between passes of journeys: each call re-plans
    // the windows of that round's size once, reports whether the plan got cheaper and returns the
    // maneuvers that went; the plans stay legal (checked by shortenRandomTypedPlans()).
    ShortenCount n;
    shortenRandomTypedPlans(
        44, 14,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int) {
            int dropped = 0;
            for (int round = 0; round < windowRounds(); ++round) {
                const std::vector<Step> was = steps;
                bool cheaper = false;
                const int went = replanWindowsOnce(p, steps, round, watch.cpu() + 10.0, watch, &cheaper);
                EXPECT_EQ(went, static_cast<int>(was.size()) - static_cast<int>(steps.size()));
                if (went > 0) {
                    EXPECT_TRUE(cheaper);
                }
                // Not cheaper: the plan as it was, move for move.
                if (!cheaper) {
                    const bool same = std::equal(steps.begin(), steps.end(), was.begin(), was.end(),
                                                 [](const Step& x, const Step& y) {
                                                     return x.slot == y.slot && x.from == y.from && x.to == y.to &&
                                                            x.move == y.move && x.traversal == y.traversal;
                                                 });
                    EXPECT_TRUE(same) << "round " << round;
                }
                dropped += went;
            }
            return dropped;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(n.shortened, n.cases / 2);
}

// One trip of `slot` in `q` to `goal`, or to any cell three moves away or more (goal -1), applied
// to `q` and appended to `steps`; false when the cube may not leave or finds no way.
bool tripOf(Problem& q, int slot, int goal, std::vector<Step>& steps)
{
    if (articulationPoints(q.grid, q.cell_of)[slot]) return false;
    TripSearch search;
    const int reached = search.run(q.grid, q.cell_of[slot],
                                   [&](int cell, int cost) { return goal < 0 ? cost >= 3 * kMoveCost : cell == goal; });
    if (reached < 0) return false;
    for (const Step& s : search.path(slot, reached)) {
        q.move(s);
        steps.push_back(s);
    }
    return true;
}

TEST(StepCheck, ATripIsCheckedForConnectivityOnceAndAsStepByStep)
{
    // A cube's trip, applied where it was planned and where another cube has moved first (so it
    // may not hold from some step on, or not at all where the cube now holds the others
    // together): applyTrip() takes as many steps as checking each step alone does and leaves the
    // same configuration, with one connectivity check for the whole trip (the others stand still
    // while it runs) instead of one per step.
    std::mt19937 rng(61);
    int trips = 0, cut = 0, holdsTogether = 0;
    for (int trial = 0; trial < 3000 && (trips < 40 || holdsTogether < 3); ++trial) {
        const Lattice start = test::randomShape(14, rng);
        const Problem p = problemOf(start);
        const int n = static_cast<int>(start.size());
        const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
        const int b = static_cast<int>(rng() % static_cast<unsigned>(n));
        if (a == b) continue;
        Problem planned = p;
        std::vector<Step> trip;
        if (!tripOf(planned, a, -1, trip) || trip.size() < 3) continue;
        ++trips;
        Problem other = p;
        std::vector<Step> unused;
        const bool moved = tripOf(other, b, -1, unused);
        const std::array<const Problem*, 2> places{&p, &other};
        for (const Problem* where : places) {
            if (where == &other && !moved) continue;
            Problem stepwise = *where, whole = *where;
            StepCheck one(p.grid), each(p.grid);
            std::size_t k = 0;
            while (k < trip.size() && each.holds(stepwise, trip[k])) stepwise.move(trip[k++]);
            const std::size_t done = one.applyTrip(whole, trip);
            EXPECT_EQ(done, k) << "trial " << trial;
            EXPECT_EQ(whole.cell_of, stepwise.cell_of) << "trial " << trial;
            EXPECT_LE(one.checks(), 1u) << "trial " << trial;
            if (where == &p) {
                EXPECT_EQ(done, trip.size()) << "trial " << trial;
                EXPECT_EQ(each.checks(), trip.size()) << "trial " << trial;
            }
            cut += done < trip.size();
            holdsTogether += where == &other && articulationPoints(other.grid, other.cell_of)[a];
        }
    }
    EXPECT_GE(trips, 20);
    // Steps of two cubes are no trip: applyTrip() stops where the second cube's steps begin.
    {
        const Lattice start = test::randomShape(14, rng);
        Problem p = problemOf(start), planned = p; // tripOf() moves the cube in `planned`
        std::vector<Step> mixed, second;
        int a = 0;
        for (; a < static_cast<int>(start.size()) && !tripOf(planned, a, -1, mixed); ++a) {}
        ASSERT_FALSE(mixed.empty());
        int b = 0;
        for (; b < static_cast<int>(start.size()) && (b == a || !tripOf(planned, b, -1, second)); ++b) {}
        ASSERT_FALSE(second.empty());
        const std::size_t first = mixed.size();
        mixed.insert(mixed.end(), second.begin(), second.end());
        StepCheck one(p.grid);
        EXPECT_EQ(one.applyTrip(p, mixed), first);
    }
    EXPECT_GE(cut, 2) << "too few trips stopped part way for the comparison to say much";
    EXPECT_GE(holdsTogether, 3) << "too few trips of a cube that holds the others together";
}

TEST(StepCheck, ConnectivityAfterCubesMovedAgreesWithTheFullCheckAndSkipsMostPasses)
{
    // A configuration where the others stay connected without cube c, then one to three other
    // cubes moved elsewhere (next to the shape or anywhere near it): leavesConnectedAfter(), told
    // where they stood, gives what leavesConnected() gives, with far fewer breadth-first passes
    // (taking a cube off where a way round it shows and putting it down next to another keeps
    // the rest connected). The journeys pass asks this of every trip it checks again.
    std::mt19937 rng(63);
    int cases = 0, yes = 0, no = 0;
    std::size_t fullPasses = 0, afterPasses = 0, yesFull = 0, yesAfter = 0;
    for (int trial = 0; trial < 20000 && cases < 3000; ++trial) {
        // Grown by random face neighbours (thin: most cubes without a way round), or a 4 x 4 x 3
        // block with a fifth of its cells left out at random (thick, as the large problems are).
        Lattice start;
        if (trial % 2 == 0) {
            start = test::randomShape(24, rng);
        } else {
            for (int x = 0; x < 4; ++x)
                for (int y = 0; y < 4; ++y)
                    for (int z = 0; z < 3; ++z)
                        if (rng() % 5 != 0) start.add({static_cast<int>(start.size()) + 1, {x, y, z}, {}, 0});
            if (!start.isConnected()) continue;
        }
        Problem q = problemOf(start);
        const int n = static_cast<int>(start.size());
        const std::vector<char> art = articulationPoints(q.grid, q.cell_of);
        const int c = static_cast<int>(rng() % static_cast<unsigned>(n));
        if (art[static_cast<std::size_t>(c)]) continue;
        const std::size_t count = 1 + rng() % 3;
        std::array<StepCheck::Moved, StepCheck::kMaxMoved> moved{};
        bool ok = true;
        for (std::size_t m = 0; m < count && ok; ++m) {
            int s = c;
            while (s == c) s = static_cast<int>(rng() % static_cast<unsigned>(n));
            if (std::any_of(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(m),
                            [&](const StepCheck::Moved& x) { return x.now == q.cell_of[s]; }))
                continue; // already moved
            // Somewhere empty: next to a random cube, or up to two cells off it along each axis.
            const Vec3i base = q.grid.cell(q.cell_of[static_cast<std::size_t>(rng() % static_cast<unsigned>(n))]);
            const bool beside = rng() % 3 != 0;
            Vec3i d{};
            if (beside) {
                d = std::array<Vec3i, 6>{Vec3i{1, 0, 0},  Vec3i{-1, 0, 0}, Vec3i{0, 1, 0},
                                         Vec3i{0, -1, 0}, Vec3i{0, 0, 1},  Vec3i{0, 0, -1}}[rng() % 6];
            } else {
                d = {static_cast<int>(rng() % 5) - 2, static_cast<int>(rng() % 5) - 2, static_cast<int>(rng() % 5) - 2};
            }
            const Vec3i to = base + d;
            if (!q.grid.contains(to) || q.grid.occupied(q.grid.index(to))) {
                ok = false;
                continue;
            }
            moved[m] = {q.cell_of[s], q.grid.index(to)};
            q.grid.clear(q.cell_of[s]);
            q.grid.set(moved[m].now, s);
            q.cell_of[s] = moved[m].now;
        }
        if (!ok || std::any_of(moved.begin(), moved.begin() + static_cast<std::ptrdiff_t>(count),
                               [](const StepCheck::Moved& x) { return x.now < 0; }))
            continue;
        // The checks are asked about connected configurations only (the journeys pass's are: every
        // trip leaves the others connected and ends next to one of them); the local checks say
        // nothing about others.
        Lattice now;
        for (int s = 0; s < n; ++s) now.add({s + 1, q.grid.cell(q.cell_of[static_cast<std::size_t>(s)]), {}, 0});
        if (!now.isConnected()) continue;
        ++cases;
        StepCheck full(q.grid), after(q.grid); // its offsets follow the grid's extent
        const bool expected = !articulationPoints(q.grid, q.cell_of)[static_cast<std::size_t>(c)];
        EXPECT_EQ(full.leavesConnected(q.grid, q.cell_of[c], q.cell_of.size()), expected) << "trial " << trial;
        const bool got = after.leavesConnectedAfter(q.grid, q.cell_of[c], q.cell_of.size(), moved.data(), count);
        EXPECT_EQ(got, expected) << "trial " << trial;
        fullPasses += full.passes();
        afterPasses += after.passes();
        if (expected) yesFull += full.passes(), yesAfter += after.passes();
        (expected ? yes : no) += 1;
    }
    EXPECT_GE(cases, 2000);
    EXPECT_GE(yes, 200);
    EXPECT_GE(no, 100);
    // Where the others stay connected the pass is seldom needed (since session 11 the wider block
    // of joinsNear() spares most of the full check's passes too).
    EXPECT_GE(yesFull, 3u) << "too few cases the local checks alone cannot tell";
    EXPECT_LE(yesAfter, yesFull) << yesAfter << " passes against " << yesFull;
    EXPECT_LT(afterPasses, fullPasses);
}

TEST(StepCheck, APieceCutOffIsToldByItsOwnSizeNotByAllCubes)
{
    // A 6 x 6 x 6 block with a cube beside it and a tail of `tail` cubes beyond that one: the cube
    // is the tail's only way to the block. The pass searches from each of its neighbours in turn
    // and stops when the tail's search runs dry, after about twice the tail's cells; a cube of the
    // block's face with a way round it is told true. Before, the pass went over every cube it
    // could reach (the whole block when the tail was cut off).
    for (int tail : {1, 3, 6}) {
        Lattice l;
        for (int x = 0; x < 6; ++x)
            for (int y = 0; y < 6; ++y)
                for (int z = 0; z < 6; ++z) l.add({static_cast<int>(l.size()) + 1, {x, y, z}, {}, 0});
        // The tail on each side of the block in turn (a search from one neighbour alone would go
        // over the block first on one of them).
        for (int k = 0; k <= tail; ++k) l.add({static_cast<int>(l.size()) + 1, {-1 - k, 2, 2}, {}, 0});
        for (int k = 0; k <= tail; ++k) l.add({static_cast<int>(l.size()) + 1, {6 + k, 3, 3}, {}, 0});
        const Problem q = problemOf(l);
        for (const Vec3i& at : {Vec3i{-1, 2, 2}, Vec3i{6, 3, 3}}) {
            StepCheck check(q.grid);
            const int bridge = q.grid.index(at);
            EXPECT_FALSE(check.leavesConnected(q.grid, bridge, q.cell_of.size())) << "tail " << tail;
            EXPECT_EQ(check.passes(), 1u);
            EXPECT_LE(check.visited(), static_cast<std::size_t>(2 * tail + 2)) << "tail " << tail;
            EXPECT_TRUE(check.leavesConnected(q.grid, q.grid.index({5, 0, 0}), q.cell_of.size()));
        }
    }
}

TEST(StepCheck, TheWiderBlockShowsAWayRoundWhereThe3x3x3BlockCannot)
{
    // joinsNear() looks for a way round a cube in the 5 x 5 x 5 block round it before the
    // breadth-first pass over all cubes: it never says a cube can go that cannot (an articulation
    // point), it says so wherever the 3x3x3 block does, and it finds most of the ways round that
    // the small block misses (on thin random shapes and on blocks with holes, the shapes where
    // those are common), so leavesConnected() runs the pass far less often than it did.
    std::mt19937 rng(64);
    int missed = 0, found = 0, articulation = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Lattice start;
        if (trial % 2 == 0) {
            start = test::randomShape(30, rng);
        } else {
            for (int x = 0; x < 5; ++x)
                for (int y = 0; y < 5; ++y)
                    for (int z = 0; z < 3; ++z)
                        if (rng() % 3 != 0) start.add({static_cast<int>(start.size()) + 1, {x, y, z}, {}, 0});
            if (!start.isConnected()) continue;
        }
        const Problem q = problemOf(start);
        const std::vector<char> art = articulationPoints(q.grid, q.cell_of);
        StepCheck check(q.grid);
        for (std::size_t c = 0; c < q.cell_of.size(); ++c) {
            const int cell = q.cell_of[c];
            const bool small = check.reconnectsAround(q.grid, cell), wide = check.joinsNear(q.grid, cell);
            EXPECT_FALSE(wide && art[c]) << "trial " << trial << " cube " << c;
            EXPECT_TRUE(!small || wide) << "trial " << trial << " cube " << c;
            EXPECT_EQ(check.leavesConnected(q.grid, cell, q.cell_of.size()), !art[c]) << "trial " << trial;
            articulation += art[c];
            if (!small && !art[c]) (wide ? found : missed) += 1;
        }
    }
    EXPECT_GE(articulation, 200) << "too few cubes that cannot go: the test says little";
    EXPECT_GE(found + missed, 200) << "too few ways round the 3x3x3 block misses";
    EXPECT_GT(found, 2 * missed) << found << " found, " << missed << " missed";
}

TEST(RerouteTrips, TwoCubesThatTradePlacesStayWhereTheyAre)
{
    // Cubes a and b (of one type, as every cube here) trade places: b steps away, a takes b's
    // cell, b takes a's. The same cells are filled at the end, so with their end cells swapped
    // neither needs to move: the whole plan goes.
    std::mt19937 rng(52);
    int cases = 0;
    for (int trial = 0; trial < 80 && cases < 6; ++trial) {
        const Lattice start = test::randomShape(12, rng);
        const Problem p = problemOf(start);
        const int n = static_cast<int>(start.size());
        const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
        const int b = static_cast<int>(rng() % static_cast<unsigned>(n));
        if (a == b) continue;
        Problem q = p;
        std::vector<Step> steps;
        auto travel = [&](int slot, int goal) { return tripOf(q, slot, goal, steps); };
        const int sa = p.cell_of[a], sb = p.cell_of[b];
        if (!travel(b, -1) || !travel(a, sb) || !travel(b, sa)) continue;
        ASSERT_TRUE(replayed(start, requestsOf(p, steps)).has_value()) << "trial " << trial;
        ++cases;
        PlanOptions o;
        Watch watch(o, n);
        std::vector<Step> shorter = steps;
        EXPECT_EQ(rerouteTrips(p, shorter, watch.cpu() + 10.0, watch, 1), static_cast<int>(steps.size()));
        EXPECT_TRUE(shorter.empty()) << "trial " << trial << ": " << shorter.size() << " of " << steps.size()
                                     << " maneuvers left";
    }
    EXPECT_GE(cases, 4);
}

TEST(RerouteTrips, ThreeCubesThatRotatePlacesStayWhereTheyAre)
{
    // Cubes a, b and c (of one type, as every cube here) rotate places: b steps away, a takes b's
    // cell, c takes a's, b comes back to c's. The same cells are filled at the end, so with the
    // end cells rotated (a to c's, c to b's, b to a's) no cube needs to move: the whole plan goes.
    // No swap of two gets there: with a and b or b and c swapped, each in one trip, each of the
    // two must leave its cell before the other arrives there; with a and c swapped, c still
    // goes to b's cell while b steps away and back.
    std::mt19937 rng(53);
    int cases = 0;
    for (int trial = 0; trial < 400 && cases < 16; ++trial) {
        const Lattice start = test::randomShape(12, rng);
        const Problem p = problemOf(start);
        const int n = static_cast<int>(start.size());
        const int a = static_cast<int>(rng() % static_cast<unsigned>(n));
        const int b = static_cast<int>(rng() % static_cast<unsigned>(n));
        const int c = static_cast<int>(rng() % static_cast<unsigned>(n));
        if (a == b || b == c || a == c) continue;
        Problem q = p;
        std::vector<Step> steps;
        auto travel = [&](int slot, int goal) { return tripOf(q, slot, goal, steps); };
        const int sa = p.cell_of[a], sb = p.cell_of[b], sc = p.cell_of[c];
        if (!travel(b, -1) || !travel(a, sb) || !travel(c, sa) || !travel(b, sc)) continue;
        ASSERT_TRUE(replayed(start, requestsOf(p, steps)).has_value()) << "trial " << trial;
        ++cases;
        PlanOptions o;
        Watch watch(o, n);
        std::vector<Step> shorter = steps;
        const int dropped = rerouteTrips(p, shorter, watch.cpu() + 10.0, watch, 1);
        EXPECT_EQ(dropped, static_cast<int>(steps.size() - shorter.size()));
        ASSERT_TRUE(replayed(start, requestsOf(p, shorter)).has_value()) << "trial " << trial;
        EXPECT_TRUE(shorter.empty()) << "trial " << trial << ": " << shorter.size() << " of " << steps.size()
                                     << " maneuvers left";
    }
    // Without rotations, 5 of these 16 plans kept 5 or 6 maneuvers.
    EXPECT_GE(cases, 12);
}

TEST(RerouteTrips, ShortensConstructivePlansAndTheyStillReplay)
{
    // The constructive plan (cubes parked off the target; swaps must keep the types), then whole
    // journeys re-planned: shorter in at least half of the cases.
    ShortenCount n;
    shortenRandomTypedPlans(
        45, 16,
        [](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            return rerouteTrips(p, steps, watch.cpu() + 10.0, watch, static_cast<unsigned>(trial));
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(n.shortened, n.cases / 2) << "re-planned journeys shortened only " << n.shortened << " of " << n.cases
                                        << " plans";
}

TEST(RerouteTrips, AFailedWaitIsNotTriedAgainWhileTheJourneyStaysAsItWas)
{
    // Waiting on another cell (a journey in two trips) is the pass's dearest try and seldom pays
    // once it has failed (JWST: 26.9 s of 152 for 18 successes). It is tried again only once the
    // cube's journey has changed: over all rounds every (cube, journey) pair is tried at most
    // once. Before, each round tried every cube with two trips or more again.
    ShortenCount n;
    int rounds = 0;
    long reparks = 0, distinct = 0;
    rerouteRandomTypedPlans(
        45, 16, 10.0,
        [&](const RerouteStats& stats, int trial) {
            EXPECT_EQ(stats.reparks, stats.distinct_reparks) << "trial " << trial;
            rounds = std::max(rounds, stats.rounds);
            reparks += stats.reparks;
            distinct += stats.distinct_reparks;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(rounds, 2) << "a single round cannot tell";
    EXPECT_GT(reparks, 0);
    EXPECT_GE(n.shortened, n.cases / 2);
}

TEST(RerouteTrips, StopsOnceItGainsSlowerThanItsStallRuleAsks)
{
    // With a stall rule the pass stops after the round in which, over the last window of
    // processor time, the plan got fewer maneuvers shorter a second than the rule asks (the time
    // goes to windows of trips re-planned, plan()). A rule no pass can meet (a window of nothing,
    // 10^9 maneuvers a second) stops it after its first round; one every pass meets (no gain
    // asked) leaves it to run while it finds something, as without a rule.
    // The rule is asked before each swap too, once the pass has found something and the swap
    // list has run a window: a rule no pass can meet then lets no swap through, one every pass
    // meets lets them all (with the rule asked only at a round's end, 205-209 swaps in all 8
    // passes came after a gain and a window of the list).
    ShortenCount stopped, unbounded;
    int longest = 0, stalls = 0;
    long passed = 0;
    for (const bool meetable : {false, true})
        shortenRandomTypedPlans(
            46, 40,
            [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
                RerouteStats stats;
                const int dropped = rerouteTrips(p, steps, watch.cpu() + 10.0, watch, static_cast<unsigned>(trial),
                                                 &stats, RerouteStall{1e-9, meetable ? 0 : 1e9});
                if (!meetable) {
                    EXPECT_EQ(stats.rounds, 1) << "trial " << trial;
                    EXPECT_EQ(stats.swaps_rule_passed, 0) << "trial " << trial;
                    stalls += stats.stalled;
                }
                EXPECT_FALSE(meetable && stats.stalled) << "trial " << trial;
                longest = std::max(longest, meetable ? stats.rounds : 0);
                if (meetable) passed += stats.swaps_rule_passed;
                return dropped;
            },
            meetable ? unbounded : stopped);
    EXPECT_GE(stopped.cases, 5);
    EXPECT_EQ(unbounded.cases, stopped.cases);
    EXPECT_GE(longest, 2) << "every pass ended after one round anyway: the test cannot tell";
    EXPECT_GT(stalls, 0);
    EXPECT_GT(passed, 0) << "the rule was never asked before a swap: the test cannot tell";
}

TEST(RerouteTrips, CubesSkippedWhileNothingNearChangedStillEndOnAPlanNoCubeShortens)
{
    // A cube whose journey got no cheaper is not tried again while no commit changed a cell near
    // it; a round that finds nothing with cubes skipped is followed by one that tries them all.
    // So the pass still ends on a plan where no cube's journey, or part of it, gets cheaper in one
    // trip (every shortcut a full round tries fails), and cubes were skipped on the way.
    ShortenCount n;
    long skipped = 0;
    int full = 0;
    shortenRandomTypedPlans(
        46, 40,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            RerouteStats stats;
            const int dropped = rerouteTrips(p, steps, watch.cpu() + 20.0, watch, static_cast<unsigned>(trial), &stats);
            skipped += stats.skipped;
            full += stats.last_round_full;
            EXPECT_TRUE(stats.last_round_full) << "trial " << trial;
            reroute::Rerouter r(p, watch, watch.cpu() + 20.0, steps);
            for (int s = 0; s < static_cast<int>(p.cell_of.size()); ++s) {
                const std::size_t k = r.tripsOf(s);
                for (std::size_t span = k; span >= 1; --span)
                    for (std::size_t i = 0; i + span <= k; ++i)
                        EXPECT_FALSE(r.shortcut(s, i, i + span)) << "trial " << trial << " cube " << s;
            }
            return dropped;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_EQ(full, n.cases);
    EXPECT_GT(skipped, 0) << "no cube was skipped: the test says nothing";
    EXPECT_GE(n.shortened, n.cases / 2);
}

TEST(RerouteTrips, AListWhoseHeadGainedIsBuiltAgainBeforeItsTail)
{
    // The pairs whose L1 travel falls come first in the list of swaps; once a swap among them has
    // made the plan cheaper, the list is built again from the new ends before the pairs whose
    // travel stays or grows are tried (on JWST those found a third as many shortenings per pair).
    ShortenCount n;
    long cuts = 0, tail = 0;
    rerouteRandomTypedPlans(
        51, 40, 20.0,
        [&](const RerouteStats& stats, int trial) {
            cuts += stats.head_cuts;
            tail += stats.tail_after_gain;
            EXPECT_TRUE(stats.last_round_full) << "trial " << trial;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GT(cuts, 0) << "no head gained: the test says nothing";
    EXPECT_EQ(tail, 0);
}

TEST(RerouteTrips, SwapsThatCannotGainOnTheirMoveBoundsComeLast)
{
    // A swap whose two new trips cost at least as much at their move bound as the two journeys do
    // now can gain only by what re-pathing the others gains (JWST: 0 of 753 did). The list of
    // pairs tries every other pair first: none is tried after such a one of the same list.
    ShortenCount n;
    long hopeless = 0, late = 0;
    rerouteRandomTypedPlans(
        49, 30, 10.0,
        [&](const RerouteStats& stats, int) {
            hopeless += stats.hopeless_swaps;
            late += stats.hopeless_swaps_first;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GT(hopeless, 20) << "too few such swaps: the test says nothing";
    EXPECT_EQ(late, 0);
    EXPECT_GE(n.shortened, n.cases / 2);
}

TEST(RerouteTrips, ReRoutedTripsSearchOnlyAsFarAsThePlanCanGain)
{
    // A trip of the others that the cubes taken out now block is re-pathed; one dearer than its
    // own moves by more than the plan can gain (what the trips taken out cost over the new trips'
    // move bound) cannot make the plan cheaper, so its search stops there. Every cube's whole
    // journey tried once in turn: the same journeys get cheaper, to the same plan, with fewer
    // cells searched (a search that finds no way round spreads over every cell it can reach).
    ShortenCount n;
    std::size_t capped = 0, uncapped = 0;
    int found = 0;
    shortenRandomTypedPlans(
        47, 40,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            reroute::Rerouter with(p, watch, watch.cpu() + 20.0, steps), without(p, watch, watch.cpu() + 20.0, steps);
            without.capRepairs(false);
            for (int s = 0; s < static_cast<int>(p.cell_of.size()); ++s) {
                const std::size_t k = with.tripsOf(s);
                if (k == 0 || without.tripsOf(s) != k) continue;
                const bool a = with.shortcut(s, 0, k), b = without.shortcut(s, 0, k);
                EXPECT_EQ(a, b) << "trial " << trial << " cube " << s;
                found += a;
            }
            EXPECT_EQ(with.steps().size(), without.steps().size()) << "trial " << trial;
            capped += with.expanded();
            uncapped += without.expanded();
            const int dropped = static_cast<int>(steps.size()) - static_cast<int>(with.steps().size());
            steps = with.steps();
            return dropped;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(found, 5);
    EXPECT_LT(capped * 10, uncapped * 9) << capped << " cells searched against " << uncapped;
}

// The same plan, step for step (cube, cells and move).
void expectSameSteps(const std::vector<Step>& x, const std::vector<Step>& y, int trial)
{
    EXPECT_EQ(x.size(), y.size()) << "trial " << trial;
    EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end(),
                           [](const Step& u, const Step& v) {
                               return u.slot == v.slot && u.from == v.from && u.to == v.to && u.move == v.move;
                           }))
        << "trial " << trial;
}

TEST(RerouteTrips, TripsFarFromTheCubesTakenOutAreTakenAsTheyAreToTheSamePlans)
{
    // A trip of the others whose moves start farther than two cells (where the move rules look)
    // from every cell the cubes taken out stand and stood on keeps every move; when the 3x3x3 block
    // round its cube shows a way round too, it holds without being replayed move by move. Every
    // cube's whole journey and swaps of pairs tried in turn, with that and without: the same
    // answers and the same plan, with fewer connectivity checks.
    ShortenCount n;
    std::size_t fast = 0, slow = 0;
    int found = 0;
    shortenRandomTypedPlans(
        48, 40,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            reroute::Rerouter with(p, watch, watch.cpu() + 20.0, steps), without(p, watch, watch.cpu() + 20.0, steps);
            without.skipFarTrips(false);
            const int cubes = static_cast<int>(p.cell_of.size());
            for (int s = 0; s < cubes; ++s) {
                const std::size_t k = with.tripsOf(s);
                EXPECT_EQ(without.tripsOf(s), k);
                if (k == 0 || without.tripsOf(s) != k) continue;
                const bool a = with.shortcut(s, 0, k), b = without.shortcut(s, 0, k);
                EXPECT_EQ(a, b) << "trial " << trial << " cube " << s;
                found += a;
            }
            for (int s = 0; s + 1 < cubes; s += 2) {
                const int t = s + 1;
                if (p.type_of[s] != p.type_of[t]) continue;
                const bool a = with.swap(s, t), b = without.swap(s, t);
                EXPECT_EQ(a, b) << "trial " << trial << " cubes " << s << ", " << t;
                found += a;
            }
            const std::vector<Step> x = with.steps(), y = without.steps();
            expectSameSteps(x, y, trial);
            fast += with.connectivityChecks();
            slow += without.connectivityChecks();
            const int dropped = static_cast<int>(steps.size()) - static_cast<int>(x.size());
            steps = x;
            return dropped;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(found, 5);
    EXPECT_LT(fast * 10, slow * 9) << fast << " connectivity checks against " << slow;
}

// Random typed plans re-planned by two Rerouters, `off` configured by `configure` to go without a
// shortcut of the journeys pass's: every span of every cube's journey, its waits on other cells
// and swaps of pairs tried in turn by both must give the same answers and the same plans. Returns
// the connectivity checks with and without the shortcut.
template <class Configure>
std::pair<std::size_t, std::size_t> samePlansWithAndWithout(unsigned seed, Configure configure)
{
    ShortenCount n;
    std::size_t fast = 0, slow = 0;
    int found = 0;
    shortenRandomTypedPlans(
        seed, 40,
        [&](const Problem& p, std::vector<Step>& steps, Watch& watch, int trial) {
            reroute::Rerouter on(p, watch, watch.cpu() + 20.0, steps), off(p, watch, watch.cpu() + 20.0, steps);
            configure(off);
            auto both = [&](auto&& call, const char* what, int s) {
                const bool a = call(on), b = call(off);
                EXPECT_EQ(a, b) << "trial " << trial << " " << what << " " << s;
                found += a;
                return a;
            };
            const int cubes = static_cast<int>(p.cell_of.size());
            for (int s = 0; s < cubes; ++s) {
                const std::size_t k = on.tripsOf(s);
                EXPECT_EQ(off.tripsOf(s), k);
                if (k == 0 || off.tripsOf(s) != k) continue;
                bool done = false;
                for (std::size_t span = k; span >= 1 && !done; --span)
                    for (std::size_t i = 0; i + span <= k && !done; ++i)
                        done = both([&](reroute::Rerouter& r) { return r.shortcut(s, i, i + span); }, "span", s);
                for (std::size_t span = k; span >= 2 && !done; --span)
                    for (std::size_t i = 0; i + span <= k && !done; ++i)
                        done = both([&](reroute::Rerouter& r) { return r.repark(s, i, i + span, reroute::kWaitCells); },
                                    "wait", s);
            }
            for (int s = 0; s + 1 < cubes; s += 2)
                if (p.type_of[s] == p.type_of[s + 1])
                    both([&](reroute::Rerouter& r) { return r.swap(s, s + 1); }, "swap", s);
            const std::vector<Step> x = on.steps(), y = off.steps();
            expectSameSteps(x, y, trial);
            fast += on.connectivityChecks();
            slow += off.connectivityChecks();
            const int dropped = static_cast<int>(steps.size()) - static_cast<int>(x.size());
            steps = x;
            return dropped;
        },
        n);
    EXPECT_GE(n.cases, 5);
    EXPECT_GE(found, 5);
    return {fast, slow};
}

TEST(RerouteTrips, OutcomesKeptForACubesSpansGiveTheSamePlans)
{
    // The spans of one cube's journey tried in turn see the other trips with the cube on the same
    // rest cells: what a trip does there (holds, is re-pathed, or has no way) is kept until the
    // next commit or the next cube. The same answers and plans, with fewer connectivity checks.
    const auto [fast, slow] = samePlansWithAndWithout(48, [](reroute::Rerouter& r) { r.keepOutcomes(false); });
    EXPECT_LT(fast * 10, slow * 9) << fast << " connectivity checks against " << slow;
}

TEST(RerouteTrips, LeadingPhasesCutAtATripWithNoWayGiveTheSamePlans)
{
    // Before the first new trip the cubes taken out stand where they started; a trip with no way
    // there closes every later point, so the trips after it are not asked. The same answers and
    // plans, with fewer connectivity checks.
    const auto [fast, slow] = samePlansWithAndWithout(48, [](reroute::Rerouter& r) { r.cutLeading(false); });
    EXPECT_LT(fast * 10, slow * 9) << fast << " connectivity checks against " << slow;
}

TEST(MonotoneQueue, TakesPairsInTheOrderOfTheBinaryHeap)
{
    // Random Dijkstra-like runs: each pair taken pushes a few no smaller than it (equal costs with
    // larger cells, equal pairs, far larger costs), from a few starting pairs; every pair taken
    // must be the one std::priority_queue with std::greater gives.
    std::mt19937 rng(99);
    MonotoneQueue q;
    std::size_t taken = 0, ties = 0;
    for (int run = 0; run < 200; ++run) {
        q.clear();
        std::priority_queue<std::pair<int, int>, std::vector<std::pair<int, int>>, std::greater<>> ref;
        const int starts = 1 + static_cast<int>(rng() % 5);
        for (int k = 0; k < starts; ++k) {
            const int cost = static_cast<int>(rng() % 1000), cell = static_cast<int>(rng() % 5000);
            q.push(cost, cell);
            ref.push({cost, cell});
        }
        const int most = 50 + static_cast<int>(rng() % 3000);
        for (int n = 0; !ref.empty() && n < most; ++n) {
            ASSERT_FALSE(q.empty());
            ASSERT_EQ(q.size(), ref.size());
            const std::pair<int, int> want = ref.top();
            ref.pop();
            ASSERT_EQ(q.take(), want) << "run " << run << " pair " << n;
            ++taken;
            const int pushes = static_cast<int>(rng() % 4);
            for (int k = 0; k < pushes; ++k) {
                const int kind = static_cast<int>(rng() % 4);
                std::pair<int, int> next{want.first + 256 + static_cast<int>(rng() % 200),
                                         static_cast<int>(rng() % (1 << 22))};
                if (kind == 0) next = {want.first, want.second + 1 + static_cast<int>(rng() % 100)};
                if (kind == 1) next = want;
                if (kind == 2) next.first += static_cast<int>(rng() % (1 << 20));
                ties += kind <= 1;
                q.push(next.first, next.second);
                ref.push(next);
            }
        }
        if (run % 2 == 0) // and drained to the end
            while (!ref.empty()) {
                ASSERT_EQ(q.take(), ref.top()) << "run " << run;
                ref.pop();
            }
    }
    EXPECT_GT(taken, 100'000u);
    EXPECT_GT(ties, 10'000u);
}

TEST(TripSearch, ReachesTheCellsADijkstraOverABinaryHeapReachesInItsOrderByItsWays)
{
    // TripSearch::run() over its radix heap against the same search over std::priority_queue
    // (reference_searches.h): the same cells settled in the same order at the same costs, and the
    // same trips to them (the plans must not change with the queue), with and without random
    // extra costs.
    std::mt19937 rng(515);
    std::size_t settled = 0;
    for (int trial = 0; trial < 6; ++trial) {
        const Lattice start = test::randomShape(150, rng);
        Problem p = problemFor(start, test::randomShape(150, rng));
        TripSearch search;
        test::ReferenceDijkstra reference;
        for (int k = 0; k < 30; ++k) {
            const int home = p.cell_of[static_cast<std::size_t>(rng() % p.cell_of.size())];
            const unsigned seed = static_cast<unsigned>(rng());
            const bool jitter = k % 2 == 1;
            std::mt19937 extraRef(seed), extra(seed);
            const std::vector<std::pair<int, int>> want =
                reference.run(p.grid, home, [&] { return jitter ? static_cast<int>(extraRef() % 128) : 0; });
            std::vector<std::pair<int, int>> got;
            search.run(
                p.grid, home,
                [&](int cell, int cost) {
                    got.emplace_back(cell, cost);
                    return false;
                },
                [&] { return jitter ? static_cast<int>(extra() % 128) : 0; });
            ASSERT_EQ(got, want) << "trial " << trial << " home " << home;
            for (const auto& [cell, cost] : got) {
                const std::vector<Step> trip = search.path(p.grid.at(home), cell);
                ASSERT_FALSE(trip.empty());
                EXPECT_EQ(trip.front().from, home);
                EXPECT_EQ(trip.back().to, cell);
                EXPECT_EQ(trip.back().from, reference.parent[static_cast<std::size_t>(cell)]);
            }
            settled += got.size();
        }
    }
    EXPECT_GT(settled, 20'000u);
}

TEST(TripSearch, TowardTakesTheCellsAndWaysOfTheAStarThatComputedItsEstimateAtEveryPop)
{
    // toward() tells a stale queue item by the cost it was pushed with, not by the estimate again:
    // as many cells taken from its queue, the same cost and the same way as the search it was
    // (reference_searches.h), also where maxCost cuts it short.
    std::mt19937 rng(616);
    int found = 0, notFound = 0;
    for (int trial = 0; trial < 6; ++trial) {
        const Lattice start = test::randomShape(150, rng);
        Problem p = problemFor(start, test::randomShape(150, rng));
        TripSearch search;
        test::ReferenceAStar reference;
        test::ReferenceDijkstra dijkstra;
        for (int k = 0; k < 60; ++k) {
            const int home = p.cell_of[static_cast<std::size_t>(rng() % p.cell_of.size())];
            // Mostly a cell the cube can reach, else any empty one (most of those it cannot).
            const std::vector<std::pair<int, int>> reach = dijkstra.run(p.grid, home, [] { return 0; });
            int goal = k % 4 != 0 && !reach.empty() ? reach[rng() % reach.size()].first : -1;
            while (goal < 0) {
                const int c = static_cast<int>(rng() % static_cast<unsigned>(p.grid.size()));
                if (p.grid.usable(c) && !p.grid.occupied(c)) goal = c;
            }
            const int maxCost = k % 3 == 0 ? static_cast<int>(rng() % 20) * kMoveCost : INT_MAX;
            bool want = false;
            const std::size_t expandedBefore = search.expanded();
            const std::vector<int> taken = reference.run(p.grid, home, goal, maxCost, want);
            ASSERT_EQ(search.toward(p.grid, home, goal, maxCost), want) << "trial " << trial << " trip " << k;
            EXPECT_EQ(search.expanded() - expandedBefore, taken.size()) << "trial " << trial << " trip " << k;
            if (!want) {
                ++notFound;
                continue;
            }
            ++found;
            EXPECT_EQ(search.cost(goal), reference.dist[static_cast<std::size_t>(goal)]);
            const std::vector<Step> trip = search.path(p.grid.at(home), goal);
            ASSERT_FALSE(trip.empty());
            for (const Step& st : trip) EXPECT_EQ(st.from, reference.parent[static_cast<std::size_t>(st.to)]);
        }
    }
    EXPECT_GT(found, 100);
    EXPECT_GT(notFound, 20);
}

TEST(TripSearch, TheSharperEstimateFindsTripsAsCheapWithFewerCells)
{
    // One traversal more where L1 is odd (only a traversal changes its parity) and ties to the cell
    // farther along: the A* still finds the cheapest trip (the costs of a Dijkstra over the same
    // moves), and takes fewer cells from its queue than with the move bound alone.
    std::mt19937 rng(4242);
    std::size_t sharp = 0, plain = 0;
    int trips = 0, goals = 0;
    for (int trial = 0; trial < 6; ++trial) {
        const Lattice start = test::randomShape(120, rng);
        Problem p = problemFor(start, test::randomShape(120, rng));
        TripSearch dijkstra, a, b;
        b.sharpEstimate(false);
        for (int k = 0; k < 40; ++k) {
            const int home = p.cell_of[static_cast<std::size_t>(rng() % p.cell_of.size())];
            std::vector<int> costs(static_cast<std::size_t>(p.grid.size()), -1);
            dijkstra.run(p.grid, home, [&](int cell, int cost) {
                costs[static_cast<std::size_t>(cell)] = cost;
                return false;
            });
            std::vector<int> reached;
            for (int c = 0; c < p.grid.size(); ++c)
                if (costs[static_cast<std::size_t>(c)] > 0) reached.push_back(c);
            if (reached.empty()) continue;
            // For the first homes, every cell reached, not one of them: the cheapest cost to each
            // (a traversal added where L1 is even finds some trips one traversal too dear).
            if (k < 8) {
                TripSearch every;
                for (int goal : reached) {
                    ASSERT_TRUE(every.toward(p.grid, home, goal));
                    ASSERT_EQ(every.cost(goal), costs[static_cast<std::size_t>(goal)]) << "trial " << trial;
                    ++goals;
                }
            }
            const int goal = reached[rng() % reached.size()];
            ASSERT_TRUE(a.toward(p.grid, home, goal));
            ASSERT_TRUE(b.toward(p.grid, home, goal));
            EXPECT_EQ(a.cost(goal), costs[static_cast<std::size_t>(goal)]);
            EXPECT_EQ(b.cost(goal), costs[static_cast<std::size_t>(goal)]);
            ++trips;
        }
        sharp += a.expanded();
        plain += b.expanded();
    }
    EXPECT_GE(trips, 100);
    EXPECT_GE(goals, 1000);
    EXPECT_LT(sharp * 10, plain * 9) << sharp << " cells against " << plain;
}

// The hollow of a 6 x 6 x 6 shell, 32 start cubes in it, and a tail of 11 outside through the
// shell at x = 0.
std::pair<std::vector<TargetCell>, Lattice> shellWithAFilledHollow()
{
    std::vector<TargetCell> target;
    for (int x = 0; x < 6; ++x)
        for (int y = 0; y < 6; ++y)
            for (int z = 0; z < 6; ++z)
                if (std::min({x, y, z}) == 0 || std::max({x, y, z}) == 5) target.push_back({{x, y, z}, 0});
    Lattice start;
    int id = 1;
    for (int x = 1; x < 5; ++x)
        for (int y = 1; y < 5; ++y)
            for (int z = 1; z < 3; ++z) start.add({id++, {x, y, z}, {}, 0}); // 32 in the hollow
    for (int x = -10; x <= 0; ++x) start.add({id++, {x, 2, 2}, {}, 0});      // through the shell at x = 0
    return {target, start};
}

TEST(ClearedShape, JoinsAPieceOutsideToTheLargestPieceInAHollow)
{
    // The largest piece of the start's cubes off the target fills the hollow of a 6 x 6 x 6 shell;
    // the rest, a tail outside, is joined to it through the shell. Nothing reaches the hollow
    // round the target, and the searches used to spread through the open space outside until
    // their bound of a million cells and give the shape up (a random 10,000-cube pair had such a
    // piece).
    const auto [target, start] = shellWithAFilledHollow();
    ASSERT_TRUE(start.isConnected());
    const std::vector<TargetCell> shape = clearedShape(start, target);
    ASSERT_EQ(shape.size(), start.size());
    Lattice l;
    int k = 1;
    for (const TargetCell& t : shape) l.add({k++, t.cell, {}, 0});
    EXPECT_TRUE(l.isConnected());
    for (const Cube& c : start.cubes())
        if (c.cell.x != 0) {
            EXPECT_NE(l.at(c.cell), nullptr) << "cubes off the target keep their cells";
        }
}

TEST(ClearedShape, HollowFreeHasNoCellInAHollowTheTargetEncloses)
{
    // The test above's start, the shape asked for hollow-free: the cubes in the hollow leave it
    // while the target is cleared (the build after closes the shell round them for good), so the
    // shape has no cell there, and the tail keeps its cells.
    const auto [target, start] = shellWithAFilledHollow();
    EXPECT_EQ(cubesInHollows(start, target), 32);
    const std::vector<TargetCell> shape = clearedShape(start, target, {}, true);
    ASSERT_EQ(shape.size(), start.size());
    std::set<Vec3i> onTarget;
    for (const TargetCell& t : target) onTarget.insert(t.cell);
    Lattice l;
    int k = 1;
    for (const TargetCell& t : shape) {
        l.add({k++, t.cell, {}, 0});
        EXPECT_FALSE(onTarget.contains(t.cell)) << toString(t.cell) << " is on the target";
        const bool inHollow =
            std::min({t.cell.x, t.cell.y, t.cell.z}) >= 1 && std::max({t.cell.x, t.cell.y, t.cell.z}) <= 4;
        EXPECT_FALSE(inHollow) << toString(t.cell) << " is in the hollow";
    }
    EXPECT_TRUE(l.isConnected());
    EXPECT_EQ(cubesInHollows(l, target), 0);
    for (int x = -10; x < 0; ++x) EXPECT_NE(l.at({x, 2, 2}), nullptr) << "the tail keeps its cells";
}

TEST(ClearedShape, JoinsStartCubesInHollowsTheTargetEnclosesThroughItsShell)
{
    // Test problems with the held-out problem's traits: ten types, hollows inside the target
    // with start cubes in them. The cleared shape (where the cubes go before the target is
    // built) must still be formed: connected, as many cells as cubes, the hollow pieces joined
    // through a few target cells. It used to be given up for such problems.
    std::mt19937 rng(2026);
    for (int k = 0; k < 4; ++k) {
        const test::HollowProblem hp = test::hollowProblem(7, 3, 10, rng);
        SCOPED_TRACE("problem " + std::to_string(k));
        ASSERT_FALSE(hp.hollow.empty());
        EXPECT_EQ(hp.start.size(), hp.target.size());
        EXPECT_TRUE(hp.start.isConnected());
        std::map<int, int> balance;
        for (const Cube& c : hp.start.cubes()) ++balance[c.type];
        for (const TargetCell& t : hp.target) --balance[t.type];
        EXPECT_EQ(balance.size(), 10u);
        for (const auto& [type, diff] : balance) EXPECT_EQ(diff, 0) << "type " << type;
        std::set<Vec3i> onTarget, hollow(hp.hollow.begin(), hp.hollow.end());
        for (const TargetCell& t : hp.target) onTarget.insert(t.cell);
        int inHollows = 0;
        for (const Cube& c : hp.start.cubes()) inHollows += hollow.contains(c.cell);
        EXPECT_GT(inHollows, 0);

        const std::vector<TargetCell> shape = clearedShape(hp.start, hp.target);
        ASSERT_EQ(shape.size(), hp.start.size());
        Lattice l;
        int id = 1, shell = 0;
        for (const TargetCell& t : shape) {
            l.add({id++, t.cell, {}, 0});
            shell += onTarget.contains(t.cell);
        }
        EXPECT_TRUE(l.isConnected());
        EXPECT_GT(shell, 0) << "the hollows are joined through the target's shell";
        for (const Cube& c : hp.start.cubes())
            if (hollow.contains(c.cell)) {
                EXPECT_NE(l.at(c.cell), nullptr) << "a start cube in a hollow keeps its cell";
            }
    }
}

TEST(ClearedShape, HullProblemsHaveTheHeldOutTraitsAndASparseStart)
{
    // The hull problems (plan_check.h) stand for the held-out problem in the benchmarks: their
    // traits are checked here, and that the cleared shape is formed for them.
    std::mt19937 rng(7);
    for (int k = 0; k < 3; ++k) {
        const test::HollowProblem hp = test::hullProblem(10, rng);
        SCOPED_TRACE("problem " + std::to_string(k));
        const int n = static_cast<int>(hp.start.size());
        ASSERT_EQ(n, static_cast<int>(hp.target.size()));
        EXPECT_GT(n, 1'000);
        EXPECT_LT(n, 3'000);
        EXPECT_TRUE(hp.start.isConnected());
        Lattice target;
        std::set<Vec3i> onTarget;
        std::map<int, int> balance;
        for (const TargetCell& t : hp.target) {
            target.add({static_cast<int>(target.size()) + 1, t.cell, {}, 0});
            onTarget.insert(t.cell);
            --balance[t.type];
        }
        EXPECT_TRUE(target.isConnected());
        for (const Cube& c : hp.start.cubes()) ++balance[c.type];
        EXPECT_EQ(balance.size(), 10u);
        for (const auto& [type, diff] : balance) EXPECT_EQ(diff, 0) << "type " << type;
        // Nearly a tree: face contacts per cube as in ISS's and JWST's starts (1.07, 1.10).
        int contacts = 0;
        for (const Cube& c : hp.start.cubes())
            for (const Vec3i& d : kFaceDirections) contacts += hp.start.at(c.cell + d) != nullptr;
        EXPECT_GT(contacts / 2.0 / n, 1.0);
        EXPECT_LT(contacts / 2.0 / n, 1.25);
        // The hollows are enclosed: no way from them to the outside over cells off the target.
        ASSERT_FALSE(hp.hollow.empty());
        const std::set<Vec3i> hollow(hp.hollow.begin(), hp.hollow.end());
        Vec3i lo = hp.target.front().cell, hi = lo;
        for (const TargetCell& t : hp.target)
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], t.cell[a] - 1);
                hi[a] = std::max(hi[a], t.cell[a] + 1);
            }
        std::set<Vec3i> outside{lo};
        std::vector<Vec3i> queue{lo};
        while (!queue.empty()) {
            const Vec3i c = queue.back();
            queue.pop_back();
            for (const Vec3i& d : kFaceDirections) {
                const Vec3i m = c + d;
                bool inBox = true;
                for (int a = 0; a < 3; ++a) inBox &= m[a] >= lo[a] && m[a] <= hi[a];
                if (inBox && !onTarget.contains(m) && outside.insert(m).second) queue.push_back(m);
            }
        }
        int inHollows = 0;
        for (const Vec3i& c : hp.hollow) {
            EXPECT_FALSE(onTarget.contains(c));
            EXPECT_FALSE(outside.contains(c)) << "hollow cell " << toString(c) << " is open to the outside";
        }
        for (const Cube& c : hp.start.cubes()) inHollows += hollow.contains(c.cell);
        EXPECT_GT(inHollows, 0);
        EXPECT_EQ(clearedShape(hp.start, hp.target).size(), hp.start.size());
    }
}

// A solid block of `size` whose target is all of it, less a winding one-cell tunnel of target
// cells from `mouth` (on its top face) along `walk`; the tunnel's cubes wait in a row on the top
// face.
std::pair<Lattice, Lattice> tunnelCase(Vec3i size, Vec3i mouth, const std::vector<Vec3i>& walk)
{
    std::set<Vec3i> tunnel{mouth};
    Vec3i at = mouth;
    for (const Vec3i& d : walk) tunnel.insert(at = at + d);
    Lattice start, shape;
    for (int z = 0; z < size.z; ++z)
        for (int y = 0; y < size.y; ++y)
            for (int x = 0; x < size.x; ++x) {
                const Vec3i c{x, y, z};
                shape.add({static_cast<int>(shape.size()) + 1, c, {}, 0});
                if (!tunnel.contains(c)) start.add({static_cast<int>(start.size()) + 1, c, {}, 0});
            }
    for (int k = 0; k < static_cast<int>(tunnel.size()); ++k)
        start.add({static_cast<int>(start.size()) + 1, {k % size.x, k / size.x, size.z}, {}, 0});
    return {start, shape};
}

TEST(Constructive, AWindingTunnelIsDugOpenTheWayTakingTheTargetApartReachesIt)
{
    // A one-cell tunnel winding down through a solid block, 9 or 13 cells, its cubes outside: in a
    // one-cell tunnel no cube can move (a move needs an empty cell beside the mover), so it fills
    // only when cubes round it come out. Random 10,000-cube pairs ended with such tunnels (8-18
    // cells) that neither the pocket search nor the relay took, and the loosenings of every pocket
    // at once churned. Before: one attempt placed none of the tunnel's cells in either build order
    // (digs, trenches and loosenings all ran; the plan was cut back to nothing). Now the tunnel is
    // dug open by the cells the target's taking apart would take out before it, and rebuilt in the
    // reverse order: one attempt completes, without a loosening.
    const Vec3i down{0, 0, -1}, east{1, 0, 0}, west{-1, 0, 0}, north{0, 1, 0};
    const std::vector<std::vector<Vec3i>> walks = {
        {down, east, down, north, down, east, down, north},
        {down, down, east, east, down, north, down, north, east, down, west, west},
    };
    for (std::size_t w = 0; w < walks.size(); ++w) {
        const auto [start, shape] = tunnelCase({10, 10, 8}, {3, 3, 7}, walks[w]);
        for (int order : {0, 7}) {
            ConstructiveSettings s;
            s.order = order;
            s.depth_weight = 1;
            s.keep_placed = order == 7;
            s.deadline_cpu_s = 30; // a few seconds; only a stuck attempt would get near this
            s.dig_pockets = true;  // as plan() sets it above 5,000 cubes
            ConstructiveStats stats;
            s.stats = &stats;
            EXPECT_EQ(placedByOneAttempt(start, shape, s), static_cast<int>(start.size()))
                << "walk " << w << ", order " << order;
            EXPECT_GT(stats.pocket_digs, 0) << "walk " << w << ", order " << order;
            EXPECT_EQ(stats.loosenings, 0) << "walk " << w << ", order " << order;
        }
    }
}

} // namespace
} // namespace evmc::core::planner_detail
