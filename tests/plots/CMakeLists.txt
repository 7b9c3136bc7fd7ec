# Headless QCustomPlot figures (offscreen): degenerate data must still give a file, promptly.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
evmc_add_gtest(plot_tests SOURCES plot_test.cpp LIBS evmc_cli Qt6::Widgets)
