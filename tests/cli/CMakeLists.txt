# The command-line mode, run as a user runs it: exit codes and messages.
set(EVMC $<TARGET_FILE:evmc>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(RES ${PROJECT_SOURCE_DIR}/resources)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(evmc_cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} ${regex} ${EVMC} ${ARGN})
  # No display is needed: the headless mode must not touch a platform plugin.
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=")
endfunction()

evmc_cli_test(help 0 "run-script" --help)
# A command's help names it as one types it, not the program's path.
evmc_cli_test(simulate_help_names_the_command 0 "^Usage: evmc simulate \\[options\\] FILE" simulate --help)
evmc_cli_test(forces_help_names_the_command 0 "^Usage: evmc forces sweep \\[options\\]" forces sweep --help)
evmc_cli_test(unknown_command 2 "unknown command 'frobnicate'" frobnicate)
evmc_cli_test(encode 0 "^175	0x00AF$" encode 2 11 -1)
evmc_cli_test(encode_bad_magnet 2 "MAGNET '13' is not a magnet ID" encode 2 13 1)
evmc_cli_test(encode_bad_arity 2 "three arguments" encode 2)
evmc_cli_test(decode 0 "cube 2 magnet 11 polarity -1" decode 175)
evmc_cli_test(decode_hex 0 "cube 2 magnet 11 polarity -1" decode 0x00AF)
evmc_cli_test(decode_control 0 "ALL_OFF for every cube" decode 0x8000)
evmc_cli_test(decode_invalid 2 "cube ID 0 in a magnet command" decode 0)
evmc_cli_test(decode_not_a_number 2 "VALUE 'abc' is not a 16-bit word" decode abc)
evmc_cli_test(run_pivot 0 "pivot \\(180 degrees\\) on cube 1.*cell \\(1, 0, 0\\) -> \\(0, 1, 0\\)" run-script ${RES}/scripts/pivot.json)
evmc_cli_test(run_traversal_json 0 "\"kind\": \"traversal\"" run-script ${RES}/scripts/traversal.json --format json)
evmc_cli_test(run_demo_csv 0 "^5,Release,6\\.500,3,[0-9]+,0,255,catch," run-script ${RES}/scripts/four-cube-demo.json --format csv)
evmc_cli_test(run_bad_format 2 "--format 'xml' is not text, json or csv" run-script ${RES}/scripts/pivot.json --format xml)
evmc_cli_test(run_missing_file 2 "nope.json: cannot open the file" run-script nope.json)
evmc_cli_test(run_illegal_step 1 "step 2 \\(cube 2 about Y CW, line 5\\) is illegal: cube 2 has no face neighbour" run-script ${BAD}/illegal-step.json)
evmc_cli_test(run_illegal_prints_what_ran 1 "Step 1 at 0.000 s" run-script ${BAD}/illegal-step.json)
evmc_cli_test(check_ok 0 "OK \\(19 cubes, 0 maneuvers\\)" check ${RES}/shapes/chair.json)
evmc_cli_test(check_errors 2 "broken.json:5:30: cubes\\[1\\].cell\\[2\\]: expected a whole number" check ${BAD}/broken.json)
evmc_cli_test(check_csv_errors 2 "broken.csv:3:1: expected 3, 6 or 7 fields" check ${BAD}/broken.csv)
evmc_cli_test(check_illegal 1 "illegal-step.json:5:5: maneuvers\\[1\\]: cube 2 has no face neighbour" check ${BAD}/illegal-step.json)
evmc_cli_test(plan_chair_to_table 0 "Plan: reached the target. [1-9] maneuvers" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --anywhere --time 5 --out ${CMAKE_CURRENT_BINARY_DIR}/chair-to-table.json)
evmc_cli_test(plan_capped 3 "stopped at the move cap" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --cap 3 --out ${CMAKE_CURRENT_BINARY_DIR}/capped.json)
evmc_cli_test(plan_bad_cap 2 "--cap 'x' is not a positive whole number" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --cap x --out ${CMAKE_CURRENT_BINARY_DIR}/bad.json)
evmc_cli_test(plan_bad_time 2 "--time '-1' is not a number of seconds between 0 and 86400" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --time -1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad.json)
# --time is the whole budget in processor time, and the summary says which clock it reports.
evmc_cli_test(plan_time_is_processor_time 0 "Plan: reached the target.*s processor time, [0-9.]+ s wall clock" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --time 2 --out ${CMAKE_CURRENT_BINARY_DIR}/chair-to-table-2s.json)
evmc_cli_test(plan_stats_lower_bound 0 "Lower bound: 19 maneuvers .*the plan has [0-9.]+ times that" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --time 1 --stats --out ${CMAKE_CURRENT_BINARY_DIR}/chair-to-table-stats.json)
# The difference from the bound split into the choice of cells and the ways.
evmc_cli_test(plan_stats_end_cells 0 "Of the difference: [0-9]+ maneuvers from which cube goes to which cell .*it: [0-9]+\\), [0-9]+ from the ways" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --time 1 --stats --out ${CMAKE_CURRENT_BINARY_DIR}/chair-to-table-cells.json)
evmc_cli_test(plan_bad_seed 2 "--seed 'x' is not a positive whole number" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json --seed x --out ${CMAKE_CURRENT_BINARY_DIR}/bad.json)
evmc_cli_test(plan_bad_chromosome_format 2 "--chromosome-format 'long' is not short or full" plan --spoc3 ${BAD} --chromosome x.txt --chromosome-format long --out ${CMAKE_CURRENT_BINARY_DIR}/bad.json)
# Two 2-cube shapes a million cells apart on every axis: refused up front, the grid's limit named.
evmc_cli_test(plan_far_apart_refused 2 "span 1000001 x 1000001 x 1000001 cells.*more than its limit of 4194304" plan --from ${BAD}/plan-near.json --to ${BAD}/plan-far.json --out ${CMAKE_CURRENT_BINARY_DIR}/far.json)
evmc_cli_test(plan_needs_out 2 "plan needs --out PLAN.json" plan --from ${RES}/shapes/chair.json --to ${RES}/shapes/table.json)
# The exported SpOC-3 decision vector, replayed by an evaluator written from SpOC-3's rules alone.
add_test(NAME cli.plan_spoc3_iss_replays_in_spoc3_order
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spoc3_roundtrip.sh ${EVMC} ${PROJECT_SOURCE_DIR}/tools/spoc3_eval.py
                 ${PROJECT_SOURCE_DIR}/../shared/benchmarks/spoc3/ISS ${CMAKE_CURRENT_BINARY_DIR}/spoc3-iss)
