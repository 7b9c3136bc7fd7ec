// Tests that need a declared dependency (one tools/dev installs, e.g. socat) skip without it on a
// developer's machine, but fail in CI (the environment variable CI=true): there a missing
// dependency is a broken set-up, and a skip would hide that the test never ran.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace evmc::test {

inline bool inCi()
{
    const char* ci = std::getenv("CI");
    return ci && std::strcmp(ci, "true") == 0;
}

} // namespace evmc::test

// Use inside a test (or SetUp) in place of GTEST_SKIP() for a missing declared dependency.
#define EVMC_SKIP_OR_FAIL_IN_CI(why)                                                                                   \
    do {                                                                                                               \
        if (::evmc::test::inCi()) GTEST_FAIL() << "CI=true and a declared dependency is missing: " << why;             \
        GTEST_SKIP() << why;                                                                                           \
    } while (0)
