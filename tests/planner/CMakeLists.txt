evmc_add_gtest(planner_tests
  SOURCES
    planner_test.cpp
    planner_grid_test.cpp
    planner_bound_test.cpp
    planner_budget_test.cpp
    spoc3_test.cpp
    plan_check.cpp
  LIBS evmc::planner)
# planner_grid_test.cpp and planner_budget_test.cpp test the planner's internal headers.
target_include_directories(planner_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/planner/src)

evmc_label_rest()
