# libFuzzer targets: the configuration loader, the STL reader and
# mesh checks, FMI call sequences. With FC_FUZZ (clang) they are fuzzers
# (-fsanitize=fuzzer,address,undefined; run them with tests/fuzz/fuzz.sh); without
# it each is a plain program (replay.c) that passes every file of its
# committed corpus through the same LLVMFuzzerTestOneInput, under ctest.
set(FC_FUZZ_TARGETS config stl fmi)
if(FC_FUZZ)
  # Comparison tracing (which guides libFuzzer through magic values) is kept
  # in the parsers and the FMI layer and left out of the numerical code, where
  # it cost 60 % of the FMI target's time and guides nothing.
  file(GLOB FC_NUMERIC_SOURCES ${PROJECT_SOURCE_DIR}/src/*.c)
  list(REMOVE_ITEM FC_NUMERIC_SOURCES ${PROJECT_SOURCE_DIR}/src/config.c ${PROJECT_SOURCE_DIR}/src/stl.c
       ${PROJECT_SOURCE_DIR}/src/files.c)
  # appended: the kernels' own options (src/CMakeLists.txt) stay
  set_property(SOURCE ${FC_NUMERIC_SOURCES} DIRECTORY ${PROJECT_SOURCE_DIR}/src
    APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize-coverage=trace-cmp)
endif()
foreach(t ${FC_FUZZ_TARGETS})
  if(FC_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.c)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${t} fuzz_${t}.c replay.c)
    add_test(NAME fuzz.${t}_replay COMMAND fuzz_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  endif()
  target_link_libraries(fuzz_${t} PRIVATE foilcat_model_internal)
endforeach()
# the FMI layer is compiled into the FMI target (static: coverage and speed)
target_sources(fuzz_fmi PRIVATE ${PROJECT_SOURCE_DIR}/fmu/fmu.c ${PROJECT_SOURCE_DIR}/fmu/os.c ${PROJECT_SOURCE_DIR}/fmu/hullcache.c)
add_dependencies(fuzz_fmi model_description)
target_link_libraries(fuzz_fmi PRIVATE fc_fmi_layer)
# Its resources: the shipped yacht.xml with a coarse hull (fc_hullgen's
# smallest, 1000 facets, a quarter of the shipped one) so that each input's
# fmi2Instantiate (which builds the hull and its equilibrium) stays cheap.
set(FC_FUZZ_RES ${CMAKE_CURRENT_BINARY_DIR}/resources)
add_custom_command(
  OUTPUT ${FC_FUZZ_RES}/yacht.xml ${FC_FUZZ_RES}/hull.stl
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FC_FUZZ_RES}
  COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/resources/yacht.xml ${FC_FUZZ_RES}/yacht.xml
  COMMAND fc_hullgen --facets 1000 --config ${PROJECT_SOURCE_DIR}/resources/yacht.xml --out ${FC_FUZZ_RES}/hull.stl
  DEPENDS fc_hullgen ${PROJECT_SOURCE_DIR}/resources/yacht.xml
  COMMENT "Fuzz resources: yacht.xml with a 1000-facet hull"
  VERBATIM)
add_custom_target(fuzz_resources DEPENDS ${FC_FUZZ_RES}/yacht.xml ${FC_FUZZ_RES}/hull.stl)
add_dependencies(fuzz_fmi fuzz_resources)
target_compile_definitions(fuzz_fmi PRIVATE FC_FUZZ_RESOURCES="${FC_FUZZ_RES}")
target_link_libraries(fuzz_fmi PRIVATE ${CMAKE_DL_LIBS})
