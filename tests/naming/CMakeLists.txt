# The naming rule for public data members (docs/architecture.md, Naming; .clang-tidy at the root):
# every app header and every public and private library header through clang-tidy, and a fixture that breaks
# the rule on purpose, so the check is known to catch a camelCase public member.
find_program(EVMC_CLANG_TIDY NAMES clang-tidy-14 clang-tidy)
if(NOT EVMC_CLANG_TIDY)
  # The tests then fail and say that clang-tidy is missing (tools/dev deps installs it).
  set(EVMC_CLANG_TIDY clang-tidy-14)
endif()
set(_naming ${CMAKE_CURRENT_SOURCE_DIR}/check_naming.py --clang-tidy ${EVMC_CLANG_TIDY} --source ${PROJECT_SOURCE_DIR}
            --build ${CMAKE_BINARY_DIR})
add_test(NAME naming.public_members_snake_case COMMAND python3 ${_naming})
add_test(NAME naming.camel_case_member_is_reported
         COMMAND python3 ${_naming} --headers ${CMAKE_CURRENT_SOURCE_DIR}/fixture/camel_member.h)
# Reported: the two camelCase members, with their lines; not reported: the ones that keep the rule.
set_tests_properties(naming.camel_case_member_is_reported PROPERTIES
  PASS_REGULAR_EXPRESSION "camel_member.h:[0-9]+: invalid case style for public member 'openGroups'.*camel_member.h:[0-9]+: invalid case style for public member 'publicCount'.*2 public data member"
  FAIL_REGULAR_EXPRESSION "naming: ok;open_groups';force_N';velocity_m_s';count_';lastCount_';kNone';could not parse")

evmc_label_rest()
