# The documented interfaces against evmc: the JSON schemas of docs/schemas against the built-in
# files and run-script's output (validate_schemas.py), and the documented rules (docs_checker.py).
# Debian's python3-jsonschema serves /usr/bin/python3; another python3 on the PATH is taken only if
# it has jsonschema and Debian's has not.
if(TARGET evmc)
  find_program(EVMC_PATH_PYTHON3 python3)
  set(EVMC_SCHEMA_PYTHON "")
  foreach(candidate /usr/bin/python3 ${EVMC_PATH_PYTHON3})
    if(NOT EVMC_SCHEMA_PYTHON AND EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import jsonschema" RESULT_VARIABLE has_jsonschema OUTPUT_QUIET ERROR_QUIET)
      if(has_jsonschema EQUAL 0)
        set(EVMC_SCHEMA_PYTHON ${candidate})
      endif()
    endif()
  endforeach()
  if(NOT EVMC_SCHEMA_PYTHON)
    # The test then fails and says which package is missing.
    set(EVMC_SCHEMA_PYTHON python3)
  endif()
  add_test(NAME schema.builtin_files_and_outputs
           COMMAND ${EVMC_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_schemas.py $<TARGET_FILE:evmc> ${PROJECT_SOURCE_DIR})
  # A checker written from docs/script-format.md and docs/magnets.md alone replays the built-in
  # scripts and compares every field of run-script's JSON with its own result.
  add_test(NAME schema.docs_checker_agrees_with_run_script
           COMMAND ${EVMC_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/docs_checker.py $<TARGET_FILE:evmc> ${PROJECT_SOURCE_DIR}/resources/scripts
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/rotated-timed.json ${PROJECT_SOURCE_DIR}/tests/cli/data/illegal-step.json)
  set_tests_properties(schema.builtin_files_and_outputs schema.docs_checker_agrees_with_run_script PROPERTIES
                       LABELS unit ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=")
endif()
