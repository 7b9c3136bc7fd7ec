# The document model: project files, the mission document, undo commands, maneuver animation (no
# widgets, no GL). The built-in scripts and shapes are embedded (resources/evmc.qrc).
evmc_add_library(model DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/document.cpp src/maneuver_animation.cpp src/project.cpp src/save_file.cpp
    include/evmc/model/document.h include/evmc/model/maneuver_animation.h include/evmc/model/project.h include/evmc/model/save_file.h
    ${PROJECT_SOURCE_DIR}/resources/evmc.qrc
  PUBLIC evmc::text evmc::core Qt6::Core Qt6::Gui)
