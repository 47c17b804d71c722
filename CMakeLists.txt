cmake_minimum_required(VERSION 3.18)
project(hocbf-sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HOCBF_BUILD_TESTS "Build the tests" ON)
option(HOCBF_BUILD_BENCH "Build the benchmarks" ON)
option(HOCBF_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HOCBF_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(HOCBF_BUILD_PYTHON "Build the Python module hocbf when pybind11 and numpy are found" ON)

# scripts/test.sh --sanitize: memory errors, leaks and undefined behaviour
# fail the test that meets them (no recovery from UB).
# HOCBF_SANITIZER_FLAGS: the same flags for programs built outside this
# project against its archives (the installed-package consumer's test).
if(HOCBF_SANITIZE)
  set(HOCBF_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
                            -fno-sanitize=alignment,null,object-size,pointer-overflow
                            -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${HOCBF_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
# scripts/fuzz.sh: every target gets libFuzzer's coverage instrumentation and
# the sanitizers; only the fuzz programs link libFuzzer's main.
if(HOCBF_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HOCBF_BUILD_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package, found through its CMake config.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(NLopt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Warnings on every target: the library, the app, the tools, tests and benches.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
endif()

add_subdirectory(src)
add_subdirectory(apps/hocbf-sim)
add_subdirectory(tools/csv_compare)
# cmake --install: the library, public headers, hocbf-sim, the package config.
include(cmake/install.cmake)
# The Python module (python/CMakeLists.txt says when it is skipped).
if(HOCBF_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(HOCBF_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# The fuzz targets (HOCBF_BUILD_FUZZ) and their corpus replays (ctest).
if(HOCBF_BUILD_FUZZ OR HOCBF_BUILD_TESTS)
  add_subdirectory(tests/fuzz)
endif()
if(HOCBF_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
