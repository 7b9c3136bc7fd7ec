// Memory while loading shapes and scripts (core::loadFile, what `evmc check` and the window read)
// and project files (app::loadProjectOrScript, where the application is built),
// in bytes per cube and as a multiple of the file's size. The peak is the largest heap in use
// during the load above what was in use before (every operator new of this program is counted).
// The baseline in the same run: the whole JSON tree of the same text (json::parse without
// streaming), which is what loading kept in memory before the cubes streamed.
// docs/script-format.md ("Limits") states the figures; the load fails the benchmark when it takes
// more than the documented multiple of the file's size.
#include "evmc/core/json.h"
#include "evmc/core/script.h"
#if EVMC_LOAD_BENCH_PROJECTS
#include "evmc/model/project.h"
#endif

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

namespace {

std::atomic<long long> g_in_use{0};
std::atomic<long long> g_peak{0};

void counted(void* p)
{
    if (!p) return;
    const long long now = g_in_use += static_cast<long long>(malloc_usable_size(p));
    long long peak = g_peak.load();
    while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {}
}

void* allocate(std::size_t n)
{
    void* p = std::malloc(n ? n : 1);
    if (!p) throw std::bad_alloc();
    counted(p);
    return p;
}

void release(void* p) noexcept
{
    if (!p) return;
    g_in_use -= static_cast<long long>(malloc_usable_size(p));
    std::free(p);
}

// The documented bounds (docs/script-format.md): a load takes at most this many times its file. A
// project's cubes are in their file twice, with evmc's indentation: its multiple is the smallest.
constexpr double kMaxTimesInputShape = 8;
constexpr double kMaxTimesInputScript = 8;
constexpr double kMaxTimesInputProject = 5;
constexpr double kMaxTimesOutputProject = 4;

std::string shapeJson(int n, int width)
{
    std::string s = "{\"format\": \"evmc-shape\", \"version\": 1, \"cubes\": [\n";
    for (int k = 0; k < n; ++k)
        s += "{\"id\": " + std::to_string(k + 1) + ", \"cell\": [" + std::to_string(k % width) + ", " +
             std::to_string(k / width) + ", 0]}" + (k + 1 < n ? ",\n" : "\n");
    return s + "]}\n";
}

std::string shapeCsv(int n, int width)
{
    std::string s;
    for (int k = 0; k < n; ++k) s += std::to_string(k % width) + "," + std::to_string(k / width) + ",0\n";
    return s;
}

// Two cubes, then `n` pivots of cube 2 about cube 1, back and forth.
std::string scriptJson(int n)
{
    std::string s = "{\"format\": \"evmc-script\", \"version\": 1, \"cubes\": [{\"id\": 1, \"cell\": [0, 0, 0]}, "
                    "{\"id\": 2, \"cell\": [1, 0, 0]}],\n\"maneuvers\": [\n";
    for (int k = 0; k < n; ++k)
        s += std::string("{\"cube\": 2, \"axis\": \"Z\", \"direction\": \"") + (k % 2 ? "CW" : "CCW") + "\"}" +
             (k + 1 < n ? ",\n" : "\n");
    return s + "]}\n";
}

std::string writeTemp(const std::string& text, const char* suffix)
{
    const std::string path = std::string("/tmp/evmc-load-bench-") + std::to_string(::getpid()) + suffix;
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// Runs `load` once per iteration; reports the largest peak over the iterations.
template <class Load>
void measure(benchmark::State& state, const std::string& text, double items, const char* per, Load load)
{
    long long worst = 0;
    for (auto _ : state) {
        const long long before = g_in_use.load();
        g_peak = before;
        load();
        worst = std::max(worst, g_peak.load() - before);
    }
    const double input = static_cast<double>(text.size());
    state.counters[std::string("input_B_per_") + per] = input / items;
    state.counters[std::string("peak_B_per_") + per] = static_cast<double>(worst) / items;
    state.counters["x_input"] = static_cast<double>(worst) / input;
}

void checkBound(benchmark::State& state, double bound)
{
    if (state.counters["x_input"] > bound)
        state.SkipWithError(("it took " + std::to_string(state.counters["x_input"].value) +
                             " times the file's size, more than documented")
                                .c_str());
}

void BM_Baseline_JsonTree(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = shapeJson(n, 600);
    measure(state, text, n, "cube", [&] {
        evmc::core::json::ParseError e;
        auto tree = evmc::core::json::parse(text, e);
        benchmark::DoNotOptimize(tree);
    });
}

void BM_LoadJsonShape(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = shapeJson(n, 600);
    const std::string path = writeTemp(text, ".json");
    measure(state, text, n, "cube", [&] {
        const auto r = evmc::core::loadFile(path);
        if (!r.ok() || r.script->cubes.size() != static_cast<std::size_t>(n)) state.SkipWithError("load failed");
    });
    std::remove(path.c_str());
    checkBound(state, kMaxTimesInputShape);
}

void BM_LoadCsvShape(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = shapeCsv(n, 600);
    const std::string path = writeTemp(text, ".csv");
    measure(state, text, n, "cube", [&] {
        const auto r = evmc::core::loadFile(path);
        if (!r.ok() || r.script->cubes.size() != static_cast<std::size_t>(n)) state.SkipWithError("load failed");
    });
    std::remove(path.c_str());
}

void BM_LoadScriptManeuvers(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = scriptJson(n);
    const std::string path = writeTemp(text, ".json");
    measure(state, text, n, "maneuver", [&] {
        const auto r = evmc::core::loadFile(path);
        if (!r.ok() || r.script->steps.size() != static_cast<std::size_t>(n)) state.SkipWithError("load failed");
    });
    std::remove(path.c_str());
    checkBound(state, kMaxTimesInputScript);
}

#if EVMC_LOAD_BENCH_PROJECTS
// A project as evmc writes it: a configuration of `n` cubes and a script that starts from the same
// cubes with one maneuver. Counted per configuration cube (the file holds each cube twice).
std::string projectText(int n, int width)
{
    evmc::core::Script script;
    for (int k = 0; k < n; ++k) {
        evmc::core::Cube c;
        c.id = k + 1;
        c.cell = {k % width, k / width, 0};
        script.cubes.push_back(c);
    }
    evmc::core::ScriptStep step;
    step.request.cube_id = 1;
    step.request.axis = evmc::core::Axis::Z;
    script.steps.push_back(step);
    evmc::app::Project p;
    p.configuration = script.initialLattice();
    p.script = script;
    return evmc::app::writeProject(p);
}

void BM_Baseline_ProjectJsonTree(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = projectText(n, 600);
    measure(state, text, n, "cube", [&] {
        evmc::core::json::ParseError e;
        auto tree = evmc::core::json::parse(text, e);
        benchmark::DoNotOptimize(tree);
    });
}

// loadProjectOrScript: what the window's File > Open and `evmc render` read.
void BM_LoadProject(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = projectText(n, 600);
    const std::string path = writeTemp(text, ".evmc");
    measure(state, text, n, "cube", [&] {
        const auto r = evmc::app::loadProjectOrScript(QString::fromStdString(path));
        if (!r.ok() || r.project->configuration.size() != static_cast<std::size_t>(n))
            state.SkipWithError("load failed");
    });
    std::remove(path.c_str());
    checkBound(state, kMaxTimesInputProject);
}

// Saving (writeProject: File > Save), as a multiple of the text written.
void BM_WriteProject(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    const std::string text = projectText(n, 600);
    const auto loaded = evmc::app::parseProject(text, "bench.evmc");
    if (!loaded.ok()) state.SkipWithError("load failed");
    measure(state, text, n, "cube", [&] {
        const std::string written = evmc::app::writeProject(*loaded.project);
        if (written != text) state.SkipWithError("the project was written differently");
    });
    checkBound(state, kMaxTimesOutputProject);
}
#endif

} // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

BENCHMARK(BM_Baseline_JsonTree)->Arg(10000)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadJsonShape)->Arg(10000)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
// CSV lines are short (about 10 bytes a cube): the per-cube figure is what to read there.
BENCHMARK(BM_LoadCsvShape)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadScriptManeuvers)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
#if EVMC_LOAD_BENCH_PROJECTS
// The 16 MiB bound on input files allows about 120,000 cubes in a project as evmc writes it.
BENCHMARK(BM_Baseline_ProjectJsonTree)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadProject)->Arg(10000)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteProject)->Arg(100000)->Iterations(3)->Unit(benchmark::kMillisecond);
#endif
BENCHMARK_MAIN();
