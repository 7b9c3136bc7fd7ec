# The layer check of cmake/Layers.cmake: a tiny project that breaks a rule must fail to configure
# with a message naming the rule; the same project without the break configures.
foreach(case clean violation qt_below_app foreign_include)
  add_test(NAME layers.${case}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture
            -DMODULES=${PROJECT_SOURCE_DIR}/cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case}
            -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
endforeach()

evmc_label_rest()
