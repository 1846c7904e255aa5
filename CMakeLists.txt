cmake_minimum_required(VERSION 3.20)
project(snake_dc VERSION 0.1.0 LANGUAGES CXX)

# One colcon package at the root (see docs/architecture.md, "Build layout").
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/SnakeDcHelpers.cmake)

option(BUILD_TESTING "Build the tests" ON)
option(SNAKE_DC_BUILD_SIM "Build the DART simulator component" ON)
option(SNAKE_DC_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(SNAKE_DC_WARNINGS_AS_ERRORS "Treat warnings in project code as errors" OFF)
option(SNAKE_DC_BUILD_PYTHON "Build the Python module (import snake_dc; pybind11-dev)" ON)
option(SNAKE_DC_BUILD_FUZZERS "Build the libFuzzer targets with ASan + UBSan (clang; a separate build)" OFF)
# The HAL's HEBI bus (real SEA Snake modules) needs HEBI's C API, which is not a Debian package:
# AUTO builds it when the API is found (HEBI_ROOT or CMAKE_PREFIX_PATH), ON requires it, OFF leaves it out.
set(SNAKE_DC_HEBI AUTO CACHE STRING "Build the HAL's HEBI bus: AUTO, ON or OFF")
set_property(CACHE SNAKE_DC_HEBI PROPERTY STRINGS AUTO ON OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# Installed executables find the installed libraries.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Every executable is built into bin/ as the programs are installed into bin/: a program finds its
# siblings (snake_launch its components) next to itself in the build tree and the install alike.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

set(SNAKE_DC_HAVE_HEBI OFF)
if(NOT SNAKE_DC_HEBI STREQUAL "OFF")
  list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
  find_package(HEBI QUIET)
  if(HEBI_FOUND)
    set(SNAKE_DC_HAVE_HEBI ON)
    message(STATUS "snake_dc: the HEBI bus is built (HEBI C API: ${HEBI_LIBRARY})")
    add_compile_definitions(SNAKE_DC_HAVE_HEBI=1)
  elseif(SNAKE_DC_HEBI STREQUAL "ON")
    message(FATAL_ERROR "SNAKE_DC_HEBI=ON, but HEBI's C API was not found: install HEBI's C API (hebi.h and "
      "libhebi.so.2, in HEBI's C++ API or its ROS package hebi_cpp_api) and point HEBI_ROOT at the folder "
      "holding include/hebi.h and lib/linux_x86_64/ (docs/hardware.md)")
  else()
    message(STATUS "snake_dc: the HEBI bus is not built (HEBI's C API not found); to build it: "
      "-DSNAKE_DC_HEBI=ON -DHEBI_ROOT=<HEBI C API folder> (docs/hardware.md)")
  endif()
endif()

if(SNAKE_DC_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SNAKE_DC_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every project target carries the sanitizers and libFuzzer's coverage counters (without them
  # only the fuzz targets' own files would guide the fuzzer); vptr checks need RTTI of the
  # (gcc-built) libraries.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Project warning set, applied with target_link_libraries(... PRIVATE snake_dc::warnings).
add_library(snake_dc_warnings INTERFACE)
install(TARGETS snake_dc_warnings EXPORT snake_dcTargets)
add_library(snake_dc::warnings ALIAS snake_dc_warnings)
target_compile_options(snake_dc_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wpedantic
  $<$<BOOL:${SNAKE_DC_WARNINGS_AS_ERRORS}>:-Werror>)

add_subdirectory(common)
add_subdirectory(idl)
add_subdirectory(modules)
add_subdirectory(runtime)
add_subdirectory(components)
add_subdirectory(hal)
if(SNAKE_DC_BUILD_SIM)
  add_subdirectory(sim)
endif()
add_subdirectory(tools)
if(SNAKE_DC_BUILD_PYTHON AND SNAKE_DC_BUILD_SIM)
  add_subdirectory(python)
endif()
# What ./run says after a build: whether this build has the HEBI bus.
if(SNAKE_DC_HAVE_HEBI)
  file(WRITE ${PROJECT_BINARY_DIR}/hebi_bus.txt "built\n")
else()
  file(WRITE ${PROJECT_BINARY_DIR}/hebi_bus.txt "not built\n")
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SNAKE_DC_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(SNAKE_DC_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc/config)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/snake_dc)

# Installed CMake package: find_package(snake_dc) gives snake_dc::interfaces, snake_dc::controller_core, ...
install(EXPORT snake_dcTargets NAMESPACE snake_dc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snake_dc)
configure_package_config_file(cmake/snake_dcConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/snake_dcConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snake_dc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/snake_dcConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/snake_dcConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/snake_dcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/snake_dc)
