# The command-line mode (one file per command). Commands run under a QCoreApplication; those that
# draw plots get an offscreen QApplication (see Command::needs in cli.h). Never GL, except `render`,
# which asks for a display.
evmc_add_library(cli DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/cli.cpp src/cmd_coil.cpp src/cmd_encode.cpp src/cmd_export.cpp src/cmd_forces.cpp src/cmd_forces_phase.cpp src/cmd_plan.cpp
    src/cmd_render.cpp src/cmd_script.cpp src/cmd_simulate.cpp src/cmd_stream.cpp src/text_table.cpp src/text_table.h
    src/forces_options.h include/evmc/cli/cli.h
  PUBLIC evmc::plots evmc::model evmc::render evmc::text evmc::link evmc::planner evmc::preview evmc::physics
         Qt6::Core Qt6::Gui Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
