# The C master foilcat: arguments, scenarios, metrics, report.

# fcm_metrics: pure functions on time series (crossings, peaks, periods, ...).
add_library(fcm_metrics STATIC metrics.c)
target_include_directories(fcm_metrics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcm_metrics PUBLIC m)

# fcm_inputs: input signals from a CSV file (the `run` scenario).
add_library(fcm_inputs STATIC inputs.c)
target_include_directories(fcm_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fcm_inputs PUBLIC fcm_import)  # fcm_seterr
target_link_libraries(fcm_inputs PRIVATE foilcat_numbers)  # its numbers read as the model's files' are

# The IMO criteria table, docs/imo-criteria.csv, compiled in (imo.c).
set(FC_IMO_CSV ${PROJECT_SOURCE_DIR}/docs/imo-criteria.csv)
set(FC_IMO_HEADER ${CMAKE_CURRENT_BINARY_DIR}/imo_table.h)
add_custom_command(
  OUTPUT ${FC_IMO_HEADER}
  COMMAND ${CMAKE_COMMAND} -DIN=${FC_IMO_CSV} -DHEADER=${FC_IMO_HEADER} -DNAME=fcm_imo_csv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${FC_IMO_CSV} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Compiling in docs/imo-criteria.csv"
  VERBATIM)

# foilcat: the C master (scenarios, CSV, metrics as table or JSON).
add_executable(foilcat foilcat.c scenario.c straight.c decay.c maneuver.c waves.c polar.c run.c bench.c
               imo.c ${FC_IMO_HEADER} sim.c outfile.c report.c)
target_include_directories(foilcat PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(foilcat PRIVATE FC_DEFAULT_FMU="${FC_FMU_PATH}"
                           FC_VERSION="${PROJECT_VERSION}")
target_link_libraries(foilcat PRIVATE fcm_import fcm_metrics fcm_inputs foilcat_numbers m)
