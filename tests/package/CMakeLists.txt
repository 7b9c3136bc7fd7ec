# The Debian package: made with CPack from this build, unpacked into a scratch root, and the
# installed evmc run from there (no build tree, no source tree).
get_filename_component(_cmake_bin ${CMAKE_COMMAND} DIRECTORY)
add_test(NAME package.deb_installs_and_runs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${_cmake_bin}/cpack ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scratch)
set_tests_properties(package.deb_installs_and_runs PROPERTIES LABELS "e2e;slow" TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=")

evmc_label_rest()
