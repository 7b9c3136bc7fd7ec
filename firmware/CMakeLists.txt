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
