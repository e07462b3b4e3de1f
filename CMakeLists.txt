cmake_minimum_required(VERSION 3.25)
project(pdbt VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# GCC 12's -O3 inlining reports false -Wrestrict and -Wmaybe-uninitialized inside std::string
# (known GCC 12 false positives), which -Werror makes fatal. Release optimises at -O2, as Debian
# builds its packages, so it is warning-free exactly when the tested RelWithDebInfo build is.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
endif()

option(PDBT_BUILD_TESTS "Build the test suite" ON)
option(PDBT_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(PDBT_BUILD_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(PDBT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(PDBT_BUILD_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PDBT_BUILD_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
endif()
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

# One library per folder; the link graph is the layering (docs/architecture.md):
# logic <- policy; logic <- bt <- mc; bt <- sim; mc, sim <- mission; all <- cli.
add_subdirectory(logic)
add_subdirectory(bt)
add_subdirectory(checker)
add_subdirectory(sim)
add_subdirectory(mission)
add_subdirectory(cli)

if(PDBT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PDBT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PDBT_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
