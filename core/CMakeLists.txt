# Lattice, orientations, maneuvers, occupancy and connectivity rules, magnet assignments, scripts
# (C++20, no Qt). The planner is a library of its own (core/planner).
evmc_add_library(core DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/atomic_file.cpp src/cell_map.cpp src/command_schedule.cpp src/cube_geometry.cpp src/json.cpp src/lattice.cpp
    src/magnet_assignment.cpp src/maneuver.cpp src/message.cpp src/orientation.cpp src/replay.cpp
    src/script.cpp src/script_json_reader.cpp src/vec3.cpp
  PUBLIC evmc::protocol)

add_subdirectory(planner)
