cmake_minimum_required(VERSION 3.25)
project(evmc VERSION 0.1.0 DESCRIPTION "ElectroVoxel Mission Control" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(EVMC_BUILD_APP "Build the Qt application" ON)
option(EVMC_BUILD_TESTS "Build the tests" ON)
option(EVMC_BUILD_FIRMWARE "Build the AVR firmware images (needs gcc-avr)" ON)

add_compile_options(-Wall -Wextra)

enable_testing()

add_subdirectory(firmware/common)
add_subdirectory(core)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/CMakeLists.txt)
  add_subdirectory(physics)
endif()
# The ODE physics preview (issue: physics preview) builds on physics/ and core/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/physics/preview/CMakeLists.txt)
  add_subdirectory(physics/preview)
endif()
if(EVMC_BUILD_APP)
  add_subdirectory(app)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/firmware/CMakeLists.txt)
  add_subdirectory(firmware)
endif()
if(EVMC_BUILD_TESTS)
  add_subdirectory(tests)
endif()
