# The translated texts both front ends show: core's messages and diagnostics, language selection.
evmc_add_library(text DIR ${CMAKE_CURRENT_SOURCE_DIR}
  SOURCES src/core_text.cpp src/language.cpp include/evmc/text/core_text.h include/evmc/text/language.h
  PUBLIC evmc::core Qt6::Core)
