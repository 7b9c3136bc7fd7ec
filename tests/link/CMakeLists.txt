evmc_add_gtest(link_tests
  SOURCES
    link_mock_test.cpp
    link_schedule_test.cpp
  LIBS evmc::link evmc::firmware_logic)

# End to end: the app's link, a socat pty pair (or the fault proxy), the emulator. Needs socat (a
# declared test dependency: fails without it).
evmc_add_gtest(link_e2e_tests
  SOURCES
    link_e2e_test.cpp
    link_faults_e2e_test.cpp
    fault_proxy.cpp
    timeline.cpp
  LIBS evmc::link evmc::core
  LABELS e2e)
target_compile_definitions(link_e2e_tests PRIVATE EVMC_TXEMU="$<TARGET_FILE:evmc-txemu>" EVMC_CLI="$<TARGET_FILE:evmc>")
add_dependencies(link_e2e_tests evmc-txemu evmc)
# Stretch: the same end-to-end test against the real transmitter image running in simavr.
if(TARGET evmc-txsim)
  get_property(evmc_tx_elf GLOBAL PROPERTY EVMC_TRANSMITTER_ELF)
  get_property(evmc_cube_elf GLOBAL PROPERTY EVMC_CUBE_ELF)
  target_compile_definitions(link_e2e_tests PRIVATE EVMC_TXSIM="$<TARGET_FILE:evmc-txsim>" EVMC_TX_ELF="${evmc_tx_elf}"
    EVMC_CUBE_ELF="${evmc_cube_elf}")
  add_dependencies(link_e2e_tests evmc-txsim)
endif()

# The Link dock (offscreen).
evmc_add_gtest(link_dock_tests
  SOURCES link_dock_test.cpp
  LIBS evmc::gui evmc::firmware_logic)

evmc_label_rest()
