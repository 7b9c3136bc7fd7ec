// Physics preview speed. Each benchmark simulates one pivot (launch to the end of its schedule) at
// the end of a row of cubes, so only the size of the world changes; the 2-cube pivot is the
// baseline measured in the same run. Counters: sim_s (simulated seconds per iteration) and
// realtime_factor (simulated seconds per wall-clock second; > 1 is faster than real time).
// BM_ChairToTable runs resources/scripts/chair-to-table.json (19 cubes, every maneuver, microgravity);
// BM_ChairScript a generated 19-cube script on the paper's chair.
#include "evmc/core/maneuver.h"
#include "evmc/core/script.h"
#include "evmc/preview/script_sim.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace evmc;

namespace {

const preview::ForceLaw& law()
{
    static const preview::ForceLaw l = preview::paperForceLaw();
    return l;
}

// n cubes in a square-ish slab in the XY plane; cube 1 sits at the slab's corner and pivots.
core::Script slab(int n)
{
    core::Script s;
    s.name = "slab";
    const int side = std::max(2, static_cast<int>(std::ceil(std::sqrt(double(n)))));
    int id = 1;
    for (int k = 0; k < n; ++k) s.cubes.push_back({id++, {k % side, k / side, 0}, core::Orientation{}, 0});
    // Cube 1 at (0,0,0) pivots about Z onto its +x neighbour's -y face... pick a legal request.
    for (core::Axis a : {core::Axis::Z, core::Axis::X, core::Axis::Y})
        for (core::Direction d : {core::Direction::CCW, core::Direction::CW}) {
            if (!s.steps.empty()) break;
            const core::Lattice lat = s.initialLattice();
            const core::Resolution r = core::resolve(lat, {1, a, d, 0});
            if (r.ok()) {
                core::ScriptStep st;
                st.request = {1, a, d, 0};
                s.steps.push_back(st);
            }
        }
    return s;
}

// A 19-cube script: the paper's chair, then the first legal maneuver (cube order, axis, direction)
// that does not undo the previous one, eight times.
core::Script chairScript()
{
    core::LoadResult lr = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/shapes/chair.json");
    core::Script s = *lr.script;
    core::Lattice lat = s.initialLattice();
    int lastCube = 0;
    for (int step = 0; step < 8; ++step) {
        bool found = false;
        for (const core::Cube& c : lat.cubes()) {
            if (c.id == lastCube) continue;
            for (core::Axis a : {core::Axis::Z, core::Axis::X, core::Axis::Y}) {
                for (core::Direction d : {core::Direction::CCW, core::Direction::CW}) {
                    const core::Resolution r = core::resolve(lat, {c.id, a, d, 0});
                    if (!r.ok()) continue;
                    core::ScriptStep st;
                    st.request = {c.id, a, d, 0};
                    s.steps.push_back(st);
                    core::apply(lat, *r.maneuver);
                    lastCube = c.id;
                    found = true;
                    break;
                }
                if (found) break;
            }
            if (found) break;
        }
        if (!found) break;
    }
    return s;
}

void run(benchmark::State& state, const core::Script& s)
{
    preview::SimConfig cfg;
    cfg.environment = preview::Environment::Microgravity;
    cfg.record_poses = false;
    double simulated = 0;
    int maneuvers = 0;
    for (auto _ : state) {
        const preview::RunResult r = preview::simulateScript(s, cfg, law());
        simulated += r.duration_s;
        maneuvers = static_cast<int>(r.maneuvers.size());
        benchmark::DoNotOptimize(r.maneuvers.data());
    }
    state.counters["sim_s"] = simulated / static_cast<double>(state.iterations());
    state.counters["realtime_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    state.counters["maneuvers"] = maneuvers;
    state.counters["cubes"] = static_cast<double>(s.cubes.size());
}

void BM_Baseline_Pivot2(benchmark::State& state) { run(state, slab(2)); }
void BM_PivotInSlab(benchmark::State& state) { run(state, slab(static_cast<int>(state.range(0)))); }
void BM_ChairScript(benchmark::State& state) { run(state, chairScript()); }
void BM_ChairToTable(benchmark::State& state)
{
    core::LoadResult lr = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/chair-to-table.json");
    if (!lr.ok()) {
        state.SkipWithError("resources/scripts/chair-to-table.json cannot be read");
        return;
    }
    run(state, *lr.script);
}

} // namespace

BENCHMARK(BM_Baseline_Pivot2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PivotInSlab)->Arg(19)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChairScript)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChairToTable)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
