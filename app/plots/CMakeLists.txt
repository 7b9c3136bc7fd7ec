# The force plots (QCustomPlot): measured against predicted, drawn and saved (PNG, PDF) by
# `evmc forces`, `evmc simulate --plot` and the Forces dock.
evmc_add_library(plots DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES src/plot_forces.cpp include/evmc/plots/plot_forces.h
  PUBLIC evmc::model evmc::physics Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
