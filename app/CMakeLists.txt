find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The command-line mode (app/cli, one file per command). Commands run under a QCoreApplication;
# those that draw plots get an offscreen QApplication (see Command::needs in cli.h). Never GL,
# except `render`, which asks for a display.
file(GLOB EVMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_library(evmc_cli STATIC ${EVMC_CLI_SOURCES})
target_include_directories(evmc_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_cli PUBLIC evmc::core Qt6::Core Qt6::Gui Qt6::Widgets)
target_compile_definitions(evmc_cli PUBLIC EVMC_VERSION="${PROJECT_VERSION}")

# The desktop application (app/gui).
file(GLOB EVMC_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
add_library(evmc_gui STATIC ${EVMC_GUI_SOURCES})
target_include_directories(evmc_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_gui PUBLIC evmc_cli Qt6::Widgets)

add_executable(evmc main.cpp)
target_link_libraries(evmc PRIVATE evmc_gui evmc_cli)
