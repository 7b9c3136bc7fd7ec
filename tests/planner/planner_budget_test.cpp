// The planner's processor-time budget (core/planner/src/planner_problem.h): how its Watch reads the
// process clock.
#include <tuple>
#include "plan_check.h"
#include "planner_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <map>
#include <random>

#include <chrono>
#include <ctime>

namespace evmc::core::planner_detail {
namespace {

// The searches ask for the processor time after every state or cell, and the process clock is a
// system call (2.4 us on the development machine): at 10,000 cubes migrate() spent nearly all of
// its time reading it. So Watch::cpu() reads it at most once per Watch::kCpuRefresh of wall time,
// and is at most that late.
TEST(Watch, ReadsTheProcessClockAtMostOnceAMillisecondAndIsAtMostThatLate)
{
    PlanOptions o;
    const std::clock_t began = std::clock();
    const Watch watch(o, 1);
    const auto start = std::chrono::steady_clock::now();
    long calls = 0;
    double last = 0;
    bool monotone = true;
    // 30 ms of this thread's processor time (by the test's own reading), however busy the machine.
    while (std::clock() - began < CLOCKS_PER_SEC * 3 / 100) {
        const double t = watch.cpu();
        monotone = monotone && t >= last;
        last = t;
        ++calls;
    }
    const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const double real_s = static_cast<double>(std::clock() - began) / CLOCKS_PER_SEC;
    EXPECT_TRUE(monotone);
    EXPECT_GT(calls, 1000); // the loop asked far more often than once a millisecond
    EXPECT_LE(watch.clockReads(), static_cast<long>(wall_ms) + 2);
    EXPECT_GE(watch.clockReads(), 2);
    // Busy for 30 ms in this one thread: what it saw last is at most a refresh (and the clock's
    // tick) behind the process clock.
    EXPECT_LE(real_s - last, 0.003);
    EXPECT_GE(real_s - last, -0.001);
    EXPECT_GT(last, 0.01);
}

// A random 100-cube pair and options that shorten its first complete plan (the path of large cases).
struct Pair {
    Lattice start, goal;
};
Pair randomPair()
{
    std::mt19937 rng(100'003);
    Pair p;
    p.start = test::randomShape(100, rng);
    p.goal = test::randomShape(100, rng);
    return p;
}
PlanOptions shortening()
{
    PlanOptions o;
    o.search_max_cubes = 0;
    o.time_s = 2;
    return o;
}

// Core's replay of the finished plan comes after the shortening's deadline (at 10,000 cubes 45-184
// us a maneuver, seconds for a whole plan): the plan is replayed once, not once to see that the
// shortened plan holds and again to report it. coreReplays counts every replay of a whole plan by
// core (they all go through one helper, replayByCore(); session 13's extra one saw where the
// shortened plan ends, then checkWithCore() replayed it again).
TEST(PlanBudget, TheShortenedPlanIsReplayedByCoreOnce)
{
    const Pair pair = randomPair();
    coreReplays = 0;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), shortening());
    ASSERT_TRUE(r.reached());
    ASSERT_LT(r.steps.size(), static_cast<std::size_t>(r.first_plan)); // shortened: this plan needs core's word
    EXPECT_EQ(coreReplays.load(), 1);
    EXPECT_EQ(test::checkPlan(pair.start, r, false, false), "");
}

// The shortening of a large case runs windows of trips re-planned and the journeys pass in turn:
// first a window pass (its pace is what the journeys pass must keep up), then the journeys pass
// with that pace as its stall rule, then windows again, and so on; the journeys pass runs without
// a stall rule only after a window pass that took nothing out or once every round of windows has
// found nothing. Before session 17 the journeys pass ran first until nothing more was found (on
// JWST that was the whole budget, and no window was ever re-planned).
TEST(PlanBudget, TheShorteningRunsWindowsAndTheJourneysPassInTurn)
{
    const Pair pair = randomPair();
    struct Pass {
        bool windows;
        int round;
        bool stallRule;
        double min_per_s;
        std::size_t maneuvers;
    };
    std::vector<Pass> passes;
    onShorteningPass = [&](bool windows, int round, bool stallRule, double minPerS, std::size_t maneuvers) {
        passes.push_back({windows, round, stallRule, minPerS, maneuvers});
    };
    PlanOptions o = shortening();
    o.time_s = 4;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    onShorteningPass = nullptr;
    ASSERT_TRUE(r.reached());
    EXPECT_EQ(test::checkPlan(pair.start, r, false, false), "");
    ASSERT_GE(passes.size(), 3u);
    EXPECT_TRUE(passes[0].windows) << "the first pass is not a window pass";
    EXPECT_FALSE(passes[1].windows);
    EXPECT_LE(passes[1].maneuvers, passes[0].maneuvers);
    bool windowsAfterJourneys = false, ruled = false;
    for (std::size_t k = 1; k < passes.size(); ++k) {
        windowsAfterJourneys = windowsAfterJourneys || (passes[k].windows && !passes[k - 1].windows);
        if (passes[k].windows) continue;
        ruled = ruled || passes[k].stallRule;
        // The journeys pass's rule: the pace of the window pass before it, none after one that took
        // nothing out.
        const Pass& before = passes[k - 1];
        if (before.windows && k >= 2 && before.maneuvers == passes[k - 2].maneuvers) {
            EXPECT_FALSE(passes[k].stallRule) << "pass " << k;
        }
        if (passes[k].stallRule) {
            EXPECT_GT(passes[k].min_per_s, 0) << "pass " << k;
        }
    }
    EXPECT_TRUE(windowsAfterJourneys);
    EXPECT_TRUE(ruled) << "no journeys pass had a stall rule: the test cannot tell";
}

// What that replay takes is reserved from the budget before the shortening: core's cost per
// maneuver, measured on this run, times the first complete plan's length (shortening only cuts it).
TEST(PlanBudget, CoresReplayOfTheFinishedPlanIsReservedFromTheBudget)
{
    const Pair pair = randomPair();
    const PlanOptions o = shortening();
    std::vector<ReplayReserve> seen;
    onReplayReserve = [&](ReplayReserve& x) { seen.push_back(x); };
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    onReplayReserve = nullptr;
    ASSERT_TRUE(r.reached());
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_GT(seen[0].per_maneuver_s, 0);
    EXPECT_EQ(seen[0].maneuvers, static_cast<std::size_t>(r.first_plan));
    EXPECT_GE(seen[0].reserve_s, seen[0].per_maneuver_s * static_cast<double>(seen[0].maneuvers));
    EXPECT_DOUBLE_EQ(seen[0].until_s, o.time_s - seen[0].reserve_s);
    EXPECT_DOUBLE_EQ(seen[0].budget_s, o.time_s);

    // A reserve of the whole budget leaves the shortening nothing: the first complete plan stands.
    onReplayReserve = [&](ReplayReserve& x) { x.reserve_s = x.budget_s; };
    const PlanResult all = plan(pair.start, targetFromLattice(pair.goal), o);
    onReplayReserve = nullptr;
    ASSERT_TRUE(all.reached());
    EXPECT_EQ(all.steps.size(), static_cast<std::size_t>(all.first_plan));
    EXPECT_EQ(test::checkPlan(pair.start, all, false, false), "");
}

// Core's own replay of a plan from `start`: its pivots and traversals.
std::pair<int, int> pivotsAndTraversals(const Lattice& start, const std::vector<ManeuverRequest>& steps)
{
    Lattice l = start;
    std::pair<int, int> n{0, 0};
    for (const ManeuverRequest& q : steps) {
        const Resolution res = resolve(l, q);
        if (!res.ok()) return {-1, -1};
        (res.maneuver->kind == ManeuverKind::Pivot ? n.first : n.second)++;
        apply(l, *res.maneuver);
    }
    return n;
}

// Clears the target first at a test's budget (clearFirstAtAnyBudget), the seams reset after.
PlanResult planClearingFirst(const Pair& pair, double time_s)
{
    PlanOptions o = shortening();
    o.time_s = time_s;
    clearFirstAtAnyBudget = true;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    clearFirstAtAnyBudget = false;
    onReplayReserve = nullptr;
    onSolverReplayCost = nullptr;
    return r;
}

// A 5 x 5 x 5 shell whose 3 x 3 x 3 hollow the start fills, the rest of the start a line out
// through the shell. Typed, so that no start cube is in place: the hollow's 27 cubes are of the
// type of the shell's face x = 4 (and two cells more), the line's of the rest.
std::pair<Lattice, std::vector<TargetCell>> typedShellWithAFilledHollow()
{
    Lattice start;
    int id = 1;
    for (int x = 1; x < 4; ++x)
        for (int y = 1; y < 4; ++y)
            for (int z = 1; z < 4; ++z) start.add({id++, {x, y, z}, {}, 1});
    for (int x = 4; id <= 98; ++x) start.add({id++, {x, 2, 2}, {}, 0});
    std::vector<TargetCell> target;
    for (int x = 0; x < 5; ++x)
        for (int y = 0; y < 5; ++y)
            for (int z = 0; z < 5; ++z)
                if (std::min({x, y, z}) == 0 || std::max({x, y, z}) == 4) {
                    const bool first = x == 4 || (z == 0 && y == 0 && (x == 2 || x == 3));
                    target.push_back({{x, y, z}, first ? 1 : 0});
                }
    return {start, target};
}

TEST(PlanBudget, TheTargetIsClearedAgainWithTheHollowsEmptiedWhenACubeIsLeftInOne)
{
    // A cube the first clearing leaves in a hollow is walled in by the build; the target is then
    // cleared again with the hollows emptied (the hollow-free cleared shape): a hull problem,
    // 1,378 cubes, 1,371-1,376 placed, with three or four cubes in its rooms.
    const auto [start, target] = typedShellWithAFilledHollow();
    ASSERT_TRUE(start.isConnected());
    ASSERT_EQ(target.size(), start.size());
    ASSERT_EQ(cubesInHollows(start, target), 27);
    PlanOptions o = shortening();
    o.use_types = true;
    o.time_s = 20;
    o.progress = [](const PlanProgress& q) { return q.best_plan == 0; }; // stopped at the first complete plan
    std::vector<std::pair<bool, int>> clearings;                         // hollow-free, placed
    onClearing = [&](bool hollowFree, int placed) { clearings.push_back({hollowFree, placed}); };
    clearFirstAtAnyBudget = true;
    const PlanResult r = plan(start, target, o);
    const std::vector<std::pair<bool, int>> whole = clearings;
    // Cut short by a cap of 5 maneuvers, the first clearing leaves the hollow's cubes in it: the
    // target is cleared again with the hollow-free shape. (Its first phase must take the 27 cubes
    // out, so the same cap cuts it short too, and the first clearing's plan stands: this checks
    // that the second clearing runs, not what it gains; the hull problem above is that.)
    clearings.clear();
    o.move_cap = 5;
    o.time_s = 4;
    const PlanResult capped = plan(start, target, o);
    clearFirstAtAnyBudget = false;
    onClearing = nullptr;
    EXPECT_TRUE(r.reached()) << r.matched << " of " << r.total << " placed";
    EXPECT_EQ(test::checkPlan(start, r, true), "");
    // The first clearing keeps the hollow's cubes in the hollow (joined through the shell), and
    // here its build gets them out: no hollow-free clearing (the restarts may clear again).
    ASSERT_FALSE(whole.empty());
    EXPECT_EQ(whole[0], std::make_pair(false, 98));
    for (const auto& c : whole) EXPECT_FALSE(c.first);
    EXPECT_EQ(test::checkPlan(start, capped, true, false), "");
    ASSERT_GE(clearings.size(), 2u);
    EXPECT_FALSE(clearings[0].first);
    EXPECT_LT(clearings[0].second, 98);
    EXPECT_TRUE(clearings[1].first);
}

// The clearing seams for the plans of one scope (clearing at any budget, the thresholds as given):
// when it ends, the thresholds are put back as they were, clearing at any budget is off again and
// the hooks the typed shell's helpers set are cleared.
struct ClearingSeams {
    ClearingSeams(int atOnceMinCubes, int firstMinCubes, int giveUpShare = clearingGiveUpShare)
        : atOnce(clearAtOnceMinCubes), first(clearFirstMinCubes), share(clearingGiveUpShare)
    {
        clearingAtAnyBudget = true;
        clearAtOnceMinCubes = atOnceMinCubes;
        clearFirstMinCubes = firstMinCubes;
        clearingGiveUpShare = giveUpShare;
    }
    ~ClearingSeams()
    {
        clearingAtAnyBudget = false;
        clearAtOnceMinCubes = atOnce;
        clearFirstMinCubes = first;
        clearingGiveUpShare = share;
        onAttemptEnd = nullptr;
        onClearingBuild = nullptr;
        onClearing = nullptr;
    }
    ClearingSeams(const ClearingSeams&) = delete;
    ClearingSeams& operator=(const ClearingSeams&) = delete;
    const int atOnce, first, share;
};

// The typed shell's plan at 4 s, capped at 5 maneuvers (the first clearing leaves the hollow's
// cubes in it), with the seams' thresholds at these: the level-0 attempts until the first
// clearing's build starts (or the clearing ends), that is the attempts before clearing, if any,
// then the first phase's one attempt; and whether each clearing's shape was hollow-free.
std::pair<int, std::vector<bool>> clearingsOfTheTypedShell(int atOnceMinCubes, int firstMinCubes)
{
    const auto [start, target] = typedShellWithAFilledHollow();
    EXPECT_EQ(cubesInHollows(start, target), 27);
    PlanOptions o = shortening();
    o.use_types = true;
    o.time_s = 4;
    o.move_cap = 5;
    std::pair<int, std::vector<bool>> out{0, {}};
    bool phaseEnded = false;
    onAttemptEnd = [&](int level, int, bool, int) { out.first += level == 0 && !phaseEnded; };
    onClearingBuild = [&](double, double, double) { phaseEnded = true; };
    onClearing = [&](bool hollowFree, int) {
        phaseEnded = true;
        out.second.push_back(hollowFree);
    };
    PlanResult r;
    {
        const ClearingSeams seams(atOnceMinCubes, firstMinCubes);
        r = plan(start, target, o);
    }
    EXPECT_EQ(test::checkPlan(start, r, true, false), "");
    return out;
}

// Very large cases whose target encloses hollows with start cubes in them are cleared at once, and
// a clearing that falls short there is not followed by a hollow-free one (the continuation digs
// the walled-in cubes out): here with the seam's threshold below the test problem's 98 cubes.
TEST(PlanBudget, AVeryLargeCaseWithStartCubesInTheTargetsHollowsIsClearedAtOnceAndOnlyOnce)
{
    const auto large = clearingsOfTheTypedShell(50, clearFirstMinCubes);
    const auto usual = clearingsOfTheTypedShell(clearAtOnceMinCubes, clearFirstMinCubes);
    EXPECT_LE(large.first, 1); // the first phase's attempt at most (here the start is its shape already)
    ASSERT_FALSE(large.second.empty());
    for (bool hollowFree : large.second) EXPECT_FALSE(hollowFree);
    // Below the thresholds, the same problem: attempts before clearing, then a hollow-free clearing.
    EXPECT_GE(usual.first, 2);
    ASSERT_GE(usual.second.size(), 2u);
    EXPECT_FALSE(usual.second[0]);
    EXPECT_TRUE(usual.second[1]);
}

// From a thousand cubes (clearFirstMinCubes), such a target is cleared with no attempts before
// clearing, and a clearing that falls short is still followed by a hollow-free one: on the six
// held-out-like problems the attempts before clearing completed none. Here with the seam's
// threshold below the test problem's 98 cubes.
TEST(PlanBudget, ALargeCaseWithStartCubesInTheTargetsHollowsIsClearedWithNoAttemptsBefore)
{
    const auto large = clearingsOfTheTypedShell(clearAtOnceMinCubes, 50);
    EXPECT_LE(large.first, 1);
    ASSERT_GE(large.second.size(), 2u);
    EXPECT_FALSE(large.second[0]);
    EXPECT_TRUE(large.second[1]);
}

// The attempts of the first clearing's build (level, attempt, backward, placed), from where it
// starts to where that clearing ends, on the typed shell with no attempts before clearing,
// capped at `cap` maneuvers, with the seam's share for giving up; and the same of the second
// clearing's build in `secondBuild`.
using BuildAttempts = std::vector<std::tuple<int, int, bool, int>>;
BuildAttempts firstClearingBuild(int giveUpShare, int cap, BuildAttempts& secondBuild)
{
    const auto [start, target] = typedShellWithAFilledHollow();
    PlanOptions o = shortening();
    o.use_types = true;
    o.time_s = 2;
    o.move_cap = cap;
    BuildAttempts out;
    // 0: before the first clearing's build, 1: in it, 2: after that clearing, 3: in the second's build
    int phase = 0;
    onAttemptEnd = [&](int level, int attempt, bool backward, int placed) {
        if (phase == 1) out.emplace_back(level, attempt, backward, placed);
        if (phase == 3) secondBuild.emplace_back(level, attempt, backward, placed);
    };
    onClearingBuild = [&](double, double, double) { phase = phase == 0 ? 1 : phase == 2 ? 3 : phase; };
    onClearing = [&](bool, int) { phase = phase == 1 ? 2 : 4; };
    PlanResult r;
    {
        const ClearingSeams seams(clearAtOnceMinCubes, 50, giveUpShare);
        r = plan(start, target, o);
    }
    EXPECT_EQ(test::checkPlan(start, r, true, false), "");
    return out;
}

// From a thousand cubes, where a hollow-free clearing may follow the first one, the first
// clearing's build gives up when its first forward attempt leaves more than one cube in 200 still
// to place, and the hollow-free clearing gets the time its continuations and other attempts would
// have taken (hull seed 2 and BM_Hollow/3: 18 and 31 short, where the build then ran to its end
// at 90 s and still fell short). Here the seams put the typed shell (98 cubes) in that case and
// make any shortfall count; a cap of 60 maneuvers leaves its build short.
TEST(PlanBudget, TheFirstClearingsBuildGivesUpAfterAFirstAttemptFarShort)
{
    BuildAttempts hollowFree, unused;
    const auto givingUp = firstClearingBuild(1000, 60, hollowFree);
    const auto never = firstClearingBuild(0, 60, unused);
    ASSERT_EQ(givingUp.size(), 1u);
    EXPECT_EQ(givingUp[0], std::make_tuple(0, 0, false, std::get<3>(givingUp[0])));
    EXPECT_LT(std::get<3>(givingUp[0]), 98);
    // Without it, the same build plans on and tries again.
    EXPECT_GE(never.size(), 2u);
    EXPECT_EQ(never.front(), givingUp.front());
    // The hollow-free clearing after it does not give up: its build, short too, tries again.
    ASSERT_FALSE(hollowFree.empty()) << "no hollow-free clearing ran";
    EXPECT_LT(std::get<3>(hollowFree.front()), 98);
    EXPECT_GE(hollowFree.size(), 2u);
}

// The clearing's first phase runs only its first forward attempt: the attempts after it placed no
// more on the cleared shape (a hull problem and BM_Hollow/3 measured), and the build after it gets
// the time the phase left.
TEST(PlanBudget, TheClearingsFirstPhaseRunsOnlyItsFirstForwardAttemptAndItsBuildTheTimeItLeaves)
{
    const Pair pair = randomPair();
    // Cut short by a cap of 2 maneuvers, the first phase's first attempt falls short of the
    // shape: before, the phase then ran its backward attempt and more in its time. The attempts
    // of level 0 until its build starts (or the clearing ends, where the cap leaves the build no
    // maneuver) are the first phase's.
    std::vector<std::pair<int, bool>> attempts; // level-0 attempt number, backward
    bool phaseEnded = false;
    onAttemptEnd = [&](int level, int attempt, bool backward, int) {
        if (level == 0 && !phaseEnded) attempts.push_back({attempt, backward});
    };
    onClearing = [&](bool, int) { phaseEnded = true; };
    onClearingBuild = [&](double, double, double) { phaseEnded = true; };
    PlanOptions o = shortening();
    o.time_s = 4;
    o.move_cap = 2;
    clearFirstAtAnyBudget = true;
    const PlanResult capped = plan(pair.start, targetFromLattice(pair.goal), o);
    onAttemptEnd = nullptr;
    onClearing = nullptr;
    onClearingBuild = nullptr;
    // Uncapped, the build's time: its share and what the first phase left of its own.
    struct Build {
        double first_phase_s, clear_s, build_s;
    };
    std::vector<Build> builds;
    onClearingBuild = [&](double firstPhase_s, double clear_s, double build_s) {
        builds.push_back({firstPhase_s, clear_s, build_s});
    };
    o.move_cap = 0;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    onClearingBuild = nullptr;
    clearFirstAtAnyBudget = false;
    EXPECT_TRUE(phaseEnded);
    EXPECT_EQ(test::checkPlan(pair.start, capped, false, false), "");
    ASSERT_EQ(attempts.size(), 1u);
    EXPECT_EQ(attempts[0], std::make_pair(0, false));
    ASSERT_TRUE(r.reached());
    ASSERT_FALSE(builds.empty());
    // At 4 s: clearing's shares 0.5 s and 1 s (an eighth and a quarter of the budget).
    EXPECT_DOUBLE_EQ(builds[0].clear_s, 0.5);
    EXPECT_LT(builds[0].first_phase_s, builds[0].clear_s);
    EXPECT_NEAR(builds[0].build_s, 1.0 + builds[0].clear_s - builds[0].first_phase_s, 1e-9);
}

// A plan from clearing the target first that nothing changed after is not replayed again: its
// pieces (the clearing's two phases, and a continuation where one ran) were each replayed by core
// where they were planned, from where the one before ended, and their end, pivots and traversals
// stand for the whole. They must be what a replay of the whole plan from the start gives.
TEST(PlanBudget, APlanFromClearingNotChangedAfterIsReportedAsCoreWouldReplayIt)
{
    const Pair pair = randomPair();
    long replaysBefore = -1;
    // The whole budget reserved: nothing shortens the clearing's plan (its replays are all done by then).
    onReplayReserve = [&](ReplayReserve& x) {
        x.reserve_s = x.budget_s;
        replaysBefore = coreReplays.load();
    };
    coreReplays = 0;
    const PlanResult r = planClearingFirst(pair, 8);
    ASSERT_TRUE(r.reached());
    ASSERT_NE(r.method.find("target cleared first"), std::string::npos) << r.method;
    ASSERT_EQ(r.steps.size(), static_cast<std::size_t>(r.first_plan)); // not changed after
    ASSERT_GE(replaysBefore, 2);                                       // the clearing's two phases at least
    EXPECT_EQ(coreReplays.load(), replaysBefore);                      // and not the whole again
    EXPECT_EQ(test::checkPlan(pair.start, r, false), "");              // the end and the cubes in place
    const std::pair<int, int> n = pivotsAndTraversals(pair.start, r.steps);
    EXPECT_EQ(r.pivots, n.first);
    EXPECT_EQ(r.traversals, n.second);
    EXPECT_EQ(r.pivots + r.traversals, static_cast<int>(r.steps.size()));
}

// The build after the first clearing's first phase stops earlier by its own replay at the cost per
// maneuver that phase's replay just measured (before, it was given the cost known before the first
// phase: none, on the first clearing).
TEST(PlanBudget, TheClearingsBuildIsGivenTheReplayCostItsFirstPhaseMeasured)
{
    const Pair pair = randomPair();
    std::vector<double> phases; // the replay cost each of the clearing's plans is given, in order
    onSolverReplayCost = [&](bool mayClear, double cost) {
        if (!mayClear) phases.push_back(cost);
    };
    onReplayReserve = [&](ReplayReserve& x) { x.reserve_s = x.budget_s; }; // no shortening: not needed here
    const PlanResult r = planClearingFirst(pair, 8);
    ASSERT_NE(r.method.find("target cleared first"), std::string::npos) << r.method;
    ASSERT_GE(phases.size(), 2u);
    EXPECT_EQ(phases[0], 0); // the first phase: nothing measured yet
    EXPECT_GT(phases[1], 0); // the build: the first phase's replay, measured
}

// Without clearing (budgets under 100 s), the plan's own attempts plan to the deadline and core's
// replay of their plan follows it: they stop earlier by that replay, at core's cost per maneuver
// measured on the first replaySampleManeuvers of an attempt's plan (a 10,000-cube pair at 60 s ended
// 1.5 s over its budget before). Here the sample is 50 maneuvers of a plan of about 300.
TEST(PlanBudget, TheAttemptsWithoutClearingStopEarlierByTheirPlansReplay)
{
    const Pair pair = randomPair();
    std::vector<std::pair<bool, double>> seen;
    onSolverReplayCost = [&](bool mayClear, double cost) { seen.push_back({mayClear, cost}); };
    replaySampleManeuvers = 50;
    PlanOptions o = shortening();
    o.progress = [](const PlanProgress& q) { return q.best_plan == 0; }; // the attempts only
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    onSolverReplayCost = nullptr;
    replaySampleManeuvers = 1000;
    ASSERT_GT(r.first_plan, 50);
    ASSERT_GE(seen.size(), 2u);                    // as the plan's cost was set, then each time a measure raised it
    EXPECT_EQ(seen[0], std::make_pair(true, 0.0)); // nothing measured before the attempts
    EXPECT_TRUE(seen[1].first);                    // the plan's own attempts, not a clearing's
    EXPECT_GT(seen[1].second, 0);
    EXPECT_LT(seen[1].second, 0.01); // 100 cubes: microseconds a maneuver
}

// A plan() run to where its first forward attempt's continuation ends, with the whole budget
// reserved for core's replay, so that nothing shortens the plan: cancelled as a continuation's or
// a bridge's attempt (level 1 and more) completes, as the attempt of a continuation (level 1)
// numbered `stopAfter` (-1: none) ends, or as the plan's own second attempt (level 0, backward)
// ends; without `continued`, as the first forward attempt ends (its plan alone).
struct FirstContinuation {
    bool continued = true;
    int stopAfter = -1;
    int placed = -1;      // what the first forward attempt placed
    int lastAttempt = -1; // the number of the last attempt of a continuation (level 1) that ended
};
PlanResult toTheFirstContinuationsEnd(const Lattice& start, const Lattice& goal, int cap, FirstContinuation& run)
{
    const int n = static_cast<int>(start.size());
    std::atomic<bool> cancel{false};
    onAttemptEnd = [&](int level, int attempt, bool, int cubes) {
        if (level == 0 && attempt == 0) run.placed = cubes;
        if (level == 1) run.lastAttempt = attempt;
        if (!run.continued || (level == 0 && attempt > 0) || (level > 0 && cubes == n) ||
            (level == 1 && attempt == run.stopAfter))
            cancel = true;
    };
    onReplayReserve = [](ReplayReserve& x) { x.reserve_s = x.budget_s; };
    // The continuation's first slice twice the time the first attempt took, so that it ends by
    // itself (here it completes in a hundredth of a second).
    continuationSliceShare = 2;
    PlanOptions o = shortening();
    o.time_s = 20;
    o.move_cap = cap;
    o.cancel = &cancel;
    PlanResult r = plan(start, targetFromLattice(goal), o);
    continuationSliceShare = 1;
    onAttemptEnd = nullptr;
    onReplayReserve = nullptr;
    return r;
}

// The move cap is on the whole plan: a continuation's attempts get what the plan they continue
// leaves of it. Given all of it, they planned past the cap, and the joined plan, cut at the cap,
// could end with fewer cubes in place than the plan it continued (at the cut the continuation had
// taken cubes out to put them back later). A random 150-cube pair whose first forward attempt
// stops at 149 placed after 844 maneuvers; planned on from there, it completes 19 maneuvers later,
// the first of them taking a cube out, which is back in place after the 13th: with the cap there,
// given the whole cap, the joined plan was cut with 148 placed (the continuation's attempts now
// get 13 maneuvers, and the plan stands at the 149 it continued from).
TEST(PlanBudget, AContinuationsAttemptsGetWhatThePlanTheyContinueLeavesOfTheMoveCap)
{
    std::mt19937 rng(2 * 104'729u + 150);
    const Lattice start = test::randomShape(150, rng);
    const Lattice goal = test::randomShape(150, rng);
    const std::vector<TargetCell> target = targetFromLattice(goal);
    FirstContinuation alone{.continued = false};
    const PlanResult attempt = toTheFirstContinuationsEnd(start, goal, 0, alone);
    ASSERT_LT(alone.placed, 150) << "the first forward attempt completes: not the case this test is about";
    ASSERT_EQ(attempt.matched, alone.placed);
    const std::size_t prefix = attempt.steps.size();
    // Uncapped: the first forward attempt's plan, then its continuation's, which completes.
    FirstContinuation uncapped;
    const PlanResult whole = toTheFirstContinuationsEnd(start, goal, 0, uncapped);
    ASSERT_TRUE(whole.reached()) << whole.matched << " placed";
    EXPECT_EQ(test::checkPlan(start, whole, false), "");
    ASSERT_GT(whole.steps.size(), prefix);
    ASSERT_TRUE(std::equal(attempt.steps.begin(), attempt.steps.end(), whole.steps.begin()));
    // The cap: the continuation's last maneuver after which fewer cubes are in place than where
    // it started.
    const int placed = alone.placed;
    Lattice l = start;
    std::size_t cap = 0;
    for (std::size_t k = 0; k < whole.steps.size(); ++k) {
        const Resolution res = resolve(l, whole.steps[k]);
        ASSERT_TRUE(res.ok());
        apply(l, *res.maneuver);
        if (k >= prefix && countMatched(l, target, false) < placed) cap = k + 1;
    }
    ASSERT_GT(cap, 0u) << "the continuation takes no cube out: the test cannot tell";
    // Capped, stopped where the uncapped continuation completed (the attempts after it, the plan's
    // own backward one first, could place more and hide the cut).
    FirstContinuation capped{.stopAfter = uncapped.lastAttempt};
    const PlanResult r = toTheFirstContinuationsEnd(start, goal, static_cast<int>(cap), capped);
    EXPECT_EQ(capped.placed, placed); // the same first forward attempt (the cap is past its plan)
    EXPECT_EQ(test::checkPlan(start, r, false, false), "");
    EXPECT_LE(r.steps.size(), cap);
    EXPECT_GE(r.matched, placed) << "of " << cap << " maneuvers, " << prefix << " before the continuation";
}

// The build after clearing the target starts no attempt from scratch after its first two with
// less time left than its first forward attempt took (Solver::noLateAttempts; hull seed 2: the
// third attempt, started with 15 s of the build's time left where the first had taken 20-23 s,
// was cut off at 652 of 1,656 placed). Here a move cap leaves the build half the maneuvers it
// needs, so that its attempts stop at the cap within milliseconds and none completes, and its
// first forward attempt takes three quarters of the build's time (the test's progress callback
// spins the processor as that attempt first reports): the build runs its first forward and
// backward attempts and no more, where without the rule the quarter left went to some 200 more
// (195 and 198 in two runs).
TEST(PlanBudget, TheBuildAfterClearingStartsNoAttemptWithLessTimeLeftThanItsFirstTook)
{
    const Pair pair = randomPair();
    const int n = static_cast<int>(pair.start.size());
    std::atomic<bool> cancel{false};
    bool building = false, firstEnded = false, phaseOnly = true;
    double build_s = 0, spun_s = 0;
    std::vector<std::pair<int, bool>> attempts; // the build's attempts of level 0: number, backward
    onClearingBuild = [&](double, double, double s) {
        building = true;
        build_s = s;
        if (phaseOnly) cancel = true;
    };
    onClearing = [&](bool, int) { cancel = true; }; // the first clearing only
    onAttemptEnd = [&](int level, int attempt, bool backward, int) {
        if (!building || level > 0) return;
        attempts.push_back({attempt, backward});
        firstEnded = true;
    };
    PlanOptions o = shortening();
    o.time_s = 8;
    o.cancel = &cancel;
    o.progress = [&](const PlanProgress&) {
        if (building && !firstEnded && spun_s == 0) {
            const std::clock_t from = std::clock();
            while (static_cast<double>(std::clock() - from) < 0.75 * build_s * CLOCKS_PER_SEC) {}
            spun_s = static_cast<double>(std::clock() - from) / CLOCKS_PER_SEC;
        }
        return true;
    };
    clearFirstAtAnyBudget = true;
    // The clearing's first phase alone (cancelled as the build starts): its plan's length and
    // what it placed on the target.
    const PlanResult phase = plan(pair.start, targetFromLattice(pair.goal), o);
    EXPECT_EQ(test::checkPlan(pair.start, phase, false, false), "");
    const bool phaseBuilt = building;
    o.move_cap = static_cast<int>(phase.steps.size()) + (n - phase.matched) / 2;
    phaseOnly = building = firstEnded = false;
    attempts.clear();
    cancel = false;
    spun_s = 0;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    clearFirstAtAnyBudget = false;
    onClearingBuild = nullptr;
    onClearing = nullptr;
    onAttemptEnd = nullptr;
    ASSERT_TRUE(phaseBuilt);
    ASSERT_LT(phase.matched, n - 1);
    EXPECT_EQ(test::checkPlan(pair.start, r, false, false), "");
    EXPECT_LE(r.steps.size(), static_cast<std::size_t>(o.move_cap));
    ASSERT_TRUE(building);
    ASSERT_GT(spun_s, 0) << "the build's first forward attempt reported no progress: the test cannot tell";
    ASSERT_GE(attempts.size(), 2u);
    EXPECT_EQ(attempts[0], std::make_pair(0, false));
    EXPECT_EQ(attempts[1], std::make_pair(1, true));
    EXPECT_EQ(attempts.size(), 2u) << "the build's time " << build_s << " s, its first forward attempt " << spun_s
                                   << " s of it spinning";
}

// The build after clearing (Solver::sweep) plans on from where its first forward attempt stopped
// again only after its second round of attempts, the sweep: on the held-out-like problems the
// rest of that continuation, run after the first backward attempt and its bridge, ran in four of
// twelve builds and completed none, and the sweep after it completed hull seeds 1, 4 and 5
// (docs/planner-history.md, "Session 23"). Hull seed 1's build: its first forward attempt (1,373 of 1,378), that attempt's
// first continuation and the backward attempt with its bridge fall short; the plan is cancelled
// as the third attempt starts. About 45 s of processor time.
TEST(PlanBudget, TheBuildAfterClearingSweepsBeforeItPlansOnFromItsFirstAttemptAgain)
{
    std::mt19937 rng(1);
    const test::HollowProblem hp = test::hullProblem(10, rng);
    const int n = static_cast<int>(hp.start.size());
    PlanOptions o;
    o.use_types = true;
    o.time_s = 240;
    o.move_cap = 30 * n;
    std::atomic<bool> cancel{false};
    o.cancel = &cancel;
    bool building = false, sweepStarted = false;
    std::vector<std::pair<int, int>> level0; // the first clearing's build: attempt, cubes placed
    std::vector<int> rests;                  // the level-0 attempts done as the rest of the continuation started
    onClearingBuild = [&](double, double, double) { building = true; };
    onClearing = [&](bool, int) {
        building = false;
        cancel = true;
    };
    onAttemptEnd = [&](int level, int attempt, bool, int placed) {
        if (building && level == 0) level0.emplace_back(attempt, placed);
    };
    onAttemptStart = [&](int level, int attempt, bool, const ConstructiveSettings& s) {
        if (!building || level != 0 || attempt != 2) return;
        sweepStarted = s.peel_from == PeelFrom::LowEnd;
        cancel = true;
    };
    onRestOfTheContinuation = [&](int level, int attempts) {
        if (building && level == 0) rests.push_back(attempts);
    };
    PlanResult r;
    {
        // The first clearing's build does not give up here, however short its first attempt.
        const ClearingSeams seams(clearAtOnceMinCubes, clearFirstMinCubes, 0);
        r = plan(hp.start, hp.target, o);
    }
    onAttemptStart = nullptr;
    onRestOfTheContinuation = nullptr;
    EXPECT_EQ(test::checkPlan(hp.start, r, true, false), "");
    ASSERT_GE(level0.size(), 2u);
    ASSERT_LT(level0[0].second, n) << "the build's first attempt completes: not the case this test is about";
    ASSERT_LT(level0[1].second, n) << "the build's backward attempt completes: not the case this test is about";
    ASSERT_TRUE(sweepStarted) << "the build completed before its third attempt: not the case this test is about";
    EXPECT_TRUE(rests.empty()) << "the rest of the continuation ran after " << rests.front() << " attempts";
}

// The build after clearing builds its second round of attempts (the third and fourth) in the
// reverse peel order from the target's low end (Solver::sweep); the plan's own attempts without
// clearing keep their orders.
TEST(PlanBudget, TheBuildAfterClearingSweepsInItsSecondRoundOfAttempts)
{
    const Pair pair = randomPair();
    const int n = static_cast<int>(pair.start.size());
    std::atomic<bool> cancel{false};
    bool building = false, phaseOnly = true;
    std::map<int, ConstructiveSettings> seen; // attempt -> its settings, level 0, in the build if there is one
    onClearingBuild = [&](double, double, double) {
        building = true;
        seen.clear();
        if (phaseOnly) cancel = true;
    };
    onAttemptStart = [&](int level, int attempt, bool, const ConstructiveSettings& s) {
        if (level == 0) seen.emplace(attempt, s);
    };
    PlanOptions o = shortening();
    o.time_s = 8;
    o.cancel = &cancel;
    clearFirstAtAnyBudget = true;
    // The clearing's first phase alone (cancelled as the build starts), for its plan's length.
    const PlanResult phase = plan(pair.start, targetFromLattice(pair.goal), o);
    const bool phaseBuilt = building;
    // A cap the build cannot complete within: its attempts stop within milliseconds, and the third
    // one starts (noLateAttempts lets it, the first having taken next to nothing).
    o.move_cap = static_cast<int>(phase.steps.size()) + (n - phase.matched) / 2;
    phaseOnly = building = false;
    cancel = false;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), o);
    clearFirstAtAnyBudget = false;
    const bool built = building;
    const std::map<int, ConstructiveSettings> build = seen;
    // The plan's own attempts (no clearing below a budget of 100 s), under a cap they stop at too.
    seen.clear();
    o.move_cap = n / 2;
    const PlanResult own = plan(pair.start, targetFromLattice(pair.goal), o);
    // Above the size cleared at once (very large cases), the build does not sweep.
    clearFirstAtAnyBudget = true;
    const int atOnce = clearAtOnceMinCubes;
    clearAtOnceMinCubes = n - 1;
    o.move_cap = static_cast<int>(phase.steps.size()) + (n - phase.matched) / 2;
    seen.clear();
    building = false;
    const PlanResult large = plan(pair.start, targetFromLattice(pair.goal), o);
    const bool largeBuilt = building;
    const std::map<int, ConstructiveSettings> largeBuild = seen;
    clearAtOnceMinCubes = atOnce;
    clearFirstAtAnyBudget = false;
    onClearingBuild = nullptr;
    onAttemptStart = nullptr;
    ASSERT_TRUE(phaseBuilt);
    ASSERT_TRUE(built);
    ASSERT_TRUE(largeBuilt);
    EXPECT_EQ(test::checkPlan(pair.start, r, false, false), "");
    EXPECT_EQ(test::checkPlan(pair.start, own, false, false), "");
    EXPECT_EQ(test::checkPlan(pair.start, large, false, false), "");
    for (int a = 2; a < 4; ++a) {
        const auto it = largeBuild.find(a);
        ASSERT_NE(it, largeBuild.end()) << "the large case's build, attempt " << a;
        EXPECT_EQ(it->second.order, 0) << "the large case's build, attempt " << a;
        EXPECT_EQ(static_cast<int>(it->second.peel_from), static_cast<int>(PeelFrom::CubesCentre));
    }
    // Rounds of two attempts (forward, backward): the peel order in rounds 0 and 3, and in the
    // build round 1 too, from the low end.
    for (const bool inBuild : {false, true})
        for (int a = 0; a < 8; ++a) {
            const std::map<int, ConstructiveSettings>& of = inBuild ? build : seen;
            const auto it = of.find(a);
            ASSERT_NE(it, of.end()) << (inBuild ? "the build's" : "the plan's own") << " attempt " << a;
            const int round = a / 2;
            const bool swept = inBuild && round == 1;
            EXPECT_EQ(it->second.order, round % 3 == 0 || swept ? 7 : 0)
                << "in the build " << inBuild << ", attempt " << a;
            EXPECT_EQ(static_cast<int>(it->second.peel_from),
                      static_cast<int>(swept ? PeelFrom::LowEnd : PeelFrom::CubesCentre))
                << "in the build " << inBuild << ", attempt " << a;
        }
}

