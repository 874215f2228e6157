# Unit tests of the model library against independent results.
set(FC_UNIT_TESTS test_frames test_mass test_dynamics test_config)
foreach(t ${FC_UNIT_TESTS})
  add_executable(${t} ${t}.c)
  target_link_libraries(${t} PRIVATE foilcat_model)
  target_compile_definitions(${t} PRIVATE
    FC_TEST_CONFIG="${PROJECT_SOURCE_DIR}/resources/yacht.xml")
  add_test(NAME unit.${t} COMMAND ${t} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