set_tests_properties(cli.plan_spoc3_iss_replays_in_spoc3_order PROPERTIES SKIP_RETURN_CODE 77
                     ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=")
# Every kind of output on a full and on a read-only file system (a tmpfs; skipped where none can be
# mounted). Plots need the offscreen platform, `render` the test run's display, `stream --log` the
# emulator on a pty.
add_test(NAME cli.full_disk_keeps_old_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh ${EVMC} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/full-disk
                 $<TARGET_FILE:evmc-txemu>)
set_tests_properties(cli.full_disk_keeps_old_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# A failed save's reason comes in the user's language, the core's part too (German from LANG; an
# empty settings folder so that no language chosen in Settings overrides it).
evmc_cli_test(table_save_failure_translated 3 "die Tabelle kann nicht gespeichert werden: .*no-such-folder/table.csv: die Datei kann nicht geschrieben werden: ihr Ordner existiert nicht"
              forces table --gap 0.5:2:0.5 --current 0:1.2:0.6 --out ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/table.csv)
set_tests_properties(cli.table_save_failure_translated PROPERTIES ENVIRONMENT
                     "QT_QPA_PLATFORM=none-at-all;DISPLAY=;LANG=de_DE.UTF-8;LC_ALL=de_DE.UTF-8;LANGUAGE=de;XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/empty-config")

# The reliability review's reproducers (data/reproducers/README.md): hostile and odd input gets a
# clear message naming the file and place, promptly.
set(REPRO ${BAD}/reproducers)
evmc_cli_test(check_bom_json 0 "OK \\(2 cubes, 1 maneuvers\\)" check ${REPRO}/bom-pivot.json)
evmc_cli_test(check_bom_csv 0 "OK \\(19 cubes, 0 maneuvers\\)" check ${REPRO}/bom-chair.csv)
evmc_cli_test(calibrate_huge_current 2 "nan-calibrate-huge-current.csv:4:1: current_A: the current 1e308 A is out of range \\(0 to 10 A\\)"
              forces calibrate ${REPRO}/nan-calibrate-huge-current.csv --out ${CMAKE_CURRENT_BINARY_DIR}/nan-fit.json)
evmc_cli_test(calibrate_gap_1000mm 2 "hang-calibrate-gap-1000mm.csv:4:2: gap_mm: the gap 1000 mm is out of range \\(above 0, up to 60 mm\\)"
              forces calibrate ${REPRO}/hang-calibrate-gap-1000mm.csv)
evmc_cli_test(sweep_gap_out_of_range 2 "--gap: the gap 300 mm is out of range \\(above 0, up to 60 mm\\)" forces sweep --gap 1,300)
evmc_cli_test(sweep_current_out_of_range 2 "--current: the current 1e\\+308 A is out of range" forces sweep --gap 1 --current 1e308)
evmc_cli_test(table_current_out_of_range 2 "--current: the current 20 A is out of range"
              forces table --gap 1:2:1 --current 0,20 --out ${CMAKE_CURRENT_BINARY_DIR}/never.csv)
# forces phase-sweep: its CSV against forces sweep at phase 0, the phases, the quotients, the spread
# at 10 and 160 per turn (forces_phase_sweep.sh); bad arguments named, exit 2, before any sum.
add_test(NAME cli.forces_phase_sweep
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/forces_phase_sweep.sh ${EVMC} ${CMAKE_CURRENT_BINARY_DIR}/phase-sweep)
set_tests_properties(cli.forces_phase_sweep PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=" TIMEOUT 120)
# forces synthesize: each row's sigma_N, and the weighted fit it makes (forces_synthesize.sh).
add_test(NAME cli.forces_synthesize_writes_sigma
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/forces_synthesize.sh ${EVMC} ${CMAKE_CURRENT_BINARY_DIR}/synthesize)
set_tests_properties(cli.forces_synthesize_writes_sigma PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=none-at-all;DISPLAY=" TIMEOUT 120)
evmc_cli_test(phase_sweep_bad_steps 2 "--steps '1' is not a whole number of 2 to 3600" forces phase-sweep --steps 1)
evmc_cli_test(phase_sweep_bad_per_turn 2 "--per-turn '2.5' is not a whole number of 3 to 2500 \\(at most 2 million elements per coil of 800 turns\\)"
              forces phase-sweep --per-turn 2.5)
evmc_cli_test(phase_sweep_gap_out_of_range 2 "--gap: the gap 100 mm is out of range \\(above 0, up to 60 mm\\)" forces phase-sweep --gap 100)
evmc_cli_test(phase_sweep_overlap 2 "at a gap of -1 mm: .*overlap" forces phase-sweep --gap -1)
evmc_cli_test(phase_sweep_physical_core 2 "--core physical has no Ampere sum" forces phase-sweep --core physical)
evmc_cli_test(phase_sweep_plot_extension 2 "plot file 'phase.svg' must end in .png or .pdf" forces phase-sweep --plot phase.svg)
evmc_cli_test(sweep_plot_extension 2 "plot file 'forces.svg' must end in .png or .pdf" forces sweep --plot forces.svg)
evmc_cli_test(phase_sweep_no_method_option 2 "Unknown option 'method'" forces phase-sweep --method loops)
set_tests_properties(cli.phase_sweep_bad_steps cli.phase_sweep_bad_per_turn cli.phase_sweep_gap_out_of_range
                     cli.phase_sweep_plot_extension cli.sweep_plot_extension
                     PROPERTIES TIMEOUT 30)
# A range error comes before any computation: seconds, not minutes.
set_tests_properties(cli.calibrate_gap_1000mm cli.sweep_gap_out_of_range PROPERTIES TIMEOUT 30)
# Errors that come after parsing still name the file and the place.
evmc_cli_test(simulate_airtable_names_the_step 2 "airtable-y-pivot.json:17:5: maneuvers\\[0\\]: step 1: the air table turns cubes about Z only"
              simulate ${BAD}/airtable-y-pivot.json --env airtable)
evmc_cli_test(plan_cube_count_names_the_files 2 "--from .*pivot.json, --to .*chair.json: the start has 2 cubes but the target 19 cells"
              plan --from ${RES}/scripts/pivot.json --to ${RES}/shapes/chair.json --out ${CMAKE_CURRENT_BINARY_DIR}/never.json)
evmc_cli_test(simulate_too_many_cubes 2 "slab-1001.json has 1001 cubes. simulate handles at most 1000"
              simulate ${BAD}/slab-1001.json)


# A file with more errors than a reader keeps (core::kMaxErrorsPerFile): the summary counts them
# all, not the ones printed (200 lines of three bad fields each).
set(_many_bad "x,y,z\n")
foreach(_k RANGE 1 200)
  string(APPEND _many_bad "a,b,c\n")
endforeach()
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/many-bad.csv "${_many_bad}")
evmc_cli_test(check_counts_every_error 2 "many-bad.csv: 600 errors$" check
              ${CMAKE_CURRENT_BINARY_DIR}/many-bad.csv)

evmc_label_rest()
