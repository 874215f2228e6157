# FMU-level tests: C programs that load the packed FMU through fcm_import
# (tools/fmi_import/) with the helpers of tests/harness/, and tests of the C master `foilcat` itself. Each gets the FMU
# path as its argument and depends on the fmu_package target.

function(fc_fmu_test name)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE fcm_fmutest Threads::Threads m)
  if(TARGET fmu_package)
    add_dependencies(${name} fmu_package)
  endif()
  add_test(NAME fmu.${name} COMMAND ${name} ${FC_FMU_PATH})
  set_tests_properties(fmu.${name} PROPERTIES TIMEOUT 300 LABELS fmu)
endfunction()

fc_fmu_test(test_misuse)
fc_fmu_test(test_parallel)
fc_fmu_test(test_state)
fc_fmu_test(test_import)
fc_fmu_test(test_resources)
fc_fmu_test(test_hull_refusal)
fc_fmu_test(test_sequence)
fc_fmu_test(test_feedthrough)
fc_fmu_test(test_saturation)
fc_fmu_test(test_step_limits)

# The FMI layer sees the model library's public header only: with its include
# directories (the FMU target's where this build makes it, otherwise
# fc_fmi_layer's, which the platform sub-builds' FMU is compiled with) the
# private headers of src/ are not found (public_header.cmake).
if(TARGET FoilingCatamaran)
  set(FC_FMI_INCLUDES $<TARGET_PROPERTY:FoilingCatamaran,INCLUDE_DIRECTORIES>)
else()
  set(FC_FMI_INCLUDES $<TARGET_PROPERTY:fc_fmi_layer,INTERFACE_INCLUDE_DIRECTORIES>)
endif()
add_test(NAME fmu.public_header_only
  COMMAND ${CMAKE_COMMAND} -DCC=${CMAKE_C_COMPILER} "-DINCLUDES=$<JOIN:${FC_FMI_INCLUDES},|>"
          -DPRIVATE=${PROJECT_SOURCE_DIR}/src -DWORK=${CMAKE_CURRENT_BINARY_DIR}/public_header
          -P ${CMAKE_CURRENT_SOURCE_DIR}/public_header.cmake)
set_tests_properties(fmu.public_header_only PROPERTIES LABELS fmu)

# Hostile files (entity amplification, a FIFO, /dev/zero, a sparse 2 GB file,
# hostile meshes) through the FMU and through the master, each in a child
# under a 200 MiB address-space limit; prints each case's time and memory.
add_executable(test_hostile test_hostile.c)
target_link_libraries(test_hostile PRIVATE fcm_fmutest m)
add_dependencies(test_hostile foilcat)
if(TARGET fmu_package)
  add_dependencies(test_hostile fmu_package)
endif()
add_test(NAME fmu.test_hostile COMMAND test_hostile ${FC_FMU_PATH} $<TARGET_FILE:foilcat>)
set_tests_properties(fmu.test_hostile PROPERTIES TIMEOUT 300 LABELS fmu)
fc_fmu_test(test_outputs)
fc_fmu_test(test_hull_share)

# metrics of the master on synthetic signals with known answers (no FMU)
add_executable(test_metrics test_metrics.c)
target_link_libraries(test_metrics PRIVATE fcm_metrics fc_check m)
add_test(NAME fmu.test_metrics COMMAND test_metrics)
# maneuver metrics (docs/maneuvers.md) on synthetic turning circles and zigzags
add_executable(test_maneuver_metrics test_maneuver_metrics.c)
target_link_libraries(test_maneuver_metrics PRIVATE fcm_metrics fc_check m)
add_test(NAME fmu.test_maneuver_metrics COMMAND test_maneuver_metrics)
# course-keeping metrics in waves (mean, amplitude, rms) on a synthetic sine
add_executable(test_wave_metrics test_wave_metrics.c)
target_link_libraries(test_wave_metrics PRIVATE fcm_metrics fc_check m)
add_test(NAME fmu.test_wave_metrics COMMAND test_wave_metrics)

# The master CLI: cli_check runs a command and checks its exit status, that
# stdout is one JSON object with finite values where asked, and that a failure
# says one line "foilcat: ..." matching a pattern on stderr.
add_executable(cli_check cli_check.c)
add_dependencies(cli_check foilcat)
if(TARGET fmu_package)
  add_dependencies(cli_check fmu_package)
