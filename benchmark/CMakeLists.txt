# fc_hydrobench: cost of the hull pressure integration per evaluation and
# facet (benchmark/bench.sh runs it with the master's solver benchmark).
add_executable(fc_hydrobench hydrobench.c)
target_link_libraries(fc_hydrobench PRIVATE foilcat_model_internal)  # hull.h
target_compile_definitions(fc_hydrobench PRIVATE FC_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/resources/yacht.xml")
