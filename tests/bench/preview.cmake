evmc_add_bench(preview_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/preview_bench.cpp LIBS evmc::preview evmc::core)