endif()

function(fc_cli_test name)
  add_test(NAME cli.${name} COMMAND cli_check ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300 LABELS cli)
endfunction()

set(FOILCAT $<TARGET_FILE:foilcat>)
fc_cli_test(straight_json
  --json-finite speed_mean,x_final,y_final,roll_mean,pitch_mean,heave_mean,thrust_mean,wall_time,real_time_factor
  --json-range speed_mean:4.5:5.5 --json-range x_final:250:350
  -- ${FOILCAT} straight --json)
fc_cli_test(decay_roll_json
  --json-finite period,natural_frequency,damping_ratio,amplitude
  --json-range period:0.05:20 --json-range amplitude:2.5:3.5 --json-range damping_ratio:0:1
  -- ${FOILCAT} decay --dof roll --json)
fc_cli_test(decay_heave_csv
  --json-finite period,amplitude --json-range amplitude:0.04:0.06
  --csv ${CMAKE_CURRENT_BINARY_DIR}/decay_heave.csv:401
  -- ${FOILCAT} decay --dof heave --json --out ${CMAKE_CURRENT_BINARY_DIR}/decay_heave.csv)
fc_cli_test(decay_pitch_json
  --json-finite period,natural_frequency,damping_ratio,amplitude --json-range amplitude:0.9:1.1
  -- ${FOILCAT} decay --dof pitch --json)
fc_cli_test(straight_speed
  --json-range speed_mean:6.5:7.5 --json-range x_final:120:160 --json-range y_final:-5:5
  -- ${FOILCAT} straight --speed 7 --stop-time 20 --json)
fc_cli_test(straight_set_heading
  --json-range y_final:80:120 --json-range x_final:-5:5
  -- ${FOILCAT} straight --stop-time 20 --json --set initial.heading=1.5707963267948966)
fc_cli_test(straight_csv
  --json-finite speed_mean --csv ${CMAKE_CURRENT_BINARY_DIR}/straight.csv:1201
  -- ${FOILCAT} straight --json --out ${CMAKE_CURRENT_BINARY_DIR}/straight.csv)
fc_cli_test(bench_json
  --json-has straight/euler,straight/cvode-adams,waves/cvode-adams,turning-circle/cvode-adams,zigzag/cvode-adams,L-foils/arkode-erk,instantiate/first,instantiate/second
  -- ${FOILCAT} bench --json)
# label bench: the sanitizer stage of tools/test.sh leaves it out (its runs are
# the other cli tests' scenarios, each with every solver: minutes under ASan)
set_tests_properties(cli.bench_json PROPERTIES LABELS "cli;bench")
fc_cli_test(bench_out_refused --fail "--out"
  -- ${FOILCAT} bench --out ${CMAKE_CURRENT_BINARY_DIR}/bench.csv)
fc_cli_test(unknown_option --fail "unknown option '--nosuch'"
  -- ${FOILCAT} straight --nosuch 1)
fc_cli_test(unknown_scenario --fail "unknown scenario 'nosuch'"
  -- ${FOILCAT} nosuch)
fc_cli_test(unknown_set_name --fail "no\\.such\\.variable"
  -- ${FOILCAT} straight --stop-time 1 --set no.such.variable=1)
fc_cli_test(set_out_of_range --fail "solver.*(fmi2Error|range)"
  -- ${FOILCAT} straight --stop-time 1 --set solver=9)
fc_cli_test(set_output --fail "speed.*fmi2Error"
  -- ${FOILCAT} straight --stop-time 1 --set speed=3)
fc_cli_test(set_bad_value --fail "not a valid Integer"
  -- ${FOILCAT} straight --stop-time 1 --set solver=abc)
# numbers on the command line as in the files: decimal notation, finite
fc_cli_test(set_real_nan --fail "value 'nan' for variable 'initial\\.heading' is not a valid Real: it is not a finite number"
  -- ${FOILCAT} straight --stop-time 1 --set initial.heading=nan)
fc_cli_test(set_real_hex --fail "value '0x1p-3' for variable 'initial\\.heading' is not a valid Real: it is in hexadecimal notation"
  -- ${FOILCAT} straight --stop-time 1 --set initial.heading=0x1p-3)
