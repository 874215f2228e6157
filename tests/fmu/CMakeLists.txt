# FMU-level tests: C programs that load the packed FMU through fcm_import
# (tools/), and tests of the C master `foilcat` itself. Each gets the FMU
# path as its argument and depends on the fmu_package target.

add_library(fcm_fmutest STATIC ft.c)
target_link_libraries(fcm_fmutest PUBLIC fcm_import)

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

# metrics of the master on synthetic signals with known answers (no FMU)
add_executable(test_metrics test_metrics.c)
target_link_libraries(test_metrics PRIVATE fcm_metrics m)
add_test(NAME fmu.test_metrics COMMAND test_metrics)
# maneuver metrics (docs/maneuvers.md) on synthetic turning circles and zigzags
add_executable(test_maneuver_metrics test_maneuver_metrics.c)
target_link_libraries(test_maneuver_metrics PRIVATE fcm_metrics m)
add_test(NAME fmu.test_maneuver_metrics COMMAND test_maneuver_metrics)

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
  --json-has euler,rk4,cvode-bdf,cvode-adams,arkode-erk
  -- ${FOILCAT} bench --json)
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
fc_cli_test(fmu_missing --fail "nonexistent-dir/none\\.fmu"
  -- ${FOILCAT} straight --fmu ${CMAKE_CURRENT_BINARY_DIR}/nonexistent-dir/none.fmu)
fc_cli_test(fmu_not_zip --fail "zip"
  -- ${FOILCAT} straight --fmu ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
fc_cli_test(bad_foils --fail "--foils expects none, L or V"
  -- ${FOILCAT} straight --foils X)
fc_cli_test(bad_step --fail "--step"
  -- ${FOILCAT} straight --step -1)
fc_cli_test(bad_dof --fail "--dof expects heave, roll or pitch"
  -- ${FOILCAT} decay --dof yaw)

# turning-circle and zigzag (docs/maneuvers.md): they run and print one JSON
# object with every metric key (null while the boat cannot turn; the
# physical values are the physics' tests), the IMO markers, the CSV; bad
# maneuver options fail with one line.
set(FC_TURNING_KEYS rudder_deg,speed,approach_speed,execute_time,advance,advance_L,transfer,transfer_L,tactical_diameter,tactical_diameter_L,steady_diameter,steady_diameter_L,speed_loss,roll_mean,roll_amplitude,heave_mean,heave_amplitude,pitch_mean,pitch_amplitude,initial_turning_time,initial_turning_distance,initial_turning_distance_L,heading_change,imo_advance_max_L,imo_tactical_diameter_max_L)
set(FC_ZIGZAG_KEYS rudder_deg,heading_deg,speed,approach_speed,execute_time,first_overshoot,second_overshoot,initial_turning_time,time_to_check_yaw,period,heading_change,imo_first_overshoot_max)
fc_cli_test(turning_circle_json
  --json-has ${FC_TURNING_KEYS}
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
  --json-has ${FC_ZIGZAG_KEYS}
  --json-range rudder_deg:20:20 --json-range heading_deg:20:20
  --json-range imo_first_overshoot_max:25:25
  -- ${FOILCAT} zigzag --stop-time 40 --json)
fc_cli_test(turning_bad_rudder_text --fail "--rudder expects a finite number, got 'abc'"
  -- ${FOILCAT} turning-circle --rudder abc)
fc_cli_test(turning_bad_rudder_range --fail "--rudder must be within -90\\.\\.90 deg, got '95'"
  -- ${FOILCAT} turning-circle --rudder 95)
fc_cli_test(zigzag_bad_rudder_range --fail "--rudder for zigzag .* got '91'"
  -- ${FOILCAT} zigzag --rudder 91)
fc_cli_test(zigzag_bad_rudder_text --fail "--rudder expects a finite number, got 'ten'"
  -- ${FOILCAT} zigzag --rudder ten --heading 10)
fc_cli_test(zigzag_bad_heading_text --fail "--heading expects a finite number, got 'x'"
  -- ${FOILCAT} zigzag --heading x)
fc_cli_test(zigzag_bad_heading_range --fail "--heading must be above 0 and at most 90 deg, got '0'"
  -- ${FOILCAT} zigzag --heading 0)
fc_cli_test(maneuver_bad_approach --fail "--approach must not be negative"
  -- ${FOILCAT} zigzag --approach -1)
fc_cli_test(maneuver_stop_before_execute --fail "--stop-time 10 must be after the execute time 20"
  -- ${FOILCAT} turning-circle --stop-time 10)
fc_cli_test(turning_no_heading_option --fail "unknown option '--heading' for scenario turning-circle"
  -- ${FOILCAT} turning-circle --heading 10)
