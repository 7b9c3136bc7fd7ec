evmc_add_gtest(physics_tests
  SOURCES
    elliptic_test.cpp
    loop_force_test.cpp
    ampere_test.cpp
    coil_test.cpp
    core_model_test.cpp
    core_slices_test.cpp
    calibration_test.cpp
    force_table_test.cpp
    parser_fuzz_test.cpp
  LIBS evmc::physics)

# The force commands end to end: exit codes, files written, plots headless, force values against
# an independent oracle (pole_model.py; python3 is a declared dependency, see tools/dev).
find_package(Python3 COMPONENTS Interpreter)
if(EVMC_BUILD_APP)
  add_test(NAME physics_cli_smoke
    COMMAND ${CMAKE_COMMAND} -DEVMC=$<TARGET_FILE:evmc> -DSOURCE=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_smoke -DPYTHON=${Python3_EXECUTABLE} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.cmake)
  set_tests_properties(physics_cli_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endif()

evmc_label_rest()
