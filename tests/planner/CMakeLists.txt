evmc_add_gtest(planner_tests
  SOURCES
    planner_test.cpp
    spoc3_test.cpp
    plan_check.cpp
  LIBS evmc::core)
