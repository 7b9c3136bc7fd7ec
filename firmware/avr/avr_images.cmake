# Included from firmware/CMakeLists.txt: the AVR images as an ExternalProject (firmware/avr), when
# avr-gcc and arduino-core-avr are there. Without them the host build goes on unchanged.
set(EVMC_ARDUINO_AVR /usr/share/arduino/hardware/arduino/avr CACHE PATH "Debian arduino-core-avr (cores/, variants/, libraries/)")
if(NOT EVMC_BUILD_FIRMWARE)
  message(STATUS "AVR firmware images: off (EVMC_BUILD_FIRMWARE=OFF)")
  return()
endif()
find_program(EVMC_AVR_GXX avr-g++)
find_program(EVMC_AVR_SIZE avr-size)
if(NOT EVMC_AVR_GXX OR NOT EVMC_AVR_SIZE OR NOT EXISTS ${EVMC_ARDUINO_AVR}/cores/arduino/Arduino.h OR NOT EXISTS /usr/lib/avr/include/avr/io.h)
  # In CI (CI=true) the declared dependencies must be there: a quiet skip would drop the tests.
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "AVR firmware images: CI=true but gcc-avr, avr-libc or arduino-core-avr is missing (tools/dev deps)")
  endif()
  message(STATUS "AVR firmware images: skipped (needs the Debian packages gcc-avr, avr-libc, arduino-core-avr)")
  return()
endif()

include(ExternalProject)
set(EVMC_AVR_BINARY_DIR ${CMAKE_BINARY_DIR}/firmware/avr)
ExternalProject_Add(evmc_avr_images
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/avr
  BINARY_DIR ${EVMC_AVR_BINARY_DIR}
  CMAKE_ARGS
    -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/avr/avr-toolchain.cmake
    -DCMAKE_BUILD_TYPE=MinSizeRel
    -DEVMC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DARDUINO_AVR=${EVMC_ARDUINO_AVR}
  CMAKE_GENERATOR ${CMAKE_GENERATOR}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON       # the firmware sources live outside the sub-project: let it decide
  BUILD_BYPRODUCTS ${EVMC_AVR_BINARY_DIR}/evmc-transmitter.elf ${EVMC_AVR_BINARY_DIR}/evmc-cube.elf)
message(STATUS "AVR firmware images: ${EVMC_AVR_BINARY_DIR}/evmc-{transmitter,cube}.{elf,hex}")

# For tests/firmware: the size check of both images (flash leaving the bootloader its 2 KB,
# static RAM leaving the stack its headroom).
set_property(GLOBAL PROPERTY EVMC_AVR_SIZE_CHECK
  -DAVR_SIZE=${EVMC_AVR_SIZE}
  "-DIMAGES=${EVMC_AVR_BINARY_DIR}/evmc-transmitter.elf\;${EVMC_AVR_BINARY_DIR}/evmc-cube.elf"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/avr/check_size.cmake)
