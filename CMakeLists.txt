# foilcat: the one build. Model library (include/ its public header, src/),
# FMI layer and packaging (fmu/), variable table and modelDescription.xml
# (modelDescription/), C master and tools (tools/), the benchmark
# (benchmark/), tests (tests/, run with ctest).
cmake_minimum_required(VERSION 3.20)
project(foilcat VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_C_VISIBILITY_PRESET hidden)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(FC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FC_TSAN "Build with ThreadSanitizer (for the parallel-instances test)" OFF)
option(FC_FUZZ "Build the tests/fuzz targets as libFuzzer fuzzers (clang; tests/fuzz/fuzz.sh)" OFF)
# The portable FMU (platforms/, docs/platforms.md): linux64 by zig cc for glibc
# 2.28 and win64 by mingw-w64, each with SUNDIALS and libxml2 built from their
# Debian sources and linked in. Off in the sanitizer and fuzzer builds, which
# build the linux64 library here against Debian's packages.
if(FC_SANITIZE OR FC_TSAN OR FC_FUZZ)
  set(_fc_portable OFF)
else()
  set(_fc_portable ON)
endif()
option(FC_PORTABLE "Build the FMU's binaries for linux64 (zig cc, glibc 2.28) and win64 (mingw-w64)" ${_fc_portable})
option(FC_WIN64 "With FC_PORTABLE: the win64 binary too, foilcat.exe and the wine tests (OFF: linux64 only, quicker)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# POSIX interfaces (dlopen, mkdtemp, pthreads, clock_gettime) in strict C11 mode.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(FC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FC_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_C_COMPILER=clang")
  endif()
  # coverage instrumentation everywhere; the fuzz targets link the fuzzer
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FC_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# A platform sub-build of platforms/ stops here: its own dependencies and targets.
if(FC_PLATFORM)
  include(platforms/subbuild.cmake)
  return()
endif()

find_package(LibXml2 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

# SUNDIALS from Debian's libsundials-dev, linked statically into the FMU and
# hidden there (-Wl,--exclude-libs,ALL in fmu/CMakeLists.txt).
find_library(SUNDIALS_CVODE_A NAMES libsundials_cvode.a REQUIRED)
find_library(SUNDIALS_ARKODE_A NAMES libsundials_arkode.a REQUIRED)
find_library(SUNDIALS_KINSOL_A NAMES libsundials_kinsol.a REQUIRED)
find_library(SUNDIALS_NVECSERIAL_A NAMES libsundials_nvecserial.a REQUIRED)
find_library(SUNDIALS_LINSOLDENSE_A NAMES libsundials_sunlinsoldense.a REQUIRED)
find_library(SUNDIALS_MATDENSE_A NAMES libsundials_sunmatrixdense.a REQUIRED)
find_library(SUNDIALS_NLSFIXEDPOINT_A NAMES libsundials_sunnonlinsolfixedpoint.a REQUIRED)
find_library(SUNDIALS_GENERIC_A NAMES libsundials_generic.a REQUIRED)
find_path(SUNDIALS_INCLUDE_DIR NAMES cvode/cvode.h REQUIRED)
add_library(fc_sundials INTERFACE)
target_include_directories(fc_sundials INTERFACE ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(fc_sundials INTERFACE
  ${SUNDIALS_CVODE_A} ${SUNDIALS_ARKODE_A} ${SUNDIALS_KINSOL_A}
  ${SUNDIALS_LINSOLDENSE_A} ${SUNDIALS_MATDENSE_A} ${SUNDIALS_NLSFIXEDPOINT_A}
  ${SUNDIALS_NVECSERIAL_A} ${SUNDIALS_GENERIC_A} m)

enable_testing()

set(FC_FMU_PATH ${CMAKE_BINARY_DIR}/FoilingCatamaran.fmu)

add_subdirectory(src)
add_subdirectory(modelDescription)
if(FC_PORTABLE)
  add_subdirectory(platforms)
endif()
add_subdirectory(fmu)
add_subdirectory(tools)
add_subdirectory(benchmark)
add_subdirectory(tests)
