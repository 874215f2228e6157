# The portable binaries of the FMU (docs/platforms.md), added by the main build
# when FC_PORTABLE is on:
#   linux64: zig cc for x86_64-linux-gnu.2.28 (glibc 2.28 and newer), SUNDIALS
#            and libxml2 linked in statically; libzip and zlib too, for the
#            clean-room importer (tests/cleanroom, built by the main build);
#   win64:   Debian's mingw-w64 gcc, SUNDIALS and libxml2 linked in statically;
#            with libzip and zlib, foilcat.exe and the tests' importer, run
#            under wine by ctest (tests/wine).
# The libraries are built from the Debian source packages that
# platforms/sources.sh unpacks into FC_SOURCES_DIR (tools/setup.sh runs it),
# once per platform into build/deps/<platform> (ExternalProject's stamps keep
# them: not redone on every build). The project itself is built for each
# platform by a sub-build of this source tree (FC_PLATFORM, platforms/subbuild.cmake)
# in build/<platform>, on every build (incremental).
include(ExternalProject)

set(FC_SOURCES_DIR ${CMAKE_BINARY_DIR}/sources CACHE PATH
    "Debian source packages of libxml2, sundials, zlib and libzip (platforms/sources.sh)")
set(FC_DEPS_VERSIONS libxml2:2.9.14 sundials:6.4.1 zlib:1.2.13 libzip:1.7.3)
foreach(dv ${FC_DEPS_VERSIONS})
  string(REPLACE ":" ";" dv "${dv}")
  list(GET dv 0 name)
  list(GET dv 1 version)
  file(GLOB dir LIST_DIRECTORIES true "${FC_SOURCES_DIR}/${name}-${version}*")
  if(NOT dir)
    message(FATAL_ERROR "no ${name} ${version} source in ${FC_SOURCES_DIR}: run tools/setup.sh "
                        "(or platforms/sources.sh ${FC_SOURCES_DIR}), or configure with -DFC_PORTABLE=OFF")
  endif()
  list(GET dir 0 dir)
  set(FC_SRC_${name} ${dir})
endforeach()

# ---- compilers --------------------------------------------------------------
# zig from the ziglang package of .venv (requirements.txt); its caches in build/.
execute_process(
  COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python -c "import ziglang, os; print(os.path.join(os.path.dirname(ziglang.__file__), 'zig'))"
  OUTPUT_VARIABLE _fc_zig OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _fc_zig_rc)
set(FC_ZIG "${_fc_zig}" CACHE FILEPATH "zig (the ziglang package of .venv)")
if(NOT EXISTS "${FC_ZIG}")
  message(FATAL_ERROR "zig not found (the ziglang package of .venv: run tools/setup.sh), or configure with -DFC_PORTABLE=OFF")
endif()
set(FC_ZIG_TARGET x86_64-linux-gnu.2.28)
set(FC_TOOLS_DIR ${CMAKE_BINARY_DIR}/platform-tools)
foreach(tool cc ar ranlib)
  if(tool STREQUAL "cc")
    set(FC_ZIG_COMMAND "cc -target ${FC_ZIG_TARGET} -mcpu=baseline -fno-sanitize=undefined")
  else()
    set(FC_ZIG_COMMAND "${tool}")
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/zig-wrapper.sh.in ${FC_TOOLS_DIR}/zig-${tool}
                 FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                  WORLD_READ WORLD_EXECUTE @ONLY)
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/linux64.cmake.in ${FC_TOOLS_DIR}/linux64.cmake @ONLY)
# zig links glibc's libpthread.so.0 before libc.so.6; before glibc 2.34 the
# former also defines read, write, close and a few more, so that a library
# calling them would need libpthread.so.0. Its libc.so.6 given first takes
# them (FC_ZIG_LIBC, the first input of the FMU's link).
file(WRITE ${FC_TOOLS_DIR}/probe.c "int fc_probe(void) { return 0; }\n")
execute_process(COMMAND ${FC_TOOLS_DIR}/zig-cc -shared -v -o ${FC_TOOLS_DIR}/probe.so ${FC_TOOLS_DIR}/probe.c
                ERROR_VARIABLE _fc_probe OUTPUT_VARIABLE _fc_probe_out RESULT_VARIABLE _fc_probe_rc)
string(REGEX MATCH "[^ \n\"]*/libc\\.so\\.6" FC_ZIG_LIBC "${_fc_probe}")
if(NOT _fc_probe_rc EQUAL 0 OR NOT EXISTS "${FC_ZIG_LIBC}")
  message(FATAL_ERROR "zig cc cannot link for ${FC_ZIG_TARGET} (or its libc.so.6 is not named):\n${_fc_probe}")
endif()

