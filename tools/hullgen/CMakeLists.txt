# fc_hullgen: the demihull mesh generator (writes resources/hull.stl).
add_executable(fc_hullgen hullgen.c)
target_compile_definitions(fc_hullgen PRIVATE FC_DEFAULT_CONFIG="${PROJECT_SOURCE_DIR}/resources/yacht.xml")
target_link_libraries(fc_hullgen PRIVATE foilcat_model_internal m)  # mesh.h
