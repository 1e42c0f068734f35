# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(grantherm VERSION 0.1.0 LANGUAGES C CXX)

option(GRANTHERM_BUILD_TESTS        "Build the GoogleTest suites"                 ON)
option(GRANTHERM_BUILD_BENCHMARKS   "Build the Google Benchmark kernels"          OFF)
option(GRANTHERM_NATIVE             "Compile with -march=native (not portable)"   OFF)
option(GRANTHERM_ENABLE_SANITIZERS  "ASan + UBSan for dev builds"                 OFF)
option(GRANTHERM_WARNINGS_AS_ERRORS "Treat warnings as errors (CI)"               OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/version.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)
# OFF gives a serial build: programs then refuse run.threads > 1 (exit code 2).
option(GRANTHERM_OPENMP "Thread the pair loop with OpenMP when the compiler supports it" ON)
if(GRANTHERM_OPENMP)
  find_package(OpenMP COMPONENTS CXX)
endif()

add_subdirectory(libcore)
add_subdirectory(shear_md)
add_subdirectory(edwards_anneal)
add_subdirectory(compare)
add_subdirectory(workflow/study_report)
add_subdirectory(bench)

if(GRANTHERM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
