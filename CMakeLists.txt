cmake_minimum_required(VERSION 3.25)
project(cogil VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# Line tables only (-g1): backtraces and profiles keep file and line, and a file compiles 16-34 %
# faster than with CMake's -g (measured on 5 files, README "Build"). Only CMake's own default is
# replaced: -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=... still wins.
if(CMAKE_CXX_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "RelWithDebInfo flags" FORCE)
endif()
# Unity builds: the files of a target are compiled 8 at a time as one, so the templates of json,
# Eigen and GoogleTest are instantiated once per batch; 17-40 % less compile time again.
option(COGIL_UNITY "Compile each target's files in batches of 8 (CMake's unity build)" ON)
if(COGIL_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

option(COGIL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(COGIL_BENCHMARKS "Build the Google Benchmark programs" ON)
option(COGIL_SLOW_TESTS "Build the test programs labelled slow (make test-sanitize leaves them out)" ON)
option(COGIL_FUZZ "Add the libFuzzer harnesses of fuzz/ (configure with clang++; make fuzz)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(COGIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(COGIL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
find_package(tinyxml2 REQUIRED)
if(COGIL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()
include(GoogleTest)

# Precompiled headers: nlohmann/json, Eigen and (in tests) GoogleTest take 4-6 s each to parse on
# this project's 2-core machines and nearly every file includes them; parsed once, a cold build
# takes about half as long. Every module, test, benchmark and the program reuse one of two headers,
# so they must share compile flags (ros_io, built as C++17 for roscpp, does not use them).
option(COGIL_PCH "Precompile the third-party headers every file includes" ON)
set(COGIL_PCH_HEADERS <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional> <map>
                      <memory> <optional> <sstream> <string> <string_view> <vector>
                      <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>)
if(COGIL_PCH)
  add_library(cogil_pch STATIC cmake/pch.cpp)
  target_link_libraries(cogil_pch PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
  target_precompile_headers(cogil_pch PRIVATE ${COGIL_PCH_HEADERS})
  add_library(cogil_test_pch STATIC cmake/pch.cpp)
  target_link_libraries(cogil_test_pch PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json GTest::gtest)
  target_precompile_headers(cogil_test_pch PRIVATE ${COGIL_PCH_HEADERS} <gtest/gtest.h>)
endif()
function(cogil_use_pch target pch)
  if(COGIL_PCH)
    target_precompile_headers(${target} REUSE_FROM ${pch})
  endif()
endfunction()

# cogil_module(NAME SOURCES... DEPS ...): one library per module of DESIGN.md's flow. Its headers
# are reached as "NAME/x.h" through an include root of its own (build/include/NAME holds one link,
# NAME -> src/NAME), so a module sees only its own headers and those of the modules it links: an
# include against the flow fails to build.
function(cogil_include_root name dir)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  if(NOT EXISTS ${root}/${name})
    file(MAKE_DIRECTORY ${root})
    file(CREATE_LINK ${dir} ${root}/${name} SYMBOLIC)
  endif()
  set(COGIL_INCLUDE_ROOT ${root} PARENT_SCOPE)
endfunction()
function(cogil_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cogil_${name} STATIC ${M_SOURCES})
  add_library(cogil::${name} ALIAS cogil_${name})
  cogil_include_root(${name} ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(cogil_${name} PUBLIC ${COGIL_INCLUDE_ROOT})
  target_link_libraries(cogil_${name} PUBLIC ${M_DEPS})
  cogil_use_pch(cogil_${name} cogil_pch)
endfunction()

# cogil_test(NAME SOURCES... DEPS ... [LABELS ...]): a GoogleTest program registered with ctest.
# LABELS: `slow` for the speech and experiment sweeps (make test-fast leaves them out).
# PROGRAMS: targets the test runs (built before it), e.g. the `cogil` program.
function(cogil_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS;PROGRAMS" ${ARGN})
  if("slow" IN_LIST T_LABELS AND NOT COGIL_SLOW_TESTS)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} cogil_test_paths GTest::gtest_main)
  cogil_use_pch(${name} cogil_test_pch)
  if(T_PROGRAMS)
    add_dependencies(${name} ${T_PROGRAMS})
  endif()
  set(labels ${T_LABELS})
  if(NOT labels)
    set(labels fast)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES
                       ENVIRONMENT "COGIL_DATA=${PROJECT_SOURCE_DIR}/data" LABELS "${labels}")
endfunction()

# cogil_benchmark(NAME SOURCES... DEPS ...): a Google Benchmark program (not run by ctest; make
# bench runs every one listed in build/benchmarks.txt).
set_property(GLOBAL PROPERTY COGIL_BENCHMARK_PROGRAMS "")
# Built by `make bench` (the target `benchmarks`), not by `make build` or `make test`.
add_custom_target(benchmarks)
function(cogil_benchmark name)
  if(NOT COGIL_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${B_SOURCES})
  add_dependencies(benchmarks ${name})
  target_link_libraries(${name} PRIVATE ${B_DEPS} cogil_test_paths benchmark::benchmark_main)
  cogil_use_pch(${name} cogil_pch)
  set_property(GLOBAL APPEND PROPERTY COGIL_BENCHMARK_PROGRAMS $<TARGET_FILE:${name}>)
endfunction()

# Modules in the order of DESIGN.md's flow: a module links only the ones before it.
# robot (URDF model, kinematics) and primitives (Table 5's dynamical systems, the "generation
# toolbox" the seed keeps in memory) stand beside core: every later module may use them. teaching,
# experiments and server are built on the whole flow; apps/cli (the program) and tools/ come last.
set(COGIL_MODULES core wire robot primitives perception memory learning language planning motion rehearsal
                  global_planning executive execution speech teaching bridge ros experiments server demo)
foreach(m ${COGIL_MODULES})
  add_subdirectory(src/${m})
endforeach()
add_subdirectory(tools/demos)
add_subdirectory(apps/cli)
add_subdirectory(tools/figures)
if(COGIL_FUZZ)
  add_subdirectory(fuzz)
endif()

get_property(benchmarks GLOBAL PROPERTY COGIL_BENCHMARK_PROGRAMS)
list(JOIN benchmarks "\n" benchmarks)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/benchmarks.txt CONTENT "${benchmarks}\n")
