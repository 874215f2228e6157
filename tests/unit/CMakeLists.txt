# Unit tests of the model library against independent results.
set(FC_UNIT_TESTS test_frames test_mass test_dynamics test_config test_hydrostatics test_waves test_sea test_liftingsurface test_maneuvering test_foils test_flight test_sail test_mesh test_hostile_files test_mesh_overlap test_budget test_crew test_numbers)
foreach(t ${FC_UNIT_TESTS})
  add_executable(${t} ${t}.c)
  target_link_libraries(${t} PRIVATE foilcat_model_internal fc_check)
  target_compile_definitions(${t} PRIVATE
    FC_TEST_CONFIG="${PROJECT_SOURCE_DIR}/resources/yacht.xml")
  add_test(NAME unit.${t} COMMAND ${t} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# The committed hull must be exactly what fc_hullgen writes by default.
add_test(NAME unit.mesh_hullgen_generate
  COMMAND fc_hullgen --config ${PROJECT_SOURCE_DIR}/resources/yacht.xml --out ${CMAKE_CURRENT_BINARY_DIR}/hull_default.stl)
set_tests_properties(unit.mesh_hullgen_generate PROPERTIES FIXTURES_SETUP fc_hullgen_default)
add_test(NAME unit.mesh_hullgen_identical
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/hull_default.stl ${PROJECT_SOURCE_DIR}/resources/hull.stl)
set_tests_properties(unit.mesh_hullgen_identical PROPERTIES FIXTURES_REQUIRED fc_hullgen_default)
