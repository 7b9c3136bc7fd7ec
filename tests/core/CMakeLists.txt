evmc_add_gtest(core_tests
  SOURCES
    reference_model.cpp
    orientation_test.cpp
    maneuver_test.cpp
    lattice_test.cpp
    encoding_test.cpp
    script_test.cpp
    atomic_file_test.cpp
  LIBS evmc::core)

evmc_label_rest()
