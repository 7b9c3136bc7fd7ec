find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets LinguistTools)

set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

# The command-line mode (app/cli, one file per command). Commands run under a QCoreApplication;
# those that draw plots get an offscreen QApplication (see Command::needs in cli.h). Never GL,
# except `render`, which asks for a display.
file(GLOB EVMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.h)
add_library(evmc_cli STATIC ${EVMC_CLI_SOURCES})
target_include_directories(evmc_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_cli PUBLIC evmc::core Qt6::Core Qt6::Gui Qt6::Widgets)
# The force commands (cmd_forces.cpp, plot_forces.cpp): the physics library and QCustomPlot, which
# needs PrintSupport found first.
find_package(Qt6 6.4 REQUIRED COMPONENTS PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
target_link_libraries(evmc_cli PUBLIC evmc::physics QCustomPlotQt6::QCustomPlotQt6 Qt6::PrintSupport)

# The link to the transmitter (app/link): the host side of the wire protocol over a Port
# (QSerialPort, or an in-memory mock in the tests).
find_package(Qt6 6.4 REQUIRED COMPONENTS SerialPort)
file(GLOB EVMC_LINK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/link/*.h)
add_library(evmc_link STATIC ${EVMC_LINK_SOURCES})
target_include_directories(evmc_link PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_link PUBLIC evmc::core evmc::protocol Qt6::Core Qt6::SerialPort)
target_link_libraries(evmc_cli PUBLIC evmc_link)

# The physics preview (cmd_simulate.cpp; the GUI's preview and forces docks get it through evmc_cli).
target_link_libraries(evmc_cli PUBLIC evmc::preview)

# The GUI's document model (project files, undo commands; no widgets, no GL) and the OpenGL
# renderer (shared by the viewport and `evmc render`), each a library of its own so tests and the
# CLI use them without a window. The built-in scripts and shapes are embedded (resources/evmc.qrc).
file(GLOB EVMC_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/model/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/model/*.h)
add_library(evmc_gui_model STATIC ${EVMC_MODEL_SOURCES} ${PROJECT_SOURCE_DIR}/resources/evmc.qrc)
target_include_directories(evmc_gui_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_gui_model PUBLIC evmc::core Qt6::Core Qt6::Gui)
file(GLOB EVMC_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/render/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/render/*.h)
add_library(evmc_render STATIC ${EVMC_RENDER_SOURCES})
target_include_directories(evmc_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_render PUBLIC evmc_gui_model Qt6::Gui Qt6::OpenGL)
target_link_libraries(evmc_cli PUBLIC evmc_render evmc_gui_model)
target_compile_definitions(evmc_cli PUBLIC EVMC_VERSION="${PROJECT_VERSION}")

# The desktop application (app/gui).
file(GLOB EVMC_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.h)
add_library(evmc_gui STATIC ${EVMC_GUI_SOURCES})
target_include_directories(evmc_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evmc_gui PUBLIC evmc_cli evmc_render evmc_gui_model Qt6::Widgets Qt6::OpenGLWidgets)

add_executable(evmc main.cpp)
target_link_libraries(evmc PRIVATE evmc_gui evmc_cli)

# Translations: lupdate scans app/ and core/ (core marks its messages with
# QT_TRANSLATE_NOOP("evmc::core", ...)); the .qm files are embedded under :/i18n.
# `cmake --build <dir> --target update_translations` refreshes translations/*.ts.
file(GLOB_RECURSE EVMC_TR_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h
  ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h)
set(EVMC_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/evmc_de.ts
  ${PROJECT_SOURCE_DIR}/translations/evmc_fr.ts
  ${PROJECT_SOURCE_DIR}/translations/evmc_ja.ts
  ${PROJECT_SOURCE_DIR}/translations/evmc_zh_CN.ts)
# lupdate cannot expand core's EVMC_MSG macro, so its texts (and those of the other Qt-free
# libraries) are first collected into a generated file of explicit QT_TRANSLATE_NOOPs.
file(GLOB_RECURSE EVMC_MSG_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/*.cpp ${PROJECT_SOURCE_DIR}/core/*.h
  ${PROJECT_SOURCE_DIR}/physics/*.cpp ${PROJECT_SOURCE_DIR}/physics/*.h)
set(EVMC_MSG_FILE ${CMAKE_CURRENT_BINARY_DIR}/lupdate/library_messages.cpp)
set(EVMC_MSG_SCRIPT ${PROJECT_SOURCE_DIR}/translations/extract_messages.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} -DOUT=${EVMC_MSG_FILE} -P ${EVMC_MSG_SCRIPT} ${EVMC_MSG_SOURCES})
add_custom_command(OUTPUT ${EVMC_MSG_FILE}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EVMC_MSG_FILE} -P ${EVMC_MSG_SCRIPT} ${EVMC_MSG_SOURCES}
  DEPENDS ${EVMC_MSG_SOURCES} ${EVMC_MSG_SCRIPT} VERBATIM)
add_custom_target(evmc_library_messages DEPENDS ${EVMC_MSG_FILE})
qt_add_translations(evmc TS_FILES ${EVMC_TS_FILES} SOURCES ${EVMC_TR_SOURCES} ${EVMC_MSG_FILE}
  LUPDATE_OPTIONS -no-obsolete -locations none)
add_dependencies(evmc_lupdate evmc_library_messages)
