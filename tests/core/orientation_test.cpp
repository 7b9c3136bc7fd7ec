#include "evmc/core/orientation.h"

#include <gtest/gtest.h>

#include <set>

using namespace evmc::core;

TEST(Orientation, TwentyFourDistinctProperRotations)
{
    std::set<std::string> names;
    for (const auto& o : Orientation::all()) {
        EXPECT_TRUE(o.isProperRotation());
        names.insert(o.toString());
        EXPECT_EQ(Orientation::parse(o.toString()), o);
    }
    EXPECT_EQ(names.size(), 24u);
}
