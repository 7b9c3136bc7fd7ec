# Shared between the app (host C++20) and the AVR firmware (avr-gcc, C++11, no STL).
add_library(evmc_protocol STATIC command.cpp crc16.cpp cobs.cpp frame.cpp messages.cpp
  message_names.cpp)  # host only: not in the AVR images
# Included as "firmware/common/command.h" from the repository root.
target_include_directories(evmc_protocol PUBLIC ${PROJECT_SOURCE_DIR})
add_library(evmc::protocol ALIAS evmc_protocol)
