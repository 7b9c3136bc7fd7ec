evmc_add_gtest(planner_tests
  SOURCES
    planner_test.cpp
    planner_grid_test.cpp
    spoc3_test.cpp
    plan_check.cpp
  LIBS evmc::core)
# planner_grid_test.cpp tests core's internal planner headers.
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
