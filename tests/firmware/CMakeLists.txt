evmc_add_gtest(firmware_tests
  SOURCES
    protocol_test.cpp
    frame_fuzz_test.cpp
    logic_fuzz_test.cpp
    transmitter_test.cpp
    cube_test.cpp
    drivers_test.cpp
  LIBS evmc::firmware_logic evmc::chipmodels
  LABELS firmware)

# The AVR images: built and within the ATmega328P's limits (firmware/avr/avr_images.cmake).
get_property(evmc_avr_size_check GLOBAL PROPERTY EVMC_AVR_SIZE_CHECK)
if(evmc_avr_size_check)
  add_test(NAME firmware_avr_image_sizes COMMAND ${CMAKE_COMMAND} ${evmc_avr_size_check})
  evmc_label(LABELS firmware TESTS firmware_avr_image_sizes)
endif()

evmc_label_rest()
