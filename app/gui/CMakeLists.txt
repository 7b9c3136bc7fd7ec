# The desktop application's window: viewport, docks, dialogs.
evmc_add_library(gui DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/forces_dock.cpp src/link_dock.cpp src/main_window.cpp src/maneuver_dock.cpp src/plan_dialog.cpp
    src/preview_dock.cpp src/settings_dock.cpp src/viewport.cpp
    include/evmc/gui/forces_dock.h include/evmc/gui/link_dock.h include/evmc/gui/main_window.h
    include/evmc/gui/maneuver_dock.h include/evmc/gui/plan_dialog.h include/evmc/gui/preview_dock.h
    include/evmc/gui/settings_dock.h include/evmc/gui/viewport.h
  PUBLIC evmc::plots evmc::model evmc::render evmc::text evmc::link evmc::planner evmc::preview evmc::physics
         Qt6::Widgets Qt6::OpenGLWidgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
