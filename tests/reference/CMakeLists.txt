# The reference results (tests/reference/GROUP.json, docs/reference-results.md):
# each group rerun and compared with its pinned metrics (ctest -L reference),
# and the check that a 10 % change of any rudder, foil, hull or sail dimension
# of resources/yacht.xml moves at least one of them.
set(FC_REFERENCE_GROUPS basic maneuvers polar studies-turning studies-zigzag studies-trudder
    studies-sailing studies-seaway physics-resistance physics-strong-wind physics-zigzag physics-feather)
foreach(g ${FC_REFERENCE_GROUPS})
  add_test(NAME reference.${g}
           COMMAND ${FC_PYTHON} -m foilcat_analysis reference check ${g}
                   --master ${FC_MASTER_PATH} --fmu ${FC_FMU_PATH})
endforeach()
add_test(NAME reference.mutations
         COMMAND ${FC_PYTHON} -m foilcat_analysis reference mutations
                 --master ${FC_MASTER_PATH} --fmu ${FC_FMU_PATH})
list(TRANSFORM FC_REFERENCE_GROUPS PREPEND reference. OUTPUT_VARIABLE _fc_reference_tests)
set_tests_properties(${_fc_reference_tests} reference.mutations PROPERTIES
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
  FIXTURES_REQUIRED fc_fmu_built
  TIMEOUT 900
  LABELS reference)
set_tests_properties(reference.studies-turning reference.mutations PROPERTIES COST 100)
