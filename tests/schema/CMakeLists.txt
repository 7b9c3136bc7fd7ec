# The JSON schemas of docs/schemas against the built-in files and evmc's run-script output
# (validate_schemas.py). Debian's python3-jsonschema serves /usr/bin/python3; another python3 on the
# PATH is taken only if it has jsonschema and Debian's has not.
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
  set_tests_properties(schema.builtin_files_and_outputs PROPERTIES LABELS unit ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=")
endif()