find_program(FC_MINGW_CC NAMES x86_64-w64-mingw32-gcc-win32 x86_64-w64-mingw32-gcc)
find_program(FC_MINGW_STRIP NAMES x86_64-w64-mingw32-strip)
if(FC_WIN64)
  if(NOT FC_MINGW_CC OR NOT FC_MINGW_STRIP)
    message(FATAL_ERROR "mingw-w64 not found (Debian's gcc-mingw-w64-x86-64: tools/setup.sh), or configure with -DFC_WIN64=OFF")
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/win64.cmake.in ${FC_TOOLS_DIR}/win64.cmake @ONLY)
endif()
find_program(FC_STRIP NAMES strip REQUIRED)

# ---- the libraries, once per platform ----------------------------------------
# Flags of every static library: position-independent (linked into the FMU),
# no build path in what is shipped.
set(FC_DEPS_FLAGS "-O2 -ffile-prefix-map=${FC_SOURCES_DIR}/=")

function(fc_deps platform)
  set(prefix ${CMAKE_BINARY_DIR}/deps/${platform})
  set(common
    -DCMAKE_TOOLCHAIN_FILE=${FC_TOOLS_DIR}/${platform}.cmake
    -DCMAKE_INSTALL_PREFIX=${prefix}
    -DCMAKE_INSTALL_LIBDIR=lib
    -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_C_FLAGS_RELEASE=-DNDEBUG
    "-DCMAKE_C_FLAGS=${FC_DEPS_FLAGS} ${ARGN}"
    -DCMAKE_POSITION_INDEPENDENT_CODE=ON
    -DBUILD_SHARED_LIBS=OFF)
  set(ep LOG_CONFIGURE ON LOG_BUILD ON LOG_INSTALL ON LOG_OUTPUT_ON_FAILURE ON
         PREFIX ${CMAKE_BINARY_DIR}/deps/${platform}/build INSTALL_DIR ${prefix}
         BUILD_COMMAND ${CMAKE_COMMAND} --build <BINARY_DIR> -j2)
  if(platform STREQUAL "win64")
    # its threads.c frees per-thread state from the FMU's DllMain (fmu/fmu.c)
    set(xml_threads -DHAVE_PTHREAD_H=OFF "-DCMAKE_C_FLAGS=${FC_DEPS_FLAGS} ${ARGN} -DLIBXML_STATIC -DLIBXML_STATIC_FOR_DLL")
  endif()
  ExternalProject_Add(${platform}_libxml2 SOURCE_DIR ${FC_SRC_libxml2} ${ep}
    CMAKE_ARGS ${common} ${xml_threads}
      -DLIBXML2_WITH_ICU=OFF -DLIBXML2_WITH_ICONV=OFF -DLIBXML2_WITH_LZMA=OFF -DLIBXML2_WITH_ZLIB=OFF
      -DLIBXML2_WITH_HTTP=OFF -DLIBXML2_WITH_FTP=OFF -DLIBXML2_WITH_PYTHON=OFF -DLIBXML2_WITH_MODULES=OFF
      -DLIBXML2_WITH_LEGACY=OFF -DLIBXML2_WITH_TESTS=OFF -DLIBXML2_WITH_PROGRAMS=OFF
      -DLIBXML2_WITH_THREADS=ON
    BUILD_BYPRODUCTS ${prefix}/lib/libxml2.a)
  ExternalProject_Add(${platform}_sundials SOURCE_DIR ${FC_SRC_sundials} ${ep}
    CMAKE_ARGS ${common} -DBUILD_STATIC_LIBS=ON
      -DBUILD_CVODE=ON -DBUILD_ARKODE=ON -DBUILD_KINSOL=ON -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF
      -DBUILD_FORTRAN_MODULE_INTERFACE=OFF -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF
      -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF -DENABLE_PTHREAD=OFF -DENABLE_KLU=OFF -DENABLE_LAPACK=OFF
      -DBUILD_TESTING=OFF)
  ExternalProject_Add(${platform}_zlib SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/zlib ${ep}
    CMAKE_ARGS ${common} -DZLIB_SOURCE_DIR=${FC_SRC_zlib})
  ExternalProject_Add(${platform}_libzip SOURCE_DIR ${FC_SRC_libzip} ${ep}
    DEPENDS ${platform}_zlib
    CMAKE_ARGS ${common} -DZLIB_INCLUDE_DIR=${prefix}/include -DZLIB_LIBRARY=${prefix}/lib/libz.a
      -DENABLE_COMMONCRYPTO=OFF -DENABLE_GNUTLS=OFF -DENABLE_MBEDTLS=OFF -DENABLE_OPENSSL=OFF
      -DENABLE_WINDOWS_CRYPTO=OFF -DENABLE_BZIP2=OFF -DENABLE_LZMA=OFF -DENABLE_ZSTD=OFF
      -DBUILD_TOOLS=OFF -DBUILD_REGRESS=OFF -DBUILD_EXAMPLES=OFF -DBUILD_DOC=OFF)
