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

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(EVMC_BUILD_APP "Build the Qt application (evmc) and its libraries" ON)
option(EVMC_BUILD_TESTS "Build the tests" ON)
option(EVMC_BUILD_FIRMWARE "Build the AVR firmware images (needs gcc-avr, avr-libc, arduino-core-avr)" ON)
option(EVMC_BUILD_TXSIM "Build evmc-txsim, the transmitter image in simavr (needs libsimavr-dev)" ON)
if(EVMC_BUILD_TXSIM AND NOT EVMC_BUILD_FIRMWARE)
  message(STATUS "EVMC_BUILD_TXSIM needs EVMC_BUILD_FIRMWARE: evmc-txsim is not built")
  set(EVMC_BUILD_TXSIM OFF)
endif()

include(CompilerConfig)
include(Sanitizers)
include(Layers)

enable_testing()

add_subdirectory(firmware/common)
add_subdirectory(core)
add_subdirectory(physics)
add_subdirectory(firmware)
if(EVMC_BUILD_APP)
  add_subdirectory(app)
endif()
if(EVMC_BUILD_TESTS)
  add_subdirectory(tests)
endif()

evmc_check_layers()
include(Install)
