# The parsers of outside input under a few thousand mutated inputs each (seeds: the built-in
# scripts and shapes and the reliability review's reproducers). The physics parsers have theirs in
# tests/physics/parser_fuzz_test.cpp.
evmc_add_gtest(fuzz_parser_tests SOURCES parser_fuzz_test.cpp LIBS evmc::model evmc::core)
