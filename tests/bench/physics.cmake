# Force-model benchmarks: the Ampere kernel against a plain scalar loop, and 40-gap sweeps by both methods.
evmc_add_bench(physics_bench
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/physics_bench.cpp
  LIBS evmc::physics)
