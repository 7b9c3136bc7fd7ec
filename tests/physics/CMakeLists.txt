evmc_add_gtest(physics_tests
  SOURCES
    elliptic_test.cpp
    loop_force_test.cpp
    ampere_test.cpp
    coil_test.cpp
    core_model_test.cpp
    calibration_test.cpp
    force_table_test.cpp
  LIBS evmc::physics)
