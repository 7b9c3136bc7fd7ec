# The layer check of cmake/Layers.cmake: a tiny project that breaks a rule must fail to configure
# with a message naming the rule; the same project without the break configures.
foreach(case clean violation qt_below_app foreign_include)
  add_test(NAME layers.${case}
    COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/fixture
            -DMODULES=${PROJECT_SOURCE_DIR}/cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case}
            -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
endforeach()


# The build options configure on their own: without the app, and without the tests (a full
# build of each is done by hand; configuring is what broke before, with 32 errors).
foreach(option APP TESTS)
  add_test(NAME build_options.${option}_off_configures
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${CMAKE_CURRENT_BINARY_DIR}/${option}_off -G ${CMAKE_GENERATOR}
            -DEVMC_BUILD_${option}=OFF)
  set_tests_properties(build_options.${option}_off_configures PROPERTIES LABELS unit
                       FAIL_REGULAR_EXPRESSION "CMake Error;Layering violations")
endforeach()

evmc_label_rest()
