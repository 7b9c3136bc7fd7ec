# Planner benchmarks: planning time and maneuvers for n = 19 (the paper's shapes), 100, 500, 1,000
# and 10,000 (random pairs; EVMC_RANDOM_PAIRS=K runs K of each size's ten, from pair
# EVMC_RANDOM_FIRST on), and the SpOC-3 problems ISS and JWST; the baseline is one
# articulation-point pass over the same start (core's Lattice), measured in the same run; the
# one-cube search (the planner's internal TripSearch, hence its source directory) against the same
# search over a binary heap.
evmc_add_bench(planner_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/planner_bench.cpp ${CMAKE_CURRENT_LIST_DIR}/../planner/plan_check.cpp
               LIBS evmc::planner)
target_include_directories(planner_bench PRIVATE ${PROJECT_SOURCE_DIR}/core/planner/src)
