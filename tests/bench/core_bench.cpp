// Maneuver checks on a 1,000-cube lattice (goal: at least one million checks per second), against a
// baseline in the same run: the straightforward resolver (std::set occupancy, a breadth-first
// connectivity search per check). Read the ratio of items_per_second. BM_ReplayWalk applies every
// legal maneuver, as a replay of a plan does: each check of whether the others stay connected is
// asked in a configuration of its own, at 1,000 and 10,000 cubes.
#include "evmc/core/maneuver.h"

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <set>
#include <vector>

using namespace evmc::core;

namespace {

Lattice blob(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    Lattice l;
    l.add({1, {0, 0, 0}, {}, 0});
    while (static_cast<int>(l.size()) < n) {
        const Cube& from = l.cubes()[rng() % l.size()];
        const Vec3i cell = from.cell + kFaceDirections[rng() % 6];
        if (!l.occupied(cell))
            l.add({static_cast<int>(l.size()) + 1, cell, Orientation::fromIndex(static_cast<int>(rng() % 24)), 0});
    }
    return l;
}

std::vector<ManeuverRequest> requests(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::vector<ManeuverRequest> out(4096);
    for (auto& r : out) {
        r.cube_id = 1 + static_cast<int>(rng() % n);
        r.axis = axisFromIndex(static_cast<int>(rng() % 3));
        r.direction = rng() % 2 ? Direction::CW : Direction::CCW;
    }
    return out;
}

// The baseline: same rules, plain containers, connectivity by search every time.
struct NaiveResolver {
    std::set<std::array<int, 3>> cells;
    std::vector<Vec3i> cubeCell; // by ID

    explicit NaiveResolver(const Lattice& l) : cubeCell(l.size() + 1)
    {
        for (const Cube& c : l.cubes()) {
            cells.insert({c.cell.x, c.cell.y, c.cell.z});
            cubeCell[c.id] = c.cell;
        }
    }
    bool occ(const Vec3i& v) const { return cells.count({v.x, v.y, v.z}) != 0; }
    bool connectedWithout(const Vec3i& skip) const
    {
        std::set<std::array<int, 3>> seen;
        std::vector<std::array<int, 3>> todo;
        for (const auto& c : cells)
            if (c != std::array<int, 3>{skip.x, skip.y, skip.z}) {
                todo.push_back(c);
                seen.insert(c);
                break;
            }
        while (!todo.empty()) {
            auto p = todo.back();
            todo.pop_back();
            for (int k = 0; k < 3; ++k)
                for (int s : {1, -1}) {
                    auto q = p;
                    q[k] += s;
                    if (q != std::array<int, 3>{skip.x, skip.y, skip.z} && cells.count(q) && seen.insert(q).second)
                        todo.push_back(q);
                }
        }
        return seen.size() + 1 == cells.size();
    }
    bool legal(const ManeuverRequest& r) const
    {
        const Vec3i c = cubeCell[r.cube_id];
        for (const Vec3i& i : inPlaneDirections(r.axis)) {
            if (!occ(c + i)) continue;
            const Vec3i j = motionDirection(r.axis, r.direction, i);
            bool ok;
            if (occ(c + i + j))
                ok = !occ(c + j) && !occ(c - i) && !occ(c - i + j);
            else
                ok = !occ(c + i + j) && !occ(c + j) && !occ(c + j * 2) && !occ(c + i + j * 2) && !occ(c - i) &&
                     !occ(c - i + j);
            if (ok) return connectedWithout(c);
        }
        return false;
    }
};

constexpr int kCubes = 1000;

void BM_Baseline_NaiveResolve(benchmark::State& state)
{
    const Lattice l = blob(kCubes, 1);
    const auto reqs = requests(kCubes, 2);
    NaiveResolver naive(l);
    std::size_t k = 0;
    int legal = 0;
    for (auto _ : state) {
        legal += naive.legal(reqs[k++ & 4095]);
        benchmark::DoNotOptimize(legal);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Baseline_NaiveResolve);

void BM_Resolve(benchmark::State& state)
{
    const Lattice l = blob(kCubes, 1);
    const auto reqs = requests(kCubes, 2);
    std::size_t k = 0;
    int legal = 0;
    for (auto _ : state) {
        legal += resolve(l, reqs[k++ & 4095]).ok();
        benchmark::DoNotOptimize(legal);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Resolve);

// Each legal maneuver is applied and undone, so the connectivity cache is invalidated as in a
// planner's search.
void BM_ResolveApplyUndo(benchmark::State& state)
{
    Lattice l = blob(kCubes, 1);
    const auto reqs = requests(kCubes, 2);
    std::size_t k = 0;
    for (auto _ : state) {
        const Resolution r = resolve(l, reqs[k++ & 4095]);
        if (r.ok()) {
            const Cube before = *l.find(r.maneuver->cube_id);
            apply(l, *r.maneuver);
            l.place(before.id, before.cell, before.orientation);
        }
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ResolveApplyUndo);

// A walk of 2,000 legal maneuvers on a blob (found once, before the timing), replayed from the
// start: a new configuration for every check, as in a replay of a plan. Items: maneuvers.
std::vector<ManeuverRequest> legalWalk(Lattice l, int steps, unsigned seed)
{
    std::mt19937 rng(seed);
    std::vector<ManeuverRequest> out;
    const int n = static_cast<int>(l.size());
    while (static_cast<int>(out.size()) < steps) {
        ManeuverRequest q;
        q.cube_id = 1 + static_cast<int>(rng() % static_cast<unsigned>(n));
        q.axis = axisFromIndex(static_cast<int>(rng() % 3));
        q.direction = rng() % 2 ? Direction::CW : Direction::CCW;
        const Resolution r = resolve(l, q);
        if (!r.ok()) continue;
        apply(l, *r.maneuver);
        out.push_back(q);
    }
    return out;
}

void BM_ReplayWalk(benchmark::State& state)
{
    const Lattice start = blob(static_cast<int>(state.range(0)), 1);
    const std::vector<ManeuverRequest> walk = legalWalk(start, 2000, 3);
    for (auto _ : state) {
        state.PauseTiming();
        Lattice l = start;
        state.ResumeTiming();
        for (const ManeuverRequest& q : walk) apply(l, *resolve(l, q).maneuver);
        benchmark::DoNotOptimize(l);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<long>(walk.size()));
}
BENCHMARK(BM_ReplayWalk)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
