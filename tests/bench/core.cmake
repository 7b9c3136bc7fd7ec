evmc_add_bench(core_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/core_bench.cpp LIBS evmc::core)
# Memory while loading shapes and scripts, per cube and as a multiple of the file's size; the
# baseline is the whole JSON tree of the same text.
evmc_add_bench(load_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/load_bench.cpp LIBS evmc::core)
if(TARGET evmc::model)
  # Project files too (app::loadProjectOrScript).
  target_link_libraries(load_bench PRIVATE evmc::model)
  target_compile_definitions(load_bench PRIVATE EVMC_LOAD_BENCH_PROJECTS=1)
endif()
