# Headless QCustomPlot figures (offscreen): degenerate data must still give a file, promptly.
find_package(Qt6 REQUIRED COMPONENTS Widgets)
evmc_add_gtest(plot_tests SOURCES plot_test.cpp LIBS evmc::plots Qt6::Widgets)

evmc_label_rest()
