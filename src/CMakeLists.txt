# Numbers in files and on the command line, in decimal notation whatever the
# locale (numbers/numbers.c, numbers/numbers.h): the model library's
# configuration and STL readers, and the C master's inputs CSV, numeric
# options and --set values. In a folder of its own, so that the master, which
# links this library alone of src/, gets numbers.h on its include path and
# none of the model's private headers (PRIVATE in the model: the FMI layer
# never sees it).
add_library(foilcat_numbers STATIC numbers/numbers.c)
target_include_directories(foilcat_numbers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/numbers)
target_link_libraries(foilcat_numbers PUBLIC m)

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
  hydrokernel.c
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
# Its public header, include/foilcat/foilcat.h ("foilcat/foilcat.h"), is all
# that a user of the library sees (the FMI layer fmu/); its private headers,
# src/*.h, are its own.
target_include_directories(foilcat_model PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The hull integration's kernels (hydrokernel.c, simd.h): vector code whose
# results must not depend on the build, so no fused multiply-adds; -O3 for
# them alone. x86-64 outside Windows: a second build for AVX2, chosen at run
# time (fc_HydroKernelFor). Windows keeps the baseline: GCC for Windows does
# not align its stack for AVX registers.
set(FC_KERNEL_OPTIONS -O3 -ffp-contract=off -Wno-psabi)
set_source_files_properties(hydrokernel.c PROPERTIES COMPILE_OPTIONS "${FC_KERNEL_OPTIONS}")
# waves.c sums an irregular sea's components four at a time with simd.h
set_source_files_properties(waves.c PROPERTIES COMPILE_OPTIONS "${FC_KERNEL_OPTIONS}")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND NOT WIN32)
  target_sources(foilcat_model PRIVATE hydrokernel_avx2.c)
  set_source_files_properties(hydrokernel_avx2.c PROPERTIES COMPILE_OPTIONS "${FC_KERNEL_OPTIONS};-mavx2")
  set_source_files_properties(hydrostatics.c PROPERTIES COMPILE_DEFINITIONS FC_HAVE_AVX2_KERNEL)
endif()
target_link_libraries(foilcat_model PUBLIC LibXml2::LibXml2 fc_sundials m PRIVATE foilcat_numbers)

# foilcat_model_internal: the library with its private headers (src/) on the
# include path, for what reaches into the model's internals on purpose: the
# unit tests, fc_hydrobench, fc_hullgen (mesh.h), the fuzz targets. Never the
# FMI layer (tests/fmu: fmu.public_header_only).
add_library(foilcat_model_internal INTERFACE)
target_include_directories(foilcat_model_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(foilcat_model_internal INTERFACE foilcat_model foilcat_numbers)  # fc_internal.h: numbers.h
