# The link to the transmitter: the host side of the wire protocol over a Port (QSerialPort, or an
# in-memory mock in the tests), the command schedule's upload, the link's texts.
evmc_add_library(link DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES
    src/link_schedule.cpp src/mock_port.cpp src/serial_port.cpp src/transmitter_link.cpp src/link_text.h
    include/evmc/link/link_schedule.h include/evmc/link/mock_port.h include/evmc/link/port.h
    include/evmc/link/serial_port.h include/evmc/link/transmitter_link.h
  PUBLIC evmc::core evmc::protocol Qt6::Core Qt6::SerialPort)
