# Every core/src/*.cpp belongs to the library (one main type per file).
file(GLOB EVMC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(evmc_core STATIC ${EVMC_CORE_SOURCES})
target_include_directories(evmc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(evmc_core PUBLIC evmc::protocol)
add_library(evmc::core ALIAS evmc_core)
