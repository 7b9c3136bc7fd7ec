# The reconfiguration planner (docs/planner.md) and the SpOC-3 problem format: used by `evmc plan`,
# the Plan to Target dialog and the tests.
find_package(Threads REQUIRED)
evmc_add_library(planner DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/planner.cpp src/planner_assignment.cpp src/planner_beam.cpp src/planner_bound.cpp src/planner_clear.cpp src/planner_constructive.cpp
    src/planner_grid.cpp src/planner_parallel.cpp src/planner_peel.cpp src/planner_pocket.cpp src/planner_repair.cpp src/planner_reroute.cpp src/planner_rotate.cpp
    src/planner_round_trips.cpp src/planner_search.cpp src/planner_shorten.cpp src/planner_step_check.cpp src/planner_trips.cpp
    src/planner_window.cpp src/spoc3.cpp
  PUBLIC evmc::core
  PRIVATE Threads::Threads)
