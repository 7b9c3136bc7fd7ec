find_package(GTest REQUIRED)
include(GoogleTest)

# CTest labels by kind, so a machine without a display can run `ctest -LE gui`:
#   unit      fast, in-process, no display (offscreen Qt is fine)
#   gui       needs an X display with OpenGL (xvfb-run)
#   e2e       several processes: the app, the emulator or simavr, pseudo-terminals (socat)
#   firmware  the transmitter and cube logic, drivers, AVR images
#   slow      takes more than about 30 s
#   bench     benchmarks (tests/bench), left out of `tools/dev test`

# evmc_add_gtest(name SOURCES... LIBS ... [LABELS label]): one GoogleTest executable, its tests
# registered in CTest with the given label (default: unit).
function(evmc_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main evmc::compiler_config)
  target_compile_definitions(${name} PRIVATE EVMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One label: CMake 3.25's test discovery writes a list value as separate arguments.
  if(T_LABELS STREQUAL "unit")
    # unit tests need no display: a Qt test among them runs on the offscreen platform even where
    # DISPLAY is unset (ctest -LE gui on a headless machine).
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}"
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

# evmc_label(LABELS... TESTS...): labels for tests added with add_test().
function(evmc_label)
  cmake_parse_arguments(L "" "" "LABELS;TESTS" ${ARGN})
  set_tests_properties(${L_TESTS} PROPERTIES LABELS "${L_LABELS}")
endfunction()

# evmc_add_tests(<folder> <label>): the folder's tests; add_test() tests it leaves unlabelled get
# <label> (set in the folder itself: CTest properties belong to the folder that added the test).
function(evmc_add_tests dir label)
  set(EVMC_DEFAULT_LABEL ${label})
  add_subdirectory(${dir})
endfunction()
macro(evmc_label_rest)
  get_property(_evmc_tests DIRECTORY PROPERTY TESTS)
  foreach(_t ${_evmc_tests})
    get_test_property(${_t} LABELS _have)
    if(NOT _have)
      set_tests_properties(${_t} PROPERTIES LABELS ${EVMC_DEFAULT_LABEL})
    endif()
  endforeach()
endmacro()

evmc_add_tests(core unit)
evmc_add_tests(planner unit)
evmc_add_tests(physics unit)
evmc_add_tests(preview unit)
evmc_add_tests(firmware firmware)
if(EVMC_BUILD_APP)
  evmc_add_tests(app gui)
  evmc_add_tests(cli unit)
  evmc_add_tests(link e2e)
  evmc_add_tests(plots unit)
  evmc_add_tests(plan_dialog unit)
  evmc_add_tests(package e2e)
  evmc_add_tests(schema unit)
  evmc_add_tests(fuzz unit)
endif()
evmc_add_tests(layers unit)
evmc_add_tests(naming unit)
evmc_add_tests(bench bench)
