# Strider: Linear Genetic Programming of biped gait controllers, as an island model over MPI.
cmake_minimum_required(VERSION 3.25)
project(strider VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STRIDER_WERROR "Treat compiler warnings as errors" ON)
option(STRIDER_BUILD_TESTS "Build the test suite" ON)
option(STRIDER_BUILD_BENCH "Build the benchmarks" ON)
option(STRIDER_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; see scripts/fuzz.sh)" OFF)

# -ffp-contract=off: no fused multiply-add, so that a program computes the same
# bits in the VRM, in its exported C function and on every machine.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(STRIDER_WERROR)
  add_compile_options(-Werror)
endif()

# A fuzz tree: every library gets coverage instrumentation and the sanitizers, so that
# the targets of tests/fuzz (linked with -fsanitize=fuzzer) see every bad access. UB
# aborts rather than printing and going on, so that libFuzzer keeps the input. Asserts
# stay on: configure with a build type that keeps them (scripts/fuzz.sh uses "Fuzz",
# which adds no flags of its own).
if(STRIDER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRIDER_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -O1 -gline-tables-only)
endif()

# The commit a build comes from, stored in run files and checkpoints.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE STRIDER_GIT_HASH
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR STRIDER_GIT_HASH STREQUAL "")
  set(STRIDER_GIT_HASH "unknown")
endif()

find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode) # Debian's libode-dev: double precision
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS serialization)
find_package(MPI REQUIRED COMPONENTS C) # Debian's Open MPI; only migration/ and src/app use it

# One library per folder; the arrows in docs/design.md are the only includes allowed.
add_subdirectory(src/hash)
add_subdirectory(src/lgp)
add_subdirectory(sim)
add_subdirectory(src/control)
add_subdirectory(deme)
add_subdirectory(src/serialization)
add_subdirectory(migration)
add_subdirectory(src/io)
add_subdirectory(src/island)
add_subdirectory(src/app)

if(STRIDER_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(STRIDER_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(STRIDER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
