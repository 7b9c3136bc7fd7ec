// Ratios are against baselines measured in this same run (never fixed numbers):
//  - kernel: element pairs per second against the plain scalar loop (ampereSumScalar);
//  - sweeps: 40 gaps (0.5 .. 20 mm) by the loop method against the Ampere method at D = 8000.
#include "evmc/physics/ampere.h"
#include "evmc/physics/core_model.h"
#include "evmc/physics/force_model.h"
#include "evmc/physics/force_table.h"
#include "evmc/physics/loop_method.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>

using namespace evmc::physics;

namespace {

Elements coilElements(long d, const PairGeometry& p, int which)
{
    return discretize(which == 1 ? p.coil1 : p.coil2, which == 1 ? p.pose1 : p.pose2, d, FilamentShape::Helix).elements;
}

const PairGeometry& pair()
{
    static const PairGeometry p = cubeEdgePair(CoilSpec{}, 0.5e-3, 1.2);
    return p;
}

template <class F> double bestSeconds(int reps, F f)
{
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

// Processor time of the whole process (every thread), best of `reps`: the machine is shared, so wall
// time alone says more about the other users than about the code.
template <class F> double bestCpuSeconds(int reps, F f)
{
    auto now = [] {
        timespec t{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
        return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    };
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        const double t0 = now();
        f();
        best = std::min(best, now() - t0);
    }
    return best;
}

// The scalar loop's rate on 2,000 x 2,000 pairs (the full 64 M would take seconds per repetition).
double scalarPairsPerSecond()
{
    static const double rate = [] {
        const Elements a = coilElements(2000, pair(), 1), b = coilElements(2000, pair(), 2);
        const double s = bestSeconds(3, [&] { benchmark::DoNotOptimize(ampereSumScalar(b, a)); });
        return 4e6 / s;
    }();
    return rate;
}

std::vector<double> sweepGaps()
{
    std::vector<double> g;
    for (int k = 1; k <= 40; ++k) g.push_back(0.5e-3 * k);
    return g;
}

void BM_AmpereScalar(benchmark::State& state)
{
    const Elements a = coilElements(2000, pair(), 1), b = coilElements(2000, pair(), 2);
    for (auto _ : state) benchmark::DoNotOptimize(ampereSumScalar(b, a));
    state.counters["pairs_per_s"] = benchmark::Counter(4e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AmpereScalar)->Unit(benchmark::kMillisecond)->UseRealTime();

// D = 8,000 per coil: the paper's 64 M pairs per separation.
void BM_AmpereKernel(benchmark::State& state)
{
    const Elements a = coilElements(8000, pair(), 1), b = coilElements(8000, pair(), 2);
    const int threads = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(ampereSum(b, a, threads));
    state.counters["pairs_per_s"] = benchmark::Counter(64e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AmpereKernel)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The speed-up against the scalar loop, measured in this run, as its own line.
void BM_AmpereKernelVsScalar(benchmark::State& state)
{
    const Elements a = coilElements(8000, pair(), 1), b = coilElements(8000, pair(), 2);
    const int threads = int(state.range(0));
    double seconds = 0;
    for (auto _ : state) {
        seconds = bestSeconds(3, [&] { benchmark::DoNotOptimize(ampereSum(b, a, threads)); });
        state.SetIterationTime(seconds);
    }
    state.counters["x_scalar"] = (64e6 / seconds) / scalarPairsPerSecond();
    state.counters["ms_per_64M"] = seconds * 1e3;
}
BENCHMARK(BM_AmpereKernelVsScalar)->Arg(1)->Arg(2)->Iterations(1)->UseManualTime()->Unit(benchmark::kMillisecond);

// The periodic sum (ampereSumPeriodic) at D = 8,000 with n elements per turn (8,000 / n turns over
// the paper's 55.5 mm), edge and coaxial, against the direct kernel on the same elements in the
// same run: ms per gap for both and their ratio.
CoilSpec coilWithPerTurn(long per_turn)
{
    CoilSpec c;
    c.turns = int(8000 / per_turn);
    return c;
}

void BM_AmperePeriodic(benchmark::State& state)
{
    const long per_turn = state.range(0);
    const Arrangement arrangement = state.range(1) ? Arrangement::Coaxial : Arrangement::CubeEdge;
    const int threads = int(state.range(2));
    // Coil 2's helix start turned (as AmpereOptions::helix_phase_rad does): side by side, a phase
    // other than 0 or 180 degrees leaves the pair without its half-turn symmetry.
    const double phase_rad = double(state.range(3)) * 3.14159265358979323846 / 180;
    const PairGeometry p = makePair(arrangement, coilWithPerTurn(per_turn), 0.5e-3, 1.2);
    CoilPose pose2 = p.pose2;
    pose2.reference = Vec3{std::cos(phase_rad), std::sin(phase_rad), 0};
    const Discretization a = discretize(p.coil1, p.pose1, 8000, FilamentShape::Helix);
    const Discretization b = discretize(p.coil2, pose2, 8000, FilamentShape::Helix);
    for (auto _ : state) benchmark::DoNotOptimize(ampereSumPeriodic(b, a, threads));
    const double periodic = bestSeconds(5, [&] { benchmark::DoNotOptimize(ampereSumPeriodic(b, a, threads)); });
    const double direct = bestSeconds(2, [&] { benchmark::DoNotOptimize(ampereSum(b.elements, a.elements, threads)); });
    const double periodic_cpu = bestCpuSeconds(5, [&] { benchmark::DoNotOptimize(ampereSumPeriodic(b, a, threads)); });
    const double direct_cpu =
        bestCpuSeconds(2, [&] { benchmark::DoNotOptimize(ampereSum(b.elements, a.elements, threads)); });
    // The per-gap cost of a sweep through the force model (coil discretized once per model).
    ForceModelOptions fo;
    fo.method = Method::Ampere;
    fo.ampere.threads = threads;
    fo.ampere.helix_phase_rad = phase_rad;
    const ForceModel model(coilWithPerTurn(per_turn), arrangement, fo);
    const double whole = bestSeconds(5, [&] { benchmark::DoNotOptimize(model.airForceAt1A(0.5e-3)); });
    const PeriodicPlan plan = planPeriodic(b, a);
    // The two sums' agreement at this size (the tests hold the periodic sum to 1e-12 of a long-double
    // oracle at smaller D; the double direct kernel itself rounds at about that level here).
    const Vec3 direct_sum = ampereSum(b.elements, a.elements, threads);
    state.counters["rel_diff"] = norm(ampereSumPeriodic(b, a, threads) - direct_sum) / norm(direct_sum);
    state.counters["terms"] = plan.terms;
    state.counters["half_turn"] = plan.half_turn_axis ? 1 : 0; // the side-by-side symmetry applied
    state.counters["ms_periodic"] = periodic * 1e3;
    state.counters["ms_direct"] = direct * 1e3;
    state.counters["x_direct"] = direct / periodic;
    state.counters["ms_periodic_cpu"] = periodic_cpu * 1e3;
    state.counters["ms_direct_cpu"] = direct_cpu * 1e3;
    state.counters["x_direct_cpu"] = direct_cpu / periodic_cpu;
    state.counters["ms_model_gap"] = whole * 1e3;
}
BENCHMARK(BM_AmperePeriodic)
    ->ArgNames({"per_turn", "coaxial", "threads", "phase_deg"})
    ->ArgsProduct({{10, 40, 160}, {0, 1}, {1, 2}, {0}})
    // How the cost grows with n at a phase without the half-turn (about 2 n D terms).
    ->ArgsProduct({{10, 40, 80, 100, 125, 160, 200, 320}, {0}, {1}, {63}})
    ->Args({160, 0, 2, 63})
    // Where 1 ms per gap ends on two threads, with one thread beside it in the same run.
    ->ArgsProduct({{200, 250, 320, 400}, {0}, {1, 2}, {63}})
    ->Args({400, 1, 1, 63})
    // Beyond the repeats: n = 1,000 and n = D = 8,000 (one turn, no two pair terms alike), the cost
    // per class at the sizes where 1 ms per gap is out of reach (docs/forces.md).
    ->ArgsProduct({{1000, 8000}, {0, 1}, {1, 2}, {63}})
    ->ArgsProduct({{8000}, {0}, {1, 2}, {0}}) // one turn side by side at phase 0: the half-turn alone
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The helix-phase sensitivity of the paper's sum (docs/forces.md): coil 2's helix start turned in
// 10-degree steps, the paper's coil at n elements per turn (D = 800 n), side by side; the spread of
// the force against the loop method (helix with its axial current), and what the 36 evaluations cost.
void BM_HelixPhaseSweep(benchmark::State& state)
{
    const double gap_m = static_cast<double>(state.range(0)) * 1e-4;
    const long per_turn = state.range(1);
    const PairGeometry p = cubeEdgePair(CoilSpec{}, gap_m, 1.0);
    const double reference = loopMethodForce(p).force_on_2_N.x;
    double lo = 1e300, hi = -1e300, mean = 0;
    for (auto _ : state) {
        lo = 1e300, hi = -1e300, mean = 0;
        for (int k = 0; k < 36; ++k) {
            AmpereOptions o;
            o.elements_per_coil = 800 * per_turn;
            o.helix_phase_rad = k * 10 * 3.14159265358979323846 / 180;
            const double e = ampereForce(p, o).force_on_2_N.x / reference - 1;
            lo = std::min(lo, e);
            hi = std::max(hi, e);
            mean += e / 36;
        }
    }
    state.counters["err_min_pct"] = lo * 100;
    state.counters["err_max_pct"] = hi * 100;
    state.counters["err_mean_pct"] = mean * 100;
}
BENCHMARK(BM_HelixPhaseSweep)
    ->ArgNames({"gap_0.1mm", "per_turn"})
    ->ArgsProduct({{5, 10, 20, 50, 200}, {10, 20, 40, 160}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

double& ampereSweepSeconds()
{
    static double s = 0;
    return s;
}

void BM_SweepAmpere40(benchmark::State& state)
{
    ForceModelOptions o;
    o.method = Method::Ampere;
    const ForceModel m(CoilSpec{}, Arrangement::CubeEdge, o);
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(m.sweep(sweepGaps(), 1.2));
        ampereSweepSeconds() = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
}
BENCHMARK(BM_SweepAmpere40)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SweepLoops40(benchmark::State& state)
{
    const ForceModel m(CoilSpec{}, Arrangement::CubeEdge, ForceModelOptions{});
    double seconds = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(m.sweep(sweepGaps(), 1.2));
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    if (ampereSweepSeconds() > 0) state.counters["x_ampere_sweep"] = ampereSweepSeconds() / seconds;
}
BENCHMARK(BM_SweepLoops40)->Unit(benchmark::kMillisecond)->UseRealTime();

// The physical core (real windings, magnetized rods) at one gap: field averages and the loop-method
// coefficients, against the air-core loop force of the real winding alone in the same run (the
// part it cannot avoid); then the 24 currents of the preview's table (0.05 to 1.2 A, each solve
// starting from the previous one) and one current alone. Args: gap in 0.1 mm, slices per rod (1:
// the uniformly magnetized rod), arrangement (0 edge, 1 coaxial).
void BM_MagnetizedCorePair(benchmark::State& state)
{
    const double gap = static_cast<double>(state.range(0)) * 1e-4;
    const int slices = static_cast<int>(state.range(1));
    const Arrangement arrangement = state.range(2) ? Arrangement::Coaxial : Arrangement::CubeEdge;
    const int annuli = static_cast<int>(state.range(3)); // docs/forces.md, 'Annuli'
    std::vector<double> currents;
    for (int k = 1; k <= 24; ++k) currents.push_back(0.05 * k);
    const auto cpu0 = std::clock();
    for (auto _ : state) {
        const MagnetizedCorePair pair(CoilSpec{}, arrangement, gap, {}, slices, annuli);
        benchmark::DoNotOptimize(pair.forces_N(currents));
    }
    state.counters["ms_cpu_per_gap"] =
        1e3 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / std::max<double>(1, double(state.iterations()));
    const MagnetizedCorePair pair(CoilSpec{}, arrangement, gap, {}, slices, annuli);
    state.counters["ms_setup"] =
        1e3 * bestSeconds(3, [&] {
            benchmark::DoNotOptimize(MagnetizedCorePair(CoilSpec{}, arrangement, gap, {}, slices, annuli));
        });
    state.counters["ms_24_currents"] = 1e3 * bestSeconds(3, [&] { benchmark::DoNotOptimize(pair.forces_N(currents)); });
    state.counters["ms_one_current"] = 1e3 * bestSeconds(3, [&] { benchmark::DoNotOptimize(pair.force_N(1.2)); });
    const PairGeometry w = makePair(arrangement, realWinding(CoilSpec{}), gap, 1.0);
    state.counters["ms_winding_only"] =
        1e3 * bestSeconds(3, [&] { benchmark::DoNotOptimize(loopMethodForce(w).force_on_2_N); });
}
BENCHMARK(BM_MagnetizedCorePair)
    ->Args({5, 1, 0, 1})
    ->Args({5, kGradedCoreSlices, 0, 1})
    ->Args({200, kGradedCoreSlices, 0, 1})
    ->Args({5, kGradedCoreSlices, 1, 1})
    ->Args({5, 267, 0, 1})
    ->Args({5, kGradedCoreSlices, 0, 2})
    ->Args({5, kGradedCoreSlices, 1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Repetitions(3);

// What the preview pays per step and magnet pair: one interpolated lookup, against one direct
// loop-method evaluation (the baseline, measured here).
void BM_ForceTableLookup(benchmark::State& state)
{
    const ForceModel m(CoilSpec{}, Arrangement::CubeEdge, ForceModelOptions{});
    std::vector<double> currents;
    for (int k = 0; k <= 24; ++k) currents.push_back(0.05 * k);
    const ForceTable t = ForceTable::build(m, sweepGaps(), currents);
    const double direct = bestSeconds(3, [&] { benchmark::DoNotOptimize(m.at(3.3e-3, 1.07)); });
    double g = 0.6e-3;
    for (auto _ : state) {
        benchmark::DoNotOptimize(t.force_N(g, 1.07));
        g = g > 19e-3 ? 0.6e-3 : g + 0.37e-3;
    }
    const double lookup = bestSeconds(3,
                                      [&] {
                                          double h = 0.6e-3;
                                          for (int k = 0; k<100000; ++k, h = h> 19e-3 ? 0.6e-3 : h + 0.37e-3)
                                              benchmark::DoNotOptimize(t.force_N(h, 1.07));
                                      }) /
                          1e5;
    state.counters["x_direct"] = direct / lookup;
}
BENCHMARK(BM_ForceTableLookup);

} // namespace

BENCHMARK_MAIN();
