# Firmware: host builds of the firmware logic (tests, emulator) and the AVR images.
# firmware/common (evmc_protocol) is added by the top-level CMakeLists.txt.

# The transmitter and cube logic and the drivers, compiled for the host exactly as for the AVR.
add_library(evmc_firmware_logic STATIC
  drivers/nrf24l01.cpp drivers/sx1509.cpp drivers/tb6612fng.cpp
  cube/cube_controller.cpp cube/magnet_bank.cpp cube/id_console.cpp
  transmitter/transmitter_controller.cpp)
target_link_libraries(evmc_firmware_logic PUBLIC evmc::protocol)
add_library(evmc::firmware_logic ALIAS evmc_firmware_logic)

# evmc-txemu: the transmitter and N cubes on a pseudo-terminal (needs no Qt).
add_executable(evmc-txemu emulator/main.cpp emulator/emulator.cpp)
target_link_libraries(evmc-txemu PRIVATE evmc::firmware_logic)

include(avr/avr_images.cmake)

# evmc-txsim: the real transmitter image in simavr with its UART on a pty (needs libsimavr-dev and
# the AVR images). Optional: the host build and the other tests do not depend on it.
if(TARGET evmc_avr_images)
  find_path(EVMC_SIMAVR_INCLUDE sim_avr.h PATH_SUFFIXES simavr)
  find_path(EVMC_SIMAVR_PARTS_INCLUDE uart_pty.h PATH_SUFFIXES simavr/parts)
  find_library(EVMC_SIMAVR_LIB simavr)
  find_library(EVMC_SIMAVR_PARTS_LIB simavrparts)
  if(EVMC_SIMAVR_INCLUDE AND EVMC_SIMAVR_PARTS_INCLUDE AND EVMC_SIMAVR_LIB AND EVMC_SIMAVR_PARTS_LIB)
    add_executable(evmc-txsim simavr/txsim.cpp simavr/sim_parts.cpp)
    target_compile_options(evmc-txsim PRIVATE -Wno-missing-field-initializers)  # simavr's C structs
    target_include_directories(evmc-txsim PRIVATE ${EVMC_SIMAVR_INCLUDE} ${EVMC_SIMAVR_PARTS_INCLUDE})
    target_link_libraries(evmc-txsim PRIVATE evmc::firmware_logic ${EVMC_SIMAVR_PARTS_LIB} ${EVMC_SIMAVR_LIB} pthread util)
    add_dependencies(evmc-txsim evmc_avr_images)
    set_property(GLOBAL PROPERTY EVMC_TRANSMITTER_ELF ${EVMC_AVR_BINARY_DIR}/evmc-transmitter.elf)
    set_property(GLOBAL PROPERTY EVMC_CUBE_ELF ${EVMC_AVR_BINARY_DIR}/evmc-cube.elf)
    message(STATUS "evmc-txsim: the transmitter image in simavr")
  elseif("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "evmc-txsim: CI=true but libsimavr-dev is missing (tools/dev deps)")
  else()
    message(STATUS "evmc-txsim: skipped (needs the Debian package libsimavr-dev)")
  endif()
endif()
