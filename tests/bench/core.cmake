evmc_add_bench(core_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/core_bench.cpp LIBS evmc::core)
