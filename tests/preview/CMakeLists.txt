if(TARGET evmc::preview)
  evmc_add_gtest(preview_tests SOURCES preview_test.cpp LIBS evmc::preview evmc::core)
endif()
