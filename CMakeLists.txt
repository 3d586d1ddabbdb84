cmake_minimum_required(VERSION 3.18)
project(kinhls C CXX)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(KH_WITH_RTL "Build the Verilator cosimulation (needs verilator)" ON)
option(KH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KH_CROSS "Cross build (a toolchain file from cmake/toolchains/): C models, driver, portable tests" OFF)

# The HLS subset's warning flags: the same set as C99 and as C++17.
set(KH_STRICT_FLAGS -Wall -Wextra -Werror -Wno-unknown-pragmas -Wno-unused-label)
if(KH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizer run hunts undefined behaviour, not statistics: the longest sweeps run a tenth
  # of their iterations there (KH_TEST_SCALE divides them; every branch is still taken).
  add_compile_definitions(KH_TEST_SCALE=10)
endif()

find_package(Python3 3.11 REQUIRED COMPONENTS Interpreter)
enable_testing()

set(KH_GEN_DIR ${CMAKE_BINARY_DIR}/gen)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(cmake/rtl_gen.cmake)
include(cmake/hls.cmake)
include(host/driver/driver.cmake)
if(KH_CROSS)
  include(cmake/cross.cmake)
  return()
endif()
find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(tests/driver/digest.cmake)
include(cmake/host_libs.cmake)
include(tests/tests.cmake)
include(host/host.cmake OPTIONAL)
if(NOT KH_SANITIZE)
  include(bench/bench.cmake)
endif()
