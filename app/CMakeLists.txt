find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The command-line mode: Qt Core only, never GL.
add_library(evmc_cli STATIC
  cli/cli.cpp
  cli/core_text.cpp
  cli/cmd_script.cpp
  cli/cmd_encode.cpp
)
target_include_directories(evmc_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_cli PUBLIC evmc::core Qt6::Core)

# The desktop application.
add_library(evmc_gui STATIC
  gui/main_window.cpp
)
target_include_directories(evmc_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_gui PUBLIC evmc_cli Qt6::Widgets)

add_executable(evmc main.cpp)
target_link_libraries(evmc PRIVATE evmc_gui evmc_cli)
target_compile_definitions(evmc PRIVATE EVMC_VERSION="${PROJECT_VERSION}")
