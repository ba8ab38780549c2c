cmake_minimum_required(VERSION 3.25)
project(groundhog VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "A mobile robot that learns by classical conditioning where and when it gets hurt")

set(GROUNDHOG_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GROUNDHOG_TOP_LEVEL ON)
endif()

option(GROUNDHOG_BUILD_TESTS "Build the tests" ${GROUNDHOG_TOP_LEVEL})
option(GROUNDHOG_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(GROUNDHOG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GROUNDHOG_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(GROUNDHOG_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(GROUNDHOG_BUILD_PYTHON "Build the Python module (pybind11, Debian's python3)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

include(GroundhogOptions)
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(src)

if(GROUNDHOG_BUILD_TESTS)
  enable_testing()
endif()
if(GROUNDHOG_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GROUNDHOG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GROUNDHOG_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GROUNDHOG_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(GroundhogInstall)