endfunction()

# ---- the project, once per platform -------------------------------------------
# platform, then the targets to build
function(fc_platform_build platform)
  set(bin ${CMAKE_BINARY_DIR}/${platform})
  ExternalProject_Add(fc_${platform}
    SOURCE_DIR ${PROJECT_SOURCE_DIR}
    BINARY_DIR ${bin}
    PREFIX ${CMAKE_BINARY_DIR}/deps/${platform}/build
    DEPENDS ${platform}_libxml2 ${platform}_sundials ${platform}_zlib ${platform}_libzip model_description
    CMAKE_ARGS
      -DCMAKE_TOOLCHAIN_FILE=${FC_TOOLS_DIR}/${platform}.cmake
      -DCMAKE_BUILD_TYPE=RelWithDebInfo
      -DFC_PLATFORM=${platform}
      -DFC_DEPS_PREFIX=${CMAKE_BINARY_DIR}/deps/${platform}
      -DFC_GUID_DIR=${FC_GUID_DIR}
      -DFC_ZIG_LIBC=${FC_ZIG_LIBC}
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${bin} -j2 --target ${ARGN}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS ${FC_${platform}_OUTPUTS})
endfunction()

fc_deps(linux64)
# libxml2's source files, by which tests/fmu/test_alloc_fail tells its code in the FMU
set(FC_LINUX64_LIBXML2_FILES ${CMAKE_BINARY_DIR}/deps/linux64/libxml2-files.txt CACHE INTERNAL "")
ExternalProject_Add_Step(linux64_libxml2 files
  COMMAND sh -c "ar t lib/libxml2.a | sed 's/[.]o$//' > libxml2-files.txt"
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/deps/linux64
  DEPENDEES install BYPRODUCTS ${FC_LINUX64_LIBXML2_FILES})
set(FC_LINUX64_SO ${CMAKE_BINARY_DIR}/linux64/fmu/FoilingCatamaran.so CACHE INTERNAL "")
set(FC_linux64_OUTPUTS ${FC_LINUX64_SO})
fc_platform_build(linux64 FoilingCatamaran)

if(FC_WIN64)
  fc_deps(win64)
  set(FC_WIN64_DLL ${CMAKE_BINARY_DIR}/win64/fmu/FoilingCatamaran.dll CACHE INTERNAL "")
  set(FC_WIN64_BIN ${CMAKE_BINARY_DIR}/win64/bin CACHE INTERNAL "")
  set(FC_win64_OUTPUTS ${FC_WIN64_DLL} ${FC_WIN64_BIN}/foilcat.exe ${FC_WIN64_BIN}/test_winpaths.exe
      ${FC_WIN64_BIN}/test_numbers.exe)
  fc_platform_build(win64 FoilingCatamaran foilcat test_winpaths test_numbers)
endif()

# The shipped binaries: stripped copies (the unstripped ones stay in
# build/linux64 and build/win64 for debugging).
set(FC_SHIPPED ${CMAKE_BINARY_DIR}/shipped)
add_custom_command(OUTPUT ${FC_SHIPPED}/linux64/FoilingCatamaran.so
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FC_SHIPPED}/linux64
  COMMAND ${FC_STRIP} --strip-all -o ${FC_SHIPPED}/linux64/FoilingCatamaran.so ${FC_LINUX64_SO}
  DEPENDS ${FC_LINUX64_SO} fc_linux64
  COMMENT "Stripping binaries/linux64/FoilingCatamaran.so" VERBATIM)
set(FC_SHIPPED_BINARIES linux64/FoilingCatamaran.so)
if(FC_WIN64)
  add_custom_command(OUTPUT ${FC_SHIPPED}/win64/FoilingCatamaran.dll
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FC_SHIPPED}/win64
    COMMAND ${FC_MINGW_STRIP} --strip-all -o ${FC_SHIPPED}/win64/FoilingCatamaran.dll ${FC_WIN64_DLL}
    DEPENDS ${FC_WIN64_DLL} fc_win64
    COMMENT "Stripping binaries/win64/FoilingCatamaran.dll" VERBATIM)
  list(APPEND FC_SHIPPED_BINARIES win64/FoilingCatamaran.dll)
endif()
list(TRANSFORM FC_SHIPPED_BINARIES PREPEND ${FC_SHIPPED}/ OUTPUT_VARIABLE _fc_shipped)
add_custom_target(fc_shipped DEPENDS ${_fc_shipped})
set(FC_SHIPPED_BINARIES ${FC_SHIPPED_BINARIES} PARENT_SCOPE)
set(FC_SHIPPED ${FC_SHIPPED} PARENT_SCOPE)
