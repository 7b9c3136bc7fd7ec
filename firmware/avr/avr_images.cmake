message(STATUS "AVR images: not yet")
