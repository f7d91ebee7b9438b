cmake_minimum_required(VERSION 3.25)
project(cogil VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(COGIL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(COGIL_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(COGIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(tinyxml2 REQUIRED)
if(COGIL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()
include(GoogleTest)

# cogil_module(NAME SOURCES... DEPS ...): one library per module of DESIGN.md's flow.
function(cogil_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(cogil_${name} STATIC ${M_SOURCES})
  add_library(cogil::${name} ALIAS cogil_${name})
  target_include_directories(cogil_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(cogil_${name} PUBLIC ${M_DEPS})
endfunction()

# cogil_test(NAME SOURCES... DEPS ...): a GoogleTest program registered with ctest.
function(cogil_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COGIL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "COGIL_DATA=${PROJECT_SOURCE_DIR}/data")
endfunction()

# cogil_benchmark(NAME SOURCES... DEPS ...): a Google Benchmark program (not run by ctest).
function(cogil_benchmark name)
  if(NOT COGIL_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# Modules in the order of DESIGN.md's flow: a module links only the ones before it.
# robot (URDF model, kinematics) and primitives (Table 5's dynamical systems, the "generation
# toolbox" the seed keeps in memory) stand beside core: every later module may use them.
set(COGIL_MODULES core robot primitives perception memory learning language planning motion rehearsal
                  executive execution speech apps)
# COGIL_SKIP_MODULES leaves modules out while they are work in progress (none is now).
set(COGIL_SKIP_MODULES "" CACHE STRING "Modules to leave out of the build (work in progress)")
foreach(m ${COGIL_MODULES})
  if(m IN_LIST COGIL_SKIP_MODULES)
    continue()
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${m}/CMakeLists.txt)
    add_subdirectory(src/${m})
  endif()
endforeach()
