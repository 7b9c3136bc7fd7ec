# One interface target with the project's warning set; every EVMC target links it (PRIVATE).
# EVMC_WERROR turns warnings into errors (on in CI, see tools/dev).
option(EVMC_WERROR "Treat compiler warnings as errors" OFF)

add_library(evmc_compiler_config INTERFACE)
target_compile_options(evmc_compiler_config INTERFACE
  -Wall -Wextra -Wshadow
  $<$<COMPILE_LANGUAGE:CXX>:-Wnon-virtual-dtor>
  $<$<BOOL:${EVMC_WERROR}>:-Werror>)
add_library(evmc::compiler_config ALIAS evmc_compiler_config)
