# fmpy checks of the packaged FMU (pytest, run from the project's .venv that
# tools/setup.sh creates from requirements.txt).
#
# ctest does not build, so a fixture test first brings the FMU and the C master
# up to date (a no-op after tools/setup.sh); the pytest run requires it.

set(_fc_py_targets)
foreach(t fmu_package foilcat fc_hullgen lag_fmu)
  if(TARGET ${t})
    list(APPEND _fc_py_targets ${t})
  endif()
endforeach()
if(_fc_py_targets)
  add_test(NAME python.build_fmu
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${_fc_py_targets})
  set_tests_properties(python.build_fmu PROPERTIES FIXTURES_SETUP fc_fmu_built LABELS python)
endif()

# test_examples.py (the examples of examples/, examples/README.md, each by its
# documented command), test_sweep.py (the Dask sweep runner),
# test_master_output.py (the master's --out under signals and write failures)
# and test_polar.py (the velocity polar) are tests of their own,
# python.examples, python.sweep, python.master_output and python.polar, so
# that they run in parallel with python.fmpy (ctest -j2); python.fmpy leaves
# them out.
add_test(NAME python.fmpy
         COMMAND ${FC_PYTHON} -m pytest ${CMAKE_CURRENT_SOURCE_DIR} -q -p no:cacheprovider
                 --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_examples.py
                 --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py
                 --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_master_output.py
                 --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_polar.py
                 --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_commands.py)
# the README's and the docs' commands, verbatim, in a fresh clone
# (test_commands.py): the README's (a plain CMake build and tools/main.sh)
# and the docs' as two tests, to run in parallel
add_test(NAME python.readme
         COMMAND ${FC_PYTHON} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/test_commands.py -q
                 -p no:cacheprovider -k "test_readme or test_the_readme_is_short")
add_test(NAME python.docs_commands
         COMMAND ${FC_PYTHON} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/test_commands.py -q
                 -p no:cacheprovider -k "not test_readme and not test_the_readme_is_short")
# the test files run on their own: examples (each by its documented command),
# sweep (the Dask sweep runner), master_output (the master's --out under
# signals and write failures), polar (the velocity polar)
set(FC_PYTHON_OWN examples sweep master_output polar)
foreach(name ${FC_PYTHON_OWN})
  add_test(NAME python.${name}
           COMMAND ${FC_PYTHON} -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py -q
                   -p no:cacheprovider)
endforeach()
set_tests_properties(python.fmpy python.examples python.sweep python.master_output python.polar python.readme python.docs_commands PROPERTIES
  ENVIRONMENT "FOILCAT_FMU=${FC_FMU_PATH};FOILCAT_MASTER=${FC_MASTER_PATH};FOILCAT_LAG_FMU=${FC_LAG_FMU};PYTHONDONTWRITEBYTECODE=1;FOILCAT_PORTABLE=$<BOOL:${FC_PORTABLE}>;FOILCAT_WIN64=$<BOOL:${FC_WIN64}>;FOILCAT_BUILD_PATHS=${PROJECT_SOURCE_DIR}:${CMAKE_BINARY_DIR}"
  FIXTURES_REQUIRED fc_fmu_built
  TIMEOUT 600
  LABELS python)
# a fresh build and the main job
set_tests_properties(python.readme PROPERTIES TIMEOUT 1800)
# the longest first, also in a fresh tree without ctest's timing history
set_tests_properties(python.readme python.docs_commands PROPERTIES COST 300)
set_tests_properties(python.fmpy PROPERTIES COST 250)
