# The model library: knows nothing of FMI. Static and position-independent,
# linked into the FMU (hidden there) and into the unit tests.
add_library(foilcat_model STATIC
  config.c
  controllers.c
  damping.c
  files.c
  frames.c
  gravity.c
  hull.c
  hullforces.c
  hydrostatics.c
  integrator.c
  liftingsurface.c
  log.c
  mass.c
  model.c
  propulsion.c
  resistance.c
  rigidbody.c
  sail.c
  stl.c
  waves.c)
target_include_directories(foilcat_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foilcat_model PUBLIC LibXml2::LibXml2 fc_sundials m)
