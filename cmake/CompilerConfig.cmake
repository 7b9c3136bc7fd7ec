# One interface target with the project's warning set; every EVMC target links it (PRIVATE).
# EVMC_WERROR turns warnings into errors (on in CI, see tools/dev).
option(EVMC_WERROR "Treat compiler warnings as errors" OFF)

# -Wnon-virtual-dtor everywhere but in the firmware and what implements its interfaces (the HAL,
# magnet driver, radio and serial interfaces): the firmware never deletes through a base pointer,
# and a virtual destructor would need operator delete on the AVR, which has no heap.
set(_evmc_firmware_side "$<OR:$<IN_LIST:$<TARGET_PROPERTY:NAME>,evmc_firmware_logic;evmc_chipmodels>,$<IN_LIST:evmc::firmware_logic,$<TARGET_PROPERTY:LINK_LIBRARIES>>,$<IN_LIST:evmc::chipmodels,$<TARGET_PROPERTY:LINK_LIBRARIES>>>")
# -Wconversion everywhere (libraries, executables, tests, benchmarks): an implicit narrowing (double
# to float or int, 64 to 32 bits) is a bug or gets its explicit cast. -Wsign-conversion is left out:
# in the Qt-free libraries alone it asked for about 75 casts of int indices into containers, none a bug.
add_library(evmc_compiler_config INTERFACE)
target_compile_options(evmc_compiler_config INTERFACE
  -Wall -Wextra -Wshadow
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<NOT:${_evmc_firmware_side}>>:-Wnon-virtual-dtor>
  -Wconversion
  $<$<BOOL:${EVMC_WERROR}>:-Werror>)
add_library(evmc::compiler_config ALIAS evmc_compiler_config)
