cmake_minimum_required(VERSION 3.25)
project(sssp VERSION 0.2.0 LANGUAGES CXX)

# Space Shuttle Synthesis Program, rebuilt as a design-space sweep service.
# Every dependency comes from Debian packages through find_package: nothing is
# downloaded at configure time.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SSSP_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(SSSP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SSSP_SANITIZE_THREAD "Build with ThreadSanitizer (the sweep layer's tests)" OFF)
option(SSSP_BUILD_TESTS "Build the GoogleTest suite" ON)
# Off by default: a user who wants the programs needs no Google Benchmark.
# scripts/build (and so scripts/test, scripts/bench and CI) turns it on.
option(SSSP_BUILD_BENCHMARKS "Build the Google Benchmark programs (needs libbenchmark-dev)" OFF)
option(SSSP_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(SSSP_WERROR)
  add_compile_options(-Werror)
endif()
if(SSSP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SSSP_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SSSP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SSSP_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
# The optimizer's methods (sweep/optimize): Debian's libnlopt-cxx-dev ships NLoptConfig.cmake.
find_package(NLopt 2.7 REQUIRED CONFIG)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SsspEmbed)

add_subdirectory(engine)
add_subdirectory(sweep)
# A sanitized static library needs the sanitizer runtimes wherever it is linked:
# say so in its interface, so that a program using the installed package links.
if(SSSP_SANITIZE OR SSSP_BUILD_FUZZERS)
  target_link_options(sssp_engine_input INTERFACE -fsanitize=address,undefined)
endif()
include(SsspInstall)

if(SSSP_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(SSSP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

if(SSSP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(SsspTest)
  add_subdirectory(tests)
endif()
