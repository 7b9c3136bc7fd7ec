// A script as the transmitter's timed queue.
#include "evmc/link/link_schedule.h"

#include "evmc/core/script.h"

#include <gtest/gtest.h>

using namespace evmc;
using namespace evmc::app::link;

namespace {
core::Script load(const char* name)
{
    const auto r = core::loadFile(std::string(EVMC_SOURCE_DIR) + "/resources/scripts/" + name);
    EXPECT_TRUE(r.ok());
    return *r.script;
}
} // namespace

TEST(LinkSchedule, SlotsFollowThePhaseTimes)
{
    const core::Script s = load("pivot.json");
    const LinkSchedule l = buildLinkSchedule(s, 20);
    ASSERT_TRUE(l.ok());
    ASSERT_EQ(l.entries.size(), l.commands.size());
    for (size_t i = 0; i < l.entries.size(); ++i) {
        EXPECT_EQ(l.entries[i].slot, static_cast<int>(std::lround(l.commands[i].time_s * 50)));
        EXPECT_EQ(l.entries[i].word, l.commands[i].word);
        if (l.commands[i].assignment.polarity == 0) {
            EXPECT_EQ(l.entries[i].duty, 0);
        }
    }
    // The pivot lasts 0.2 + 1.0 + 0.3 s: the release goes in slot 75.
    EXPECT_EQ(l.entries.back().slot, 75);
    EXPECT_EQ(l.total_slots, 76);
    const LinkSchedule l10 = buildLinkSchedule(s, 10);
    EXPECT_EQ(l10.entries.back().slot, 150);
}

TEST(LinkSchedule, OneStepStartsAtSlotZero)
{
    const core::Script s = load("four-cube-demo.json");
    const LinkSchedule all = buildLinkSchedule(s, 20);
    const LinkSchedule second = buildLinkSchedule(s, 20, 1);
    ASSERT_TRUE(second.ok());
    ASSERT_FALSE(second.entries.empty());
    EXPECT_EQ(second.entries.front().slot, 0);
    for (const auto& c : second.commands) EXPECT_EQ(c.step, 1);
    EXPECT_LT(second.entries.size(), all.entries.size());
    EXPECT_FALSE(buildLinkSchedule(s, 20, 99).ok());
}

TEST(LinkSchedule, RefusesBadSlotsAndIllegalScripts)
{
    core::Script s = load("pivot.json");
    EXPECT_FALSE(buildLinkSchedule(s, 2).ok());
    EXPECT_FALSE(buildLinkSchedule(s, 300).ok());
    s.steps.push_back(s.steps.front());
    s.steps.back().request.cube_id = 42; // no such cube
    const LinkSchedule bad = buildLinkSchedule(s, 20);
    EXPECT_FALSE(bad.ok());
    EXPECT_TRUE(bad.illegal_step);
}
