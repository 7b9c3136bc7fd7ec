// Planning time and maneuver counts. Counters: maneuvers, per_n2 (maneuvers / n^2), placed (cubes
// on the target at the end, out of n), solved (1 when the plan reaches the target), and for SpOC-3
// the score. The baseline (BM_Baseline) is one connectivity query per cube on the same start.
#include "../planner/plan_check.h"
#include "../planner/reference_searches.h"

#include "evmc/planner/planner.h"
#include "evmc/planner/spoc3.h"
#include "planner_grid.h"
#include "planner_trips.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

namespace {

using namespace evmc::core;

using test::loadShape;
using test::randomShape;

Lattice shape(const char* name) { return loadShape(std::string("resources/shapes/") + name + ".json"); }

void report(benchmark::State& state, const PlanResult& r, int n)
{
    state.counters["maneuvers"] = static_cast<double>(r.steps.size());
    state.counters["per_n2"] = static_cast<double>(r.steps.size()) / (static_cast<double>(n) * n);
    state.counters["placed"] = r.matched;
    state.counters["solved"] = r.reached() ? 1 : 0;
    state.counters["traversals"] = r.traversals;
}

void BM_Baseline(benchmark::State& state)
{
    std::mt19937 rng(static_cast<unsigned>(state.range(0)));
    const Lattice a = randomShape(static_cast<int>(state.range(0)), rng);
    for (auto _ : state) {
        int n = 0;
        Lattice l = a; // fresh, so the articulation points are recomputed
        for (const Cube& c : l.cubes()) n += l.staysConnectedWithout(c.id);
        benchmark::DoNotOptimize(n);
    }
}
BENCHMARK(BM_Baseline)->Arg(100)->Arg(500)->Arg(1000)->Unit(benchmark::kMillisecond);

// The one-cube Dijkstra of the constructive method and the beam search (TripSearch::run()), over
// every cell a cube of a random 1,000-cube shape can reach with the others in place, from 50 of
// its cubes (the same each run). The baseline is the same search over std::priority_queue
// (reference_searches.h), which TripSearch::run() was until session 22 and whose order it keeps.
struct SearchCase {
    std::unique_ptr<evmc::core::planner_detail::Grid> grid;
    std::vector<int> homes;
};
SearchCase& searchCase()
{
    static SearchCase built = [] {
        SearchCase out;
        std::mt19937 rng(1000);
        const Lattice l = randomShape(1000, rng);
        std::vector<Vec3i> cells;
        for (const Cube& c : l.cubes()) cells.push_back(c.cell);
        out.grid = std::make_unique<evmc::core::planner_detail::Grid>(cells, 3);
        for (std::size_t s = 0; s < cells.size(); ++s) out.grid->set(out.grid->index(cells[s]), static_cast<int>(s));
        for (int k = 0; k < 50; ++k) out.homes.push_back(out.grid->index(cells[rng() % cells.size()]));
        return out;
    }();
    return built;
}

void BM_Baseline_SearchOverABinaryHeap(benchmark::State& state)
{
    SearchCase& sc = searchCase();
    evmc::core::test::ReferenceDijkstra reference;
    std::size_t settled = 0;
    for (auto _ : state)
        for (int home : sc.homes) settled += reference.run(*sc.grid, home, [] { return 0; }).size();
    state.counters["cells_settled"] = static_cast<double>(settled) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Baseline_SearchOverABinaryHeap)->Unit(benchmark::kMillisecond);

void BM_TripSearchRun(benchmark::State& state)
{
    SearchCase& sc = searchCase();
    evmc::core::planner_detail::TripSearch search;
    std::size_t settled = 0;
    for (auto _ : state)
        for (int home : sc.homes) {
            std::vector<std::pair<int, int>> cells; // as the baseline returns them
            search.run(*sc.grid, home, [&](int cell, int cost) {
                cells.emplace_back(cell, cost);
                return false;
            });
            settled += cells.size();
        }
    state.counters["cells_settled"] = static_cast<double>(settled) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TripSearchRun)->Unit(benchmark::kMillisecond);

// toward(), the A* of the shortening's re-planned trips, from those 50 cubes to 20 cells each
// can reach (the same each run); the baseline computes the estimate again at every pop, as toward() did
// until session 22.
const std::vector<std::pair<int, int>>& towardCases()
{
    static const std::vector<std::pair<int, int>> built = [] {
        SearchCase& sc = searchCase();
        std::mt19937 rng(2000);
        std::vector<std::pair<int, int>> out;
        evmc::core::test::ReferenceDijkstra reach;
        for (int home : sc.homes) {
            const std::vector<std::pair<int, int>> cells = reach.run(*sc.grid, home, [] { return 0; });
            for (int k = 0; k < 20 && !cells.empty(); ++k) out.emplace_back(home, cells[rng() % cells.size()].first);
        }
        return out;
    }();
    return built;
}

void BM_Baseline_TowardEstimateAtEveryPop(benchmark::State& state)
{
    SearchCase& sc = searchCase();
    const std::vector<std::pair<int, int>>& cases = towardCases();
    evmc::core::test::ReferenceAStar reference;
    std::size_t expanded = 0;
    for (auto _ : state)
        for (const auto& [home, goal] : cases) {
            bool found = false;
            expanded += reference.run(*sc.grid, home, goal, INT_MAX, found).size();
        }
    state.counters["cells_expanded"] = static_cast<double>(expanded) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Baseline_TowardEstimateAtEveryPop)->Unit(benchmark::kMillisecond);

void BM_Toward(benchmark::State& state)
{
    SearchCase& sc = searchCase();
    const std::vector<std::pair<int, int>>& cases = towardCases();
    evmc::core::planner_detail::TripSearch search;
    for (auto _ : state)
        for (const auto& [home, goal] : cases) benchmark::DoNotOptimize(search.toward(*sc.grid, home, goal));
    state.counters["cells_expanded"] = static_cast<double>(search.expanded()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Toward)->Unit(benchmark::kMillisecond);

void BM_Paper(benchmark::State& state)
{
    const char* pairs[][2] = {{"chair", "table"}, {"table", "couch"}};
    const auto& p = pairs[state.range(0)];
    const Lattice a = shape(p[0]), b = shape(p[1]);
    PlanOptions o;
    o.anywhere = state.range(1) != 0;
    PlanResult r;
    for (auto _ : state) r = plan(a, targetFromLattice(b), o);
    state.SetLabel(std::string(p[0]) + " to " + p[1] + (o.anywhere ? " anywhere" : " in place"));
    report(state, r, 19);
}
BENCHMARK(BM_Paper)
    ->Args({0, 0})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Random(benchmark::State& state)
{
    // Ten random pairs per size, placed where they stand (both grown from the origin); pair k of
    // size n from seed 1000 n + k, each printed (placed, maneuvers against the lower bound,
    // processor and wall time), so a failing seed can be planned again on its own.
    // EVMC_RANDOM_PAIRS=K runs K pairs only (10,000-cube pairs take up to 10 minutes each), from
    // pair EVMC_RANDOM_FIRST on (0 unless set), so one failing pair can be planned on its own.
    const int n = static_cast<int>(state.range(0));
    const char* firstEnv = std::getenv("EVMC_RANDOM_FIRST");
    const int firstPair = firstEnv ? std::clamp(std::atoi(firstEnv), 0, 9) : 0;
    const char* pairsEnv = std::getenv("EVMC_RANDOM_PAIRS");
    const int pairCount = pairsEnv ? std::clamp(std::atoi(pairsEnv), 1, 10 - firstPair) : 10 - firstPair;
    std::vector<std::pair<Lattice, Lattice>> pairs;
    for (int k = 0; k < pairCount; ++k) {
        std::mt19937 rng(static_cast<unsigned>(1000 * n + firstPair + k));
        Lattice a = randomShape(n, rng);
        pairs.emplace_back(std::move(a), randomShape(n, rng));
    }
    PlanOptions o;
    o.search_max_cubes = 0;
    // The targets: 500 and 1,000 cubes complete within 60 s of processor time, 10,000 within 10 minutes.
    o.time_s = n >= 10000 ? 600 : n >= 500 ? 60 : 20;
    if (const char* t = std::getenv("EVMC_RANDOM_TIME_S")) o.time_s = std::max(1.0, std::atof(t)); // on demand
    double steps = 0, solved = 0, placed = 0, cpu = 0, first = 0, bounds = 0, overrun = 0;
    for (auto _ : state) {
        steps = solved = placed = cpu = first = bounds = overrun = 0;
        for (int k = 0; k < pairCount; ++k) {
            const auto& [a, b] = pairs[static_cast<std::size_t>(k)];
            const PlanResult r = plan(a, targetFromLattice(b), o);
            const long long bound = maneuverLowerBound(a, r.placed_target, false);
            std::printf("n=%d seed=%d: %s, %d of %d placed, %zu maneuvers (lower bound %lld), first complete plan "
                        "%d at %.1f s, %.1f s processor time, %.1f s wall clock\n",
                        n, 1000 * n + firstPair + k, planStatusName(r.status), r.matched, r.total, r.steps.size(),
                        bound, r.first_plan, r.first_plan_s, r.processor_s, r.elapsed_s);
            if (!r.reached() && *r.message.text) std::printf("  %s\n", r.message.format().c_str());
            std::fflush(stdout);
            cpu += r.processor_s;
            overrun = std::max(overrun, r.processor_s - o.time_s);
            first += r.first_plan_s;
            steps += static_cast<double>(r.steps.size());
            solved += r.reached();
            placed += r.matched;
            bounds += static_cast<double>(bound);
        }
    }
    // Per cube, so the growth with n is visible: maneuvers and processor seconds (the budget's clock).
    state.counters["maneuvers_per_cube"] = steps / pairCount / n;
    state.counters["cpu_s_per_cube"] = cpu / pairCount / n;
    state.counters["mean_maneuvers"] = steps / pairCount;
    state.counters["over_bound"] = bounds > 0 ? steps / bounds : 0;
    state.counters["first_complete_cpu_s"] = first / pairCount; // mean over the pairs that completed and the others (0)
    state.counters["per_n2"] = steps / pairCount / (static_cast<double>(n) * n);
    state.counters["solved"] = solved;
    state.counters["pairs"] = pairCount;
    state.counters["mean_placed"] = placed / pairCount;
    // The budget is the whole processor time: the most any pair took beyond it (the final replay
    // by core's rules comes after the planning deadline).
    state.counters["max_overrun_s"] = overrun;
}
BENCHMARK(BM_Random)->Arg(19)->Arg(100)->Arg(500)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

// A held-out-like problem planned as `evmc plan --spoc3` would: the default budget, a cap of 30
// maneuvers a cube.
void planHeldOutLike(benchmark::State& state, const test::HollowProblem& hp)
{
    // EVMC_PROBLEM_DIR=DIR writes the problem as SpOC-3's initial.csv and target.csv there, for
    // `evmc plan --spoc3 DIR --cap 30n` (and tools/spoc3_eval.py), and plans nothing.
    if (const char* dir = std::getenv("EVMC_PROBLEM_DIR")) {
        auto write = [&](const char* name, auto&& rows) {
            std::FILE* f = std::fopen((std::string(dir) + "/" + name).c_str(), "w");
            if (!f) {
                state.SkipWithError("cannot write the problem");
                return;
            }
            std::fprintf(f, "index,x,y,z,type\n");
            rows(f);
            std::fclose(f);
        };
        write("initial.csv", [&](std::FILE* f) {
            int i = 0;
            for (const Cube& c : hp.start.cubes())
                std::fprintf(f, "%d,%d,%d,%d,%d\n", i++, c.cell.x, c.cell.y, c.cell.z, c.type);
        });
        write("target.csv", [&](std::FILE* f) {
            int i = 0;
            for (const TargetCell& t : hp.target)
                std::fprintf(f, "%d,%d,%d,%d,%d\n", i++, t.cell.x, t.cell.y, t.cell.z, t.type);
        });
        for (auto _ : state) {}
        return;
    }
    PlanOptions o;
    o.use_types = true;
    o.time_s = 240;
    o.move_cap = 30 * static_cast<int>(hp.start.size());
    PlanResult r;
    for (auto _ : state) r = plan(hp.start, hp.target, o);
    const int n = static_cast<int>(hp.start.size());
    report(state, r, n);
    state.counters["hollow_cells"] = static_cast<double>(hp.hollow.size());
    state.counters["lower_bound"] = static_cast<double>(maneuverLowerBound(hp.start, r.placed_target, true));
    // Where the plan ends the cubes, at the same bound: above lower_bound by what the choice of
    // cells costs; the plan's maneuvers above it are its ways.
    state.counters["end_cells_bound"] = static_cast<double>(endCellsLowerBound(hp.start, r.final));
    state.counters["first_plan"] = r.first_plan;
    state.counters["first_plan_cpu_s"] = r.first_plan_s;
    state.counters["maneuvers_per_cube"] = static_cast<double>(r.steps.size()) / n;
    state.counters["cpu_s"] = r.processor_s;
    state.counters["wall_s"] = r.elapsed_s;
    state.SetLabel(r.method);
}

void BM_Hollow(benchmark::State& state)
{
    // Test problems with the held-out SpOC-3 problem's traits (tests/planner/plan_check.h): ten
    // types, a solid target box of side 14 (about 2,700 cubes) with 16 small hollows, start cubes
    // inside them; seeds 1..3 by the argument.
    std::mt19937 rng(static_cast<unsigned>(state.range(0)));
    planHeldOutLike(state, test::hollowProblem(14, 16, 10, rng));
}
BENCHMARK(BM_Hollow)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Hull(benchmark::State& state)
{
    // The held-out problem's traits on shapes nearer SpOC-3's public problems (plan_check.h): a
    // hull with rooms and parts on it, about 1,500 cubes, types in unequal shares, a sparse start
    // round the target; seeds 1..3 by the argument.
    std::mt19937 rng(static_cast<unsigned>(state.range(0)));
    planHeldOutLike(state, test::hullProblem(10, rng));
}
BENCHMARK(BM_Hull)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Spoc3(benchmark::State& state)
{
    const char* names[] = {"ISS", "JWST"};
    const Spoc3Load load = loadSpoc3(std::string("/work/shared/benchmarks/spoc3/") + names[state.range(0)]);
    if (!load.problem) {
        state.SkipWithError("no SpOC-3 data");
        return;
    }
    const Spoc3Problem& p = *load.problem;
    PlanOptions o;
    o.use_types = true;
    o.move_cap = p.command_cap;
    o.time_s = 240; // as `evmc plan --spoc3` gives it
    PlanResult r;
    for (auto _ : state) r = plan(p.initial, p.target, o);
    state.SetLabel(p.name);
    report(state, r, static_cast<int>(p.initial.size()));
    state.counters["lower_bound"] = static_cast<double>(maneuverLowerBound(p.initial, r.placed_target, true));
    // Where the plan ends the cubes, at the same bound: above lower_bound by what the choice of
    // cells costs; the plan's maneuvers above it are its ways.
    state.counters["end_cells_bound"] = static_cast<double>(endCellsLowerBound(p.initial, r.final));
    state.counters["score"] =
        spoc3Score(r.matched, r.total, static_cast<int>(r.steps.size()), p.command_cap, p.fitness_offset);
}
BENCHMARK(BM_Spoc3)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
