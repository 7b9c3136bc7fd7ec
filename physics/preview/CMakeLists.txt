# The physics preview (docs/preview.md): ODE rigid bodies for cubes, magnets switched by core's phase
# schedule, forces from the force model's tables. No Qt.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

file(GLOB EVMC_PREVIEW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/*.h)
add_library(evmc_preview STATIC ${EVMC_PREVIEW_SOURCES})
target_include_directories(evmc_preview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(evmc_preview PUBLIC evmc::core PRIVATE PkgConfig::ODE)
# The force tables come from the force model when it is built; without it the preview falls back
# on its own force law (force_law.h) so it never waits for physics/.
if(TARGET evmc::physics)
  target_link_libraries(evmc_preview PUBLIC evmc::physics)
  target_compile_definitions(evmc_preview PUBLIC EVMC_HAVE_FORCE_TABLE=1)
endif()
add_library(evmc::preview ALIAS evmc_preview)
