// The planner's processor-time budget (core/planner/src/planner_problem.h): how its Watch reads the
// process clock.
#include "plan_check.h"
#include "planner_problem.h"

#include <gtest/gtest.h>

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
// shortened plan holds and again to report it.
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

} // namespace
} // namespace evmc::core::planner_detail
