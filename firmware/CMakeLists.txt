# Firmware: host builds of the firmware logic (tests, emulator) and the AVR images.
# firmware/common (evmc_protocol) is added by the top-level CMakeLists.txt.

# The transmitter and cube logic and the drivers, compiled for the host exactly as for the AVR.
evmc_add_library(firmware_logic DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/drivers/nrf24l01.cpp src/drivers/sx1509.cpp src/drivers/tb6612fng.cpp
    src/cube/cube_controller.cpp src/cube/magnet_bank.cpp src/cube/id_console.cpp
    src/transmitter/transmitter_controller.cpp
  PUBLIC evmc::protocol)

# Register-level models of the nRF24L01 and the SX1509: the chips under the driver tests and in
# the simavr runner (host only).
evmc_add_library(chipmodels DIR ${CMAKE_CURRENT_SOURCE_DIR}/chipmodels
  SOURCES src/nrf24l01_model.cpp src/sx1509_model.cpp
  PUBLIC evmc::firmware_logic)

# evmc-txemu: the transmitter and N cubes on a pseudo-terminal (needs no Qt).
add_executable(evmc-txemu emulator/main.cpp emulator/emulator.cpp)
target_link_libraries(evmc-txemu PRIVATE evmc::firmware_logic evmc::compiler_config)

include(avr/avr_images.cmake)

# evmc-txsim: the real transmitter image in simavr with its UART on a pty (EVMC_BUILD_TXSIM, needs
# libsimavr-dev and the AVR images).
if(EVMC_BUILD_TXSIM)
  if(NOT TARGET evmc_avr_images)
    message(FATAL_ERROR "EVMC_BUILD_TXSIM needs the AVR images (EVMC_BUILD_FIRMWARE=ON)")
  endif()
  find_path(EVMC_SIMAVR_INCLUDE sim_avr.h PATH_SUFFIXES simavr)
  find_path(EVMC_SIMAVR_PARTS_INCLUDE uart_pty.h PATH_SUFFIXES simavr/parts)
  find_library(EVMC_SIMAVR_LIB simavr)
  find_library(EVMC_SIMAVR_PARTS_LIB simavrparts)
  if(NOT (EVMC_SIMAVR_INCLUDE AND EVMC_SIMAVR_PARTS_INCLUDE AND EVMC_SIMAVR_LIB AND EVMC_SIMAVR_PARTS_LIB))
    message(FATAL_ERROR "EVMC_BUILD_TXSIM is ON but simavr is missing: install the Debian packages "
                        "simavr, libsimavr-dev and libsimavrparts1 (tools/dev deps), or configure with "
                        "-DEVMC_BUILD_TXSIM=OFF")
  endif()
  add_executable(evmc-txsim simavr/txsim.cpp)
  target_compile_options(evmc-txsim PRIVATE -Wno-missing-field-initializers)  # simavr's C structs
  target_include_directories(evmc-txsim SYSTEM PRIVATE ${EVMC_SIMAVR_INCLUDE} ${EVMC_SIMAVR_PARTS_INCLUDE})
  target_link_libraries(evmc-txsim PRIVATE evmc::chipmodels evmc::compiler_config ${EVMC_SIMAVR_PARTS_LIB} ${EVMC_SIMAVR_LIB} pthread util)
  add_dependencies(evmc-txsim evmc_avr_images)
  set_property(GLOBAL PROPERTY EVMC_TRANSMITTER_ELF ${EVMC_AVR_BINARY_DIR}/evmc-transmitter.elf)
  set_property(GLOBAL PROPERTY EVMC_CUBE_ELF ${EVMC_AVR_BINARY_DIR}/evmc-cube.elf)
endif()
