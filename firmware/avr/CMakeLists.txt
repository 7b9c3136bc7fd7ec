# The AVR images (transmitter and cube) for the Arduino Nano, built by avr-gcc over Debian's
# arduino-core-avr. A separate CMake project (an ExternalProject of the main build) so the host
# toolchain and flags never mix with the AVR ones.
cmake_minimum_required(VERSION 3.25)
project(evmc_avr C CXX ASM)

set(EVMC_SOURCE_DIR "" CACHE PATH "The EVMC repository")
set(ARDUINO_AVR /usr/share/arduino/hardware/arduino/avr CACHE PATH "arduino-core-avr")
find_program(AVR_OBJCOPY avr-objcopy REQUIRED)

set(MCU_FLAGS -mmcu=atmega328p -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_AVR_NANO -DARDUINO_ARCH_AVR)
# As the Arduino IDE builds: size first, unused sections dropped at link time.
add_compile_options(${MCU_FLAGS} -Os -ffunction-sections -fdata-sections -Wall
  $<$<COMPILE_LANGUAGE:CXX>:-std=gnu++11> $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions>
  $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics> $<$<COMPILE_LANGUAGE:CXX>:-fno-rtti>
  $<$<COMPILE_LANGUAGE:C>:-std=gnu11> $<$<COMPILE_LANGUAGE:ASM>:-x> $<$<COMPILE_LANGUAGE:ASM>:assembler-with-cpp>)
add_link_options(-mmcu=atmega328p -Os -Wl,--gc-sections)

set(CORE ${ARDUINO_AVR}/cores/arduino)
file(GLOB CORE_SOURCES ${CORE}/*.c ${CORE}/*.cpp ${CORE}/*.S)
# The core's main.cpp calls init() (timers for millis()), then our setup() and loop().
add_library(arduino_core STATIC ${CORE_SOURCES}
  ${ARDUINO_AVR}/libraries/SPI/src/SPI.cpp
  ${ARDUINO_AVR}/libraries/Wire/src/Wire.cpp
  ${ARDUINO_AVR}/libraries/Wire/src/utility/twi.c)
# Not SYSTEM: avr-gcc wraps system headers in extern "C", which breaks the C++ ones.
target_include_directories(arduino_core PUBLIC ${CORE} ${ARDUINO_AVR}/variants/eightanaloginputs
  ${ARDUINO_AVR}/libraries/SPI/src ${ARDUINO_AVR}/libraries/Wire/src ${ARDUINO_AVR}/libraries/EEPROM/src)
# The Arduino core is not ours: its warnings are not ours to fix.
target_compile_options(arduino_core PRIVATE -w)
# arduino-core-avr 1.8.7 expects a newer avr-gcc than Debian's 5.4, whose <float.h> lacks
# DECIMAL_DIG in C++; the compiler's own __DECIMAL_DIG__ is the same value.
set_source_files_properties(${CORE}/WString.cpp PROPERTIES COMPILE_DEFINITIONS DECIMAL_DIG=__DECIMAL_DIG__)

set(F ${EVMC_SOURCE_DIR}/firmware)
add_library(evmc_avr_common STATIC
  ${F}/common/src/command.cpp ${F}/common/src/crc16.cpp ${F}/common/src/cobs.cpp ${F}/common/src/frame.cpp
  ${F}/common/src/messages.cpp ${F}/src/drivers/nrf24l01.cpp)
target_include_directories(evmc_avr_common PUBLIC ${F}/common/include ${F}/include)

function(evmc_avr_image name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_link_libraries(${name} PRIVATE evmc_avr_common arduino_core)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:${name}> ${CMAKE_CURRENT_BINARY_DIR}/${name}.hex
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/${name}.hex)
endfunction()

evmc_avr_image(evmc-transmitter main_transmitter.cpp ${F}/src/transmitter/transmitter_controller.cpp)
evmc_avr_image(evmc-cube main_cube.cpp ${F}/src/cube/cube_controller.cpp ${F}/src/cube/magnet_bank.cpp
  ${F}/src/cube/id_console.cpp ${F}/src/drivers/sx1509.cpp ${F}/src/drivers/tb6612fng.cpp)
