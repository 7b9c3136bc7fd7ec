# Benchmarks (Google Benchmark). Each reports ratios against a baseline measured in the same run.
# They are registered in CTest with the label "bench" and left out of the default test run
# (tools/dev test); `tools/dev bench` runs them.
find_package(benchmark REQUIRED)

function(evmc_add_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark evmc::compiler_config)
  target_compile_definitions(${name} PRIVATE EVMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS bench)
endfunction()

include(core.cmake)
include(planner.cmake)
include(physics.cmake)
include(preview.cmake)
