# The physics preview: the library (no Qt), the dock (offscreen Qt, no GL) and `evmc simulate`.
evmc_add_gtest(preview_tests SOURCES preview_test.cpp LIBS evmc::preview evmc::core)

if(EVMC_BUILD_APP)
  find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
  evmc_add_gtest(preview_dock_tests SOURCES preview_dock_test.cpp forces_dock_test.cpp LIBS evmc::gui Qt6::Test)
endif()

if(EVMC_BUILD_APP)
  set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
  set(SCRIPTS ${PROJECT_SOURCE_DIR}/resources/scripts)
  # What the physics says of the paper's schedules (docs/preview.md): with the paper's mu the air-table
# traversal rebounds off the destination and is not caught on the 1.03 s schedule; the rest catch.
  add_test(NAME preview.paper_table COMMAND ${EXPECT} 0 "5 of 6 cases caught on the paper's schedules" $<TARGET_FILE:evmc> simulate --paper-table)
  add_test(NAME preview.paper_table_traversal COMMAND ${EXPECT} 0 "air-table traversal +1.03 +0.409 +- +- .* overshot" $<TARGET_FILE:evmc> simulate --paper-table)
  add_test(NAME preview.gravity_fails COMMAND ${EXPECT} 3 "cube 2 did not reach its destination" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --env gravity)
  # The default schedule's Catch phase starts 0.34 s after the mover lands; it has rebounded by then.
  add_test(NAME preview.airtable_traversal COMMAND ${EXPECT} 3 "step 1: cube 3 traversal: overshot  cube 3 reached its destination but was not caught" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/traversal.json --env airtable --out ${CMAKE_CURRENT_BINARY_DIR}/telemetry.csv --plot ${CMAKE_CURRENT_BINARY_DIR}/angle.png)
  add_test(NAME preview.pendulum COMMAND ${EXPECT} 0 "2-link pendulum: arrives at" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --step 1 --pendulum)
  add_test(NAME preview.dt_halved COMMAND ${EXPECT} 0 "caught at 1.2[12][0-9] s \\(swing 0.57[01] s" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --dt 0.0001)
  add_test(NAME preview.bad_dt COMMAND ${EXPECT} 2 "--dt '0' is not a step" $<TARGET_FILE:evmc> simulate ${SCRIPTS}/pivot.json --dt 0)
  # The physical core (magnetized rods, real windings; weaker, saturating forces): the same traversal
  # lands slower and is caught.
  add_test(NAME preview.physical_core_traversal COMMAND ${EXPECT} 0 "step 1: cube 3 traversal: caught  caught at 0.82[0-9] s \\(swing 0.70[0-9] s" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/traversal.json --env airtable --core physical)
  # A calibrated mu(I) from a fit.json: a constant fit of 874 is the paper's law, outcome for outcome.
  add_test(NAME preview.fitted_mu COMMAND ${EXPECT} 3 "overshot  cube 3 reached its destination but was not caught: it arrived at 208 deg/s" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/traversal.json --env airtable --fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit-constant-874.json)
  # --paper-table with --fit adds the calibrated mu(I) as a third core; a constant 874 is the paper's law.
  add_test(NAME preview.paper_table_fit COMMAND ${EXPECT} 0 "7 of 9 cases caught on the paper's schedules" $<TARGET_FILE:evmc>
    simulate --paper-table --fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit-constant-874.json)
  # The paper table's columns line up in every language, as a terminal shows them (wide characters
  # take two columns): English, and Japanese with its translated headers and case names.
  foreach(_lang en ja)
    set(_wide "")
    if(_lang STREQUAL "ja")
      set(_wide "--expect-wide")
    endif()
    add_test(NAME preview.paper_table_aligned_${_lang} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_table_aligned.py
             ${_wide} $<TARGET_FILE:evmc> simulate --paper-table --fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit-constant-874.json)
    set_tests_properties(preview.paper_table_aligned_${_lang} PROPERTIES ENVIRONMENT
                         "QT_QPA_PLATFORM=none-at-all;DISPLAY=;LANG=C.UTF-8;LC_ALL=C.UTF-8;LANGUAGE=${_lang};XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/empty-config")
  endforeach()
  # The margins' maneuver kinds and outcomes in the user's language (German from LANG; an empty
  # settings folder so that no language chosen in Settings overrides it).
  add_test(NAME preview.margins_translated COMMAND ${EXPECT} 0 "Traverse +0/1 gefangen .*(übers Ziel hinaus|Scharnier geöffnet): 1" $<TARGET_FILE:evmc>
    simulate --margins 1 --env airtable)
  set_tests_properties(preview.margins_translated PROPERTIES ENVIRONMENT
                       "QT_QPA_PLATFORM=none-at-all;DISPLAY=;LANG=de_DE.UTF-8;LC_ALL=de_DE.UTF-8;LANGUAGE=de;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/empty-config")
  # The physical and calibrated tables end at 1.2 A: no silent F ~ I^2 beyond them.
  add_test(NAME preview.current_above_table COMMAND ${EXPECT} 2 "--current-scale 1.5 drives the magnets at 1.8 A; the physical core is known up to 1.2 A only" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --core physical --current-scale 1.5)
  add_test(NAME preview.bad_fit COMMAND ${EXPECT} 2 "cannot open" $<TARGET_FILE:evmc> simulate ${SCRIPTS}/pivot.json --fit ${CMAKE_CURRENT_BINARY_DIR}/missing-fit.json)
  add_test(NAME preview.fit_and_core COMMAND ${EXPECT} 2 "give --core or --fit, not both" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit-constant-874.json --core physical)
  add_test(NAME preview.bad_core COMMAND ${EXPECT} 2 "--core 'iron' is not mu or physical" $<TARGET_FILE:evmc> simulate ${SCRIPTS}/pivot.json --core iron)
  add_test(NAME preview.bad_env COMMAND ${EXPECT} 2 "--env 'moon' is not microgravity, airtable or gravity" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --env moon)
  add_test(NAME preview.bad_step COMMAND ${EXPECT} 2 "--step '7' is not a step of" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/pivot.json --step 7)
  add_test(NAME preview.airtable_out_of_plane COMMAND ${EXPECT} 2 "step 5: the air table turns cubes about Z only; cube 3 turns about Y" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/four-cube-demo.json --env airtable)
  # The planner's 19-cube script: every maneuver caught (exit 0).
  add_test(NAME preview.chair_to_table COMMAND ${EXPECT} 0 "19 cubes, microgravity, [0-9]+ step\\(s\\) simulated" $<TARGET_FILE:evmc>
    simulate ${SCRIPTS}/chair-to-table.json)
  add_test(NAME preview.shape_not_script COMMAND ${EXPECT} 2 "has no maneuvers to simulate" $<TARGET_FILE:evmc>
    simulate ${PROJECT_SOURCE_DIR}/resources/shapes/chair.json)
  add_test(NAME preview.missing_file COMMAND ${EXPECT} 2 "no-such-file.json" $<TARGET_FILE:evmc> simulate no-such-file.json)
endif()

evmc_label_rest()
