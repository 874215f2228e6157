# The FMI 2.0 co-simulation layer and the packaging of FoilingCatamaran.fmu.
# The library is built here in a platform sub-build (platforms/) and in a
# build without FC_PORTABLE (against Debian's libraries: the sanitizer stages).

# fc_fmi_layer: what the FMI layer's files are compiled with: the FMI headers,
# the variable table, the GUID, and of the model library its public header
# only (foilcat_model's PUBLIC include directory, include/).
add_library(fc_fmi_layer INTERFACE)
target_include_directories(fc_fmi_layer INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/modelDescription ${FC_GUID_DIR})
target_link_libraries(fc_fmi_layer INTERFACE foilcat_model)

if(FC_PLATFORM OR NOT FC_PORTABLE)
  add_library(FoilingCatamaran SHARED fmu.c os.c hullcache.c)
  if(TARGET model_description)
    add_dependencies(FoilingCatamaran model_description)
  endif()
  # SUNDIALS and the model library are linked statically and kept hidden; only
  # the C runtime remains as run-time dependency (and libxml2 where it is Debian's).
  target_link_libraries(FoilingCatamaran PRIVATE fc_fmi_layer)
  if(WIN32)
    # fmi2Functions.h marks the 34 functions dllexport: nothing else is exported
    target_link_options(FoilingCatamaran PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
  else()
    # the version script keeps every other symbol local (zig's linker takes no --exclude-libs);
    # FC_ZIG_LIBC: platforms/CMakeLists.txt
    target_link_options(FoilingCatamaran PRIVATE ${FC_ZIG_LIBC}
      $<$<NOT:$<STREQUAL:${FC_PLATFORM},linux64>>:-Wl,--exclude-libs,ALL>
      -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--as-needed)
    if(NOT FC_FUZZ) # clang's sanitizer runtime is the executable's, not linked into a shared library
      target_link_options(FoilingCatamaran PRIVATE -Wl,--no-undefined)
    endif()
  endif()
  set_target_properties(FoilingCatamaran PROPERTIES PREFIX "" LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
if(FC_PLATFORM)
  return()
endif()

set(FC_STAGE ${CMAKE_CURRENT_BINARY_DIR}/stage)
if(FC_PORTABLE)
  # the stripped binaries of the platform sub-builds (platforms/CMakeLists.txt)
  set(FC_COPY_BINARIES)
  set(FC_BINARIES)
  foreach(b ${FC_SHIPPED_BINARIES})
    get_filename_component(d ${b} DIRECTORY)
    list(APPEND FC_COPY_BINARIES COMMAND ${CMAKE_COMMAND} -E make_directory ${FC_STAGE}/binaries/${d}
                                 COMMAND ${CMAKE_COMMAND} -E copy ${FC_SHIPPED}/${b} ${FC_STAGE}/binaries/${b})
    list(APPEND FC_BINARIES ${FC_SHIPPED}/${b})
  endforeach()
else()
  set(FC_COPY_BINARIES COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:FoilingCatamaran>
                                   ${FC_STAGE}/binaries/linux64/FoilingCatamaran.so)
  set(FC_BINARIES FoilingCatamaran)
endif()
file(GLOB FC_RESOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/*)
add_custom_command(
  OUTPUT ${FC_FMU_PATH}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${FC_STAGE}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FC_STAGE}/binaries/linux64 ${FC_STAGE}/resources
  COMMAND ${CMAKE_COMMAND} -E copy ${FC_MD_XML} ${FC_STAGE}/modelDescription.xml
  ${FC_COPY_BINARIES}
  COMMAND ${CMAKE_COMMAND} -E copy ${FC_RESOURCES} ${FC_STAGE}/resources/
  COMMAND ${CMAKE_COMMAND} -E rm -f ${FC_FMU_PATH}
  COMMAND ${CMAKE_COMMAND} -E chdir ${FC_STAGE}
          ${CMAKE_COMMAND} -E tar cf ${FC_FMU_PATH} --format=zip modelDescription.xml binaries resources
  DEPENDS ${FC_BINARIES} ${FC_MD_XML} ${FC_RESOURCES}
  COMMENT "Packing FoilingCatamaran.fmu"
  VERBATIM)
add_custom_target(fmu_package ALL DEPENDS ${FC_FMU_PATH})
if(FC_PORTABLE)
  add_dependencies(fmu_package fc_shipped)
endif()
