// The planner's processor-time budget (core/planner/src/planner_problem.h): how its Watch reads the
// process clock.
#include "planner_problem.h"

#include <gtest/gtest.h>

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

} // namespace
} // namespace evmc::core::planner_detail
