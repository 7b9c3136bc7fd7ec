add_library(evmc_core STATIC
  src/vec3.cpp
  src/orientation.cpp
  src/cube_geometry.cpp
  src/cell_map.cpp
  src/lattice.cpp
  src/maneuver.cpp
  src/magnet_assignment.cpp
  src/message.cpp
  src/json.cpp
  src/script.cpp
  src/replay.cpp
  src/command_schedule.cpp
)
target_include_directories(evmc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(evmc_core PUBLIC evmc::protocol)
add_library(evmc::core ALIAS evmc_core)
