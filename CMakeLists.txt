# eomc: equations-of-motion compiler. Top-level build.
cmake_minimum_required(VERSION 3.25)
project(eomc VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(EOMC_WERROR "Treat warnings as errors" OFF)
option(EOMC_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(EOMC_MPI "Spread sweeps and studies over MPI ranks when MPI is found" ON)
add_compile_options(-Wall -Wextra)
if(EOMC_WERROR)
  add_compile_options(-Werror)
endif()
option(EOMC_FUZZ "Build the libFuzzer targets of tests/fuzz (configure with CXX=clang++-14)" OFF)
if(EOMC_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(EOMC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
find_package(fmt REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
# CVODE (BDF with a dense Jacobian and root finding) for stiff nonlinear runs: Debian's
# libsundials-dev ships SUNDIALSConfig.cmake with these imported targets.
find_package(SUNDIALS 6 REQUIRED CONFIG COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
if(EOMC_MPI)
  find_package(MPI COMPONENTS CXX)  # optional: eomc builds and runs without it
endif()
include(GNUInstallDirs)
include(cmake/python.cmake)  # EOMC_PYTHON: pybind11 and the interpreter that has NumPy

include(cmake/eomc.cmake)
# Every install rule without a COMPONENT is part of the package `eomc` (cmake/package.cmake); the
# runtime library's debug copy is the component `dbg` (the package eomc-dbg).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME eomc)
add_subdirectory(runtime)
add_subdirectory(generator)
if(EOMC_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(generated)
add_subdirectory(runtime/examples)
include(cmake/package.cmake)  # install rules, the CMake package eomcConfig.cmake, CPack (.deb)

if(EOMC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  # The main jobs (scripts/setup.sh build) have no test libraries; the test command installs them
  # and configures again, adding the tests to the same build.
  find_package(GTest QUIET)
  find_package(nlohmann_json 3 QUIET)
  find_package(benchmark QUIET)
  if(GTest_FOUND AND nlohmann_json_FOUND AND benchmark_FOUND)
    add_subdirectory(tests)
  else()
    message(STATUS "eomc: no tests (GoogleTest, nlohmann-json or Google Benchmark missing: scripts/setup.sh test)")
  endif()
endif()
