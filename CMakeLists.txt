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

option(COGIL_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(COGIL_BENCHMARKS "Build the Google Benchmark programs" ON)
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
find_package(tinyxml2 REQUIRED)
if(COGIL_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()
include(GoogleTest)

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
endfunction()

# cogil_test(NAME SOURCES... DEPS ... [LABELS ...]): a GoogleTest program registered with ctest.
# LABELS: `slow` for the speech and experiment sweeps (make test-fast leaves them out).
function(cogil_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             COGIL_BINARY_DIR="${PROJECT_BINARY_DIR}")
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
function(cogil_benchmark name)
  if(NOT COGIL_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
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