// Where core refuses the shortened plan (a planner bug), the plan as built stands, replayed in its
// turn: legal and complete.
TEST(PlanBudget, AShortenedPlanCoreRefusesFallsBackToThePlanAsBuilt)
{
    const Pair pair = randomPair();
    int calls = 0;
    std::vector<ManeuverRequest> shortened;
    // The first plan core replays at the end (the shortened one) gets a maneuver core refuses: a
    // cube's neighbour named as its pivot where it is no neighbour of the cube.
    beforeCoreReplay = [&](std::vector<ManeuverRequest>& steps) {
        if (calls++ > 0) return;
        shortened = steps;
        const Cube& a = pair.start.cubes()[0];
        for (const Cube& b : pair.start.cubes()) {
            const Vec3i d = b.cell - a.cell;
            if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > 1) {
                steps.insert(steps.begin(), {a.id, Axis::X, Direction::CW, b.id});
                break;
            }
        }
    };
    coreReplays = 0;
    const PlanResult r = plan(pair.start, targetFromLattice(pair.goal), shortening());
    beforeCoreReplay = nullptr;
    ASSERT_LT(shortened.size(), static_cast<std::size_t>(r.first_plan)); // shortening changed the plan
    EXPECT_EQ(calls, 2);
    EXPECT_EQ(coreReplays.load(), 2);
    EXPECT_EQ(r.status, PlanStatus::Reached);
    EXPECT_EQ(r.message.format(), "");
    EXPECT_EQ(r.steps.size(), static_cast<std::size_t>(r.first_plan)); // the plan as built
    EXPECT_EQ(test::checkPlan(pair.start, r, false), "");
    const std::pair<int, int> n = pivotsAndTraversals(pair.start, r.steps);
    EXPECT_EQ(r.pivots, n.first);
    EXPECT_EQ(r.traversals, n.second);
}

} // namespace
} // namespace evmc::core::planner_detail