fc_cli_test(set_real_decimal_forms --json-range speed_mean:4.4:4.6
  -- ${FOILCAT} straight --stop-time 2 --speed 45e-1 --set initial.heading=.5 --json)
fc_cli_test(speed_inf --fail "--speed expects a finite number in decimal notation: 'inf' is not a finite number"
  -- ${FOILCAT} straight --speed inf)
fc_cli_test(speed_hex --fail "--speed expects a finite number in decimal notation: '0x1p2' is in hexadecimal notation"
  -- ${FOILCAT} straight --speed 0x1p2)
fc_cli_test(speed_out_of_range --fail "--speed expects a finite number in decimal notation: '5e999' is beyond the range of a double"
  -- ${FOILCAT} straight --speed 5e999)
fc_cli_test(fmu_missing --fail "nonexistent-dir/none\\.fmu"
  -- ${FOILCAT} straight --fmu ${CMAKE_CURRENT_BINARY_DIR}/nonexistent-dir/none.fmu)
fc_cli_test(fmu_not_zip --fail "zip"
  -- ${FOILCAT} straight --fmu ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
fc_cli_test(bad_foils --fail "--foils expects none, L or V"
  -- ${FOILCAT} straight --foils X)
fc_cli_test(bad_step --fail "--step"
  -- ${FOILCAT} straight --step -1)
# the count of steps as a figure with its limit, not a 14-digit (or 300-digit) integer
fc_cli_test(too_many_steps --fail "too many communication steps: 2e\\+13 steps of 0\\.05 s from t = 0 to 1e\\+12 s, over the limit of 1e\\+08"
  -- ${FOILCAT} straight --stop-time 1e12)
fc_cli_test(bad_dof --fail "--dof expects heave, roll or pitch"
  -- ${FOILCAT} decay --dof yaw)
# one fmi2DoStep is bounded: a step over 3600 s refused at once, one over the
# work budget (RK4 at 1e-5 s over 1 s: 400000 evaluations) too, saying what to change
fc_cli_test(step_too_long --fail "fmi2Error.*communication step size 1e\\+09 s is over the largest accepted, 3600 s"
  -- ${FOILCAT} straight --step 1e9 --stop-time 1e9)
fc_cli_test(step_over_budget
  --fail "fmi2Discard.*work budget of 30000 .*shorter communication steps, a larger solver\\.maxStep, or raise solver\\.maxEvaluations"
  -- ${FOILCAT} straight --step 1 --set solver=1 --set solver.maxStep=1e-5)
# --out (docs/usage.md#output-files): a folder, or a file in a folder that
# does not exist, refused before the run (here one that would fail at its
# first step); a device that fills up: a clear error. The signals, the killed
# master and the full file system are tests/python/test_master_output.py's.
fc_cli_test(out_is_folder --fail "cannot write '.*/tests/fmu': it is a folder"
  -- ${FOILCAT} straight --stop-time 1 --out ${CMAKE_CURRENT_BINARY_DIR})
fc_cli_test(out_before_the_run
  --fail "cannot write '.*/no-such-folder/x\\.csv': cannot make the temporary file '.*/no-such-folder/x\\.csv\\.tmp-[0-9]+' in its folder: No such file"
  -- ${FOILCAT} straight --step 1 --set solver=1 --set solver.maxStep=1e-5
     --out ${CMAKE_CURRENT_BINARY_DIR}/no-such-folder/x.csv)
fc_cli_test(out_device_full --fail "cannot write '/dev/full': No space left on device"
  -- ${FOILCAT} straight --stop-time 1 --out /dev/full)
fc_cli_test(config_climbs_out --fail "'\\.\\./resources/yacht\\.xml': a relative name .* may not leave them with '\\.\\.'"
  -- ${FOILCAT} straight --stop-time 1 --set config=../resources/yacht.xml)

# turning-circle and zigzag (docs/maneuvers.md): they run and print one JSON
# object with every metric key (null while the boat cannot turn; the
# physical values are the physics' tests), the IMO markers, the CSV; bad
# maneuver options fail with one line.
set(FC_TURNING_KEYS rudder_deg,speed,approach_speed,execute_time,length,froude_number,advance,advance_L,transfer,transfer_L,tactical_diameter,tactical_diameter_L,steady_diameter,steady_diameter_L,speed_loss,roll_mean,roll_amplitude,heave_mean,heave_amplitude,pitch_mean,pitch_amplitude,initial_turning_time,initial_turning_distance,initial_turning_distance_L,heading_change)
set(FC_ZIGZAG_KEYS rudder_deg,heading_deg,speed,approach_speed,execute_time,length,froude_number,first_overshoot,second_overshoot,initial_turning_time,time_to_check_yaw,period,heading_change)
fc_cli_test(turning_circle_json
  --json-has ${FC_TURNING_KEYS},imo_advance_max_L,imo_tactical_diameter_max_L
  --json-range length:13.45:13.45
  --json-finite rudder_deg,speed,execute_time,imo_advance_max_L,imo_tactical_diameter_max_L
  --json-range rudder_deg:35:35 --json-range execute_time:20:20
  --json-range imo_advance_max_L:4.5:4.5 --json-range imo_tactical_diameter_max_L:5:5
  -- ${FOILCAT} turning-circle --json)
fc_cli_test(turning_circle_options_csv
  --json-has ${FC_TURNING_KEYS}
  --json-range rudder_deg:-20:-20 --json-range execute_time:5:5 --json-range approach_speed:7:7
  --csv ${CMAKE_CURRENT_BINARY_DIR}/turning.csv:201
  -- ${FOILCAT} turning-circle --rudder -20 --approach 5 --speed 7 --stop-time 10 --json
     --out ${CMAKE_CURRENT_BINARY_DIR}/turning.csv)
fc_cli_test(zigzag_10_10_json
  --json-has ${FC_ZIGZAG_KEYS},imo_second_overshoot_max
  --json-finite rudder_deg,heading_deg,speed,execute_time
  --json-range rudder_deg:10:10 --json-range heading_deg:10:10
  -- ${FOILCAT} zigzag --rudder 10 --heading 10 --json)
fc_cli_test(zigzag_default_json
  --json-has ${FC_ZIGZAG_KEYS},imo_first_overshoot_max
  --json-range rudder_deg:20:20 --json-range heading_deg:20:20
  --json-range imo_first_overshoot_max:25:25
  -- ${FOILCAT} zigzag --stop-time 40 --json)
# a negative rudder starts the zigzag to starboard; its overshoots are
# measured as the mirror's (positive beyond the checking heading) and the
# 20/20 criterion applies as to the port-first one
fc_cli_test(zigzag_starboard_first_json
  --json-has ${FC_ZIGZAG_KEYS},imo_first_overshoot_max
  --json-range rudder_deg:-20:-20 --json-range first_overshoot:0.1:90
  --json-range second_overshoot:0.1:90 --json-range imo_first_overshoot_max:25:25
  -- ${FOILCAT} zigzag --rudder -20 --json)
fc_cli_test(turning_bad_rudder_text --fail "--rudder expects a finite number in decimal notation: 'abc' is not a number"
  -- ${FOILCAT} turning-circle --rudder abc)
fc_cli_test(turning_bad_rudder_range --fail "--rudder must be within -90\\.\\.90 deg, got '95'"
  -- ${FOILCAT} turning-circle --rudder 95)
fc_cli_test(zigzag_bad_rudder_range --fail "--rudder for zigzag .* got '91'"
  -- ${FOILCAT} zigzag --rudder 91)
fc_cli_test(zigzag_zero_rudder --fail "--rudder for zigzag must be within -90\\.\\.90 deg and not 0 .* got '0'"
  -- ${FOILCAT} zigzag --rudder 0)
fc_cli_test(zigzag_bad_rudder_text --fail "--rudder expects a finite number in decimal notation: 'ten' is not a number"
  -- ${FOILCAT} zigzag --rudder ten --heading 10)
fc_cli_test(zigzag_bad_heading_text --fail "--heading expects a finite number in decimal notation: 'x' is not a number"
  -- ${FOILCAT} zigzag --heading x)
fc_cli_test(zigzag_bad_heading_range --fail "--heading must be above 0 and at most 90 deg, got '0'"
  -- ${FOILCAT} zigzag --heading 0)
fc_cli_test(maneuver_bad_approach --fail "--approach must not be negative"
  -- ${FOILCAT} zigzag --approach -1)
fc_cli_test(maneuver_stop_before_execute --fail "--stop-time 10 must be after the execute time 20"
  -- ${FOILCAT} turning-circle --stop-time 10)
fc_cli_test(turning_no_heading_option --fail "unknown option '--heading' for scenario turning-circle"
  -- ${FOILCAT} turning-circle --heading 10)

# waves (docs/maneuvers.md): straight-line course keeping in the paper's
# quartering waves; finite metrics on the bare hull and on L-foils with the
# ride-height and T-foil controllers; bad wave options fail with one line.
set(FC_WAVES_STATS roll_mean,roll_amplitude,roll_rms,pitch_mean,pitch_amplitude,pitch_rms,yaw_mean,yaw_amplitude,yaw_rms,heave_mean,heave_amplitude,heave_rms,rudder_mean,rudder_amplitude,rudder_rms,rake_mean,rake_amplitude,rake_rms)
fc_cli_test(waves_json
  --json-finite wave_length,wave_height,wave_direction,wave_direction_relative,heading,settle,samples,speed_mean,${FC_WAVES_STATS}
  --json-range wave_length:13.45:13.45 --json-range wave_height:0.538:0.538
  --json-range wave_direction_relative:45:45 --json-range settle:30:30
  --json-range speed_mean:10:10.6 --json-range roll_amplitude:0.001:30
  --json-range pitch_amplitude:0.001:30 --json-range yaw_amplitude:0:10
  -- ${FOILCAT} waves --json)
fc_cli_test(waves_L_controllers_json
  --json-finite ${FC_WAVES_STATS}
  --json-range pitch_amplitude:0.001:30 --json-range rake_amplitude:0.0001:30
  -- ${FOILCAT} waves --foils L --set foil.controller=true --set tfoil.controller=true --json)
fc_cli_test(waves_options_csv
  --json-range wave_length:20:20 --json-range wave_height:0.3:0.3
  --json-range wave_direction:-60.000001:-59.999999 --json-range heading:29.999999:30.000001
  --json-range wave_direction_relative:-90:-90 --json-range settle:5:5
  --json-range speed_mean:4.5:5.5 --json-finite roll_rms,pitch_rms,yaw_rms,heave_rms
  --csv ${CMAKE_CURRENT_BINARY_DIR}/waves.csv:201
  -- ${FOILCAT} waves --wave-length 20 --wave-height 0.3 --wave-direction -90 --speed 5
     --settle 5 --stop-time 10 --set initial.heading=0.5235987755982988 --json
     --out ${CMAKE_CURRENT_BINARY_DIR}/waves.csv)
fc_cli_test(waves_bad_length --fail "--wave-length must be positive, got '0'"
  -- ${FOILCAT} waves --wave-length 0)
fc_cli_test(waves_bad_height --fail "--wave-height expects a finite number in decimal notation: 'x' is not a number"
  -- ${FOILCAT} waves --wave-height x)
fc_cli_test(waves_bad_settle --fail "--stop-time 20 must be after the settling time 30"
  -- ${FOILCAT} waves --stop-time 20)

# run (inputs from a CSV file): the input table's interpolation and the
# file's errors (no FMU; test_inputs), then through the master: the default
# stop time (the last row's) and the rudder held after the last row; each
# error names the file, line and column. The physics check (a rudder step in
# a CSV gives the turning circle's run) is tests/python/test_run_inputs.py.
add_executable(test_inputs test_inputs.c)
target_link_libraries(test_inputs PRIVATE fcm_inputs fc_check m)
add_test(NAME fmu.test_inputs COMMAND test_inputs ${CMAKE_CURRENT_BINARY_DIR})
set(FC_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
fc_cli_test(run_json_csv
  --json-finite inputs,rows,time_final,x_final,y_final,heave_final,heading_final,heading_change,speed_final,speed_mean,distance,roll_max,pitch_max,heave_min,heave_max,rudder_max,rudder_final,wall_time,real_time_factor
  --json-range inputs:1:1 --json-range rows:3:3 --json-range time_final:7.5:7.5
  --json-range rudder_max:9.99:10.01 --json-range heading_change:1:90
  --csv ${CMAKE_CURRENT_BINARY_DIR}/run.csv:151
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/rudder-hold.csv --json --out ${CMAKE_CURRENT_BINARY_DIR}/run.csv)
# the last row held past it: the order ramps 10 -> 11.46 deg over 5-7.5 s and
# stays there to 12 s (extrapolated it would reach 14.1 deg, dropped 0)
fc_cli_test(run_stop_time
  --json-range time_final:12:12 --json-range rudder_max:11.45:11.47 --json-range rudder_final:11.45:11.47
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/rudder-ramp-end.csv --stop-time 12 --json)
# a UTF-8 byte-order mark before the header, as spreadsheet programs write it
fc_cli_test(run_utf8_bom --json-range rows:2:2 --json-range time_final:2:2
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/utf8-bom.csv --json)
fc_cli_test(run_no_inputs --fail "run needs --inputs FILE\\.csv"
  -- ${FOILCAT} run)
fc_cli_test(run_missing_file --fail "cannot open the inputs file '.*/no-such\\.csv': No such file"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/no-such.csv)
fc_cli_test(run_inputs_device --fail "the inputs file '/dev/zero' is a character device, not a regular file"
  -- ${FOILCAT} run --inputs /dev/zero)
fc_cli_test(run_inputs_directory --fail "the inputs file '.*' is a directory, not a regular file"
  -- ${FOILCAT} run --inputs ${FC_INPUTS})
fc_cli_test(run_unknown_variable
  --fail "unknown-variable\\.csv:1: column 3 \\(no\\.such\\): unknown variable"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/unknown-variable.csv)
fc_cli_test(run_output_column
  --fail "output-column\\.csv:1: column 3 \\(speed\\): causality output, not an input"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/output-column.csv)
fc_cli_test(run_parameter_column
  --fail "parameter-column\\.csv:1: column 2 \\(initial\\.speed\\): a fixed parameter, not an input"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/parameter-column.csv)
fc_cli_test(run_non_numeric
  --fail "non-numeric\\.csv:4: column 2 \\(rudder\\.command\\): 'abc' is not a number"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/non-numeric.csv)
fc_cli_test(run_time_decreasing
  --fail "time-decreasing\\.csv:4: column 1 \\(time\\): 1 is before the previous row's 2"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/time-decreasing.csv)
fc_cli_test(run_out_of_range
  --fail "out-of-range\\.csv:3: column 2 \\(wind\\.speed\\): 70 is outside the variable's range"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/out-of-range.csv)
fc_cli_test(run_set_conflict
  --fail "rudder\\.command is both a column of .*rudder-hold\\.csv and --set"
  -- ${FOILCAT} run --inputs ${FC_INPUTS}/rudder-hold.csv --set rudder.command=0)

# The master is a general importer: `run` drives any co-simulation FMU, here
# the tests' own Lag.fmu (lag/, a first-order lag: the exact answer is
# tests/python/test_run_inputs.py's), which has none of the yacht's
# variables; --version; a misspelled variable gets the names it is closest to.
add_subdirectory(lag)
add_dependencies(cli_check lag_fmu)
fc_cli_test(run_any_fmu
  --json-range inputs:1:1 --json-range rows:4:4 --json-range outputs:1:1 --json-range time_final:2:2
  --json-finite wall_time --csv ${CMAKE_CURRENT_BINARY_DIR}/lag.csv:41
  -- ${FOILCAT} run --fmu ${FC_LAG_FMU} --inputs ${FC_INPUTS}/lag-steps.csv --out ${CMAKE_CURRENT_BINARY_DIR}/lag.csv --json)
# the runner's event location (tools/master/sim.c) on Lag.fmu, against the
# closed form (test_runner_events.c)
add_executable(test_runner_events test_runner_events.c ${PROJECT_SOURCE_DIR}/tools/master/sim.c
               ${PROJECT_SOURCE_DIR}/tools/master/outfile.c)
target_include_directories(test_runner_events PRIVATE ${PROJECT_SOURCE_DIR}/tools/master)
target_link_libraries(test_runner_events PRIVATE fcm_import fc_check foilcat_numbers m)
add_dependencies(test_runner_events lag_fmu)
add_test(NAME fmu.test_runner_events COMMAND test_runner_events ${FC_LAG_FMU})
fc_cli_test(run_any_fmu_misspelled --fail "--set tua=1: unknown variable 'tua' .* did you mean 'tau' or 'u'\\?"
  -- ${FOILCAT} run --fmu ${FC_LAG_FMU} --inputs ${FC_INPUTS}/lag-steps.csv --set tua=1)
fc_cli_test(version --stdout "^foilcat [0-9]+\\.[0-9]+\\.[0-9]+, an FMI 2\\.0 co-simulation importer"
  -- ${FOILCAT} --version)
fc_cli_test(set_misspelled --fail "unknown variable 'rudder\\.comand' .* did you mean 'rudder\\.command'\\?"
  -- ${FOILCAT} straight --stop-time 1 --set rudder.comand=0.1)

# Load / instantiate / simulate / free / dlclose cycles: 10 under valgrind
# (no error, no definite or indirect leak; libxml2's parser globals, set up
# once and kept for the process as libxml2 documents, are "still reachable"),
# and 100 without it (what only repetition shows: a descriptor, a temporary
# folder or a library handle kept per cycle runs out, a shared hull's count
# drifts).
find_program(FC_VALGRIND valgrind)
add_executable(test_cycles test_cycles.c)
target_link_libraries(test_cycles PRIVATE fcm_fmutest m)
if(TARGET fmu_package)
  add_dependencies(test_cycles fmu_package)
endif()
if(FC_VALGRIND AND NOT FC_SANITIZE AND NOT FC_TSAN)
  add_test(NAME fmu.valgrind_cycles
           COMMAND ${FC_VALGRIND} --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect
                   --show-leak-kinds=definite,indirect --quiet $<TARGET_FILE:test_cycles> ${FC_FMU_PATH} 10)
  set_tests_properties(fmu.valgrind_cycles PROPERTIES TIMEOUT 600 LABELS fmu COST 60)
endif()
# (10 under the sanitizers, which report a leak or a bad access the first time)
if(FC_SANITIZE OR FC_TSAN)
  add_test(NAME fmu.cycles COMMAND test_cycles ${FC_FMU_PATH} 10)
else()
  add_test(NAME fmu.cycles COMMAND test_cycles ${FC_FMU_PATH} 100)
endif()
set_tests_properties(fmu.cycles PROPERTIES TIMEOUT 300 LABELS fmu)

# Fault injection: the k-th allocation of fmi2Instantiate (and of the other
# calls that allocate) fails, for every k. The program replaces malloc and
# friends, so it is left out of sanitizer builds (they replace them too) and
# skips itself (77) when another allocator is in use (valgrind).
if(NOT FC_SANITIZE AND NOT FC_TSAN)
  fc_fmu_test(test_alloc_fail)
  set_target_properties(test_alloc_fail PROPERTIES ENABLE_EXPORTS ON)
  set_tests_properties(fmu.test_alloc_fail PROPERTIES SKIP_RETURN_CODE 77)
  if(FC_PORTABLE) # the shipped library is stripped: its symbols from the unstripped one
    set_tests_properties(fmu.test_alloc_fail PROPERTIES
      ENVIRONMENT "FT_SYMBOLS=${FC_LINUX64_SO};FT_LIBXML2_FILES=${FC_LINUX64_LIBXML2_FILES}")
  endif()
endif()
# the waves scenario in a JONSWAP sea: its seakeeping statistics, and the
# regular wave's height refused beside it
fc_cli_test(waves_jonswap_json
  --json-finite wave_significant_height,wave_peak_period,wave_seed,heave_significant_amplitude,roll_significant_amplitude,pitch_significant_amplitude,vertical_acceleration_rms,vertical_acceleration_significant_amplitude,foiling_fraction,touchdowns_per_minute,ventilations_per_minute,wave_significant_height_met
  --json-range wave_significant_height_met:0.45:0.75 --json-range foiling_fraction:0:0
  --json-range touchdowns_per_minute:0:0
  -- ${FOILCAT} waves --stop-time 120 --set waves.spectrum=1 --set waves.significantHeight=0.6
     --set waves.peakPeriod=3.5 --set waves.seed=7 --json)
fc_cli_test(waves_jonswap_with_height
  --fail "waves.height 0.5 m is for the regular wave"
  -- ${FOILCAT} straight --stop-time 1 --set waves.spectrum=1 --set waves.height=0.5
     --set waves.significantHeight=0.6)
