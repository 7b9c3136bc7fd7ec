# The wire protocol, shared between the app (host C++20) and the AVR firmware (avr-gcc, C++11,
# no STL): 16-bit commands, frames, CRC, COBS, message types. message_names.cpp is host only (the
# AVR images list their sources in firmware/avr).
evmc_add_library(protocol DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES src/command.cpp src/crc16.cpp src/cobs.cpp src/frame.cpp src/messages.cpp src/message_names.cpp)
