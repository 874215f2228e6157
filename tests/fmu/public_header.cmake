# fmu.public_header_only: with the include directories the FMI layer (fmu/)
# is compiled with, the model library's public header "foilcat/foilcat.h" and
# the FMI headers are found, and none of the library's private headers
# (src/*.h) is: an include of one from fmu/ does not compile.
#
#   cmake -DCC=<compiler> -DINCLUDES=<dir>|<dir>|... -DPRIVATE=<src/>
#         -DWORK=<scratch folder> -P public_header.cmake
string(REPLACE "|" ";" dirs "${INCLUDES}")
set(flags)
foreach(d ${dirs})
  list(APPEND flags -I${d})
endforeach()
file(GLOB private RELATIVE ${PRIVATE} ${PRIVATE}/*.h)
if(NOT private)
  message(FATAL_ERROR "no private header in ${PRIVATE}")
endif()
file(MAKE_DIRECTORY ${WORK})

# rc and the compiler's messages for a file that includes `header` (mode
# include), or that compiles only where `header` is not found (mode absent:
# __has_include, whatever the compiler's wording or language)
function(probe header mode)
  string(MAKE_C_IDENTIFIER "${header}" name)
  if(mode STREQUAL "include")
    file(WRITE ${WORK}/${name}.c "#include \"${header}\"\nint fc_probe(void);\n")
  else()
    file(WRITE ${WORK}/${name}.c "#if __has_include(\"${header}\")\n#error ${header} is found\n#endif\nint fc_probe(void);\n")
  endif()
  execute_process(COMMAND ${CC} -std=c11 -fsyntax-only ${flags} ${WORK}/${name}.c
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(rc ${rc} PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
endfunction()

foreach(h foilcat/foilcat.h fmi2Functions.h)
  probe(${h} include)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "\"${h}\" does not compile with the FMI layer's include directories:\n${out}")
  endif()
  message(STATUS "found: ${h}")
endforeach()
foreach(h ${private})
  probe(${h} absent)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the private header src/${h} is on the FMI layer's include path (rc ${rc}):\n${out}")
  endif()
  message(STATUS "not found, as it must: src/${h}")
endforeach()
