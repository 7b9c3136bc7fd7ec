evmc_add_gtest(core_tests
  SOURCES
    orientation_test.cpp
  LIBS evmc::core)
