# libFuzzer harnesses over every reader of outside data (README "Fuzzing"). Built only in their own
# clang build directory (COGIL_FUZZ=ON, see the Makefile's `fuzz` target); the rest stays on g++.
# Each fuzz_NAME has its seed corpus in fuzz/corpus/NAME.
add_library(cogil_fuzz_input STATIC fuzz_input.cpp)
target_compile_options(cogil_fuzz_input PRIVATE -fsanitize=fuzzer-no-link)
set(COGIL_FUZZ_HARNESSES)
function(cogil_fuzzer name)
  cmake_parse_arguments(F "" "" "DEPS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE cogil_fuzz_input ${F_DEPS})
  target_compile_definitions(fuzz_${name} PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(COGIL_FUZZ_HARNESSES ${COGIL_FUZZ_HARNESSES} fuzz_${name} PARENT_SCOPE)
endfunction()

cogil_fuzzer(scene DEPS cogil::core)
cogil_fuzzer(demonstration DEPS cogil::core)
cogil_fuzzer(camera DEPS cogil::perception)
cogil_fuzzer(library_models DEPS cogil::memory)
cogil_fuzzer(demonstration_csv DEPS cogil::learning)
cogil_fuzzer(wav DEPS cogil::speech)
cogil_fuzzer(urdf DEPS cogil::robot)
cogil_fuzzer(robot_description DEPS cogil::robot)
cogil_fuzzer(command DEPS cogil::language)
cogil_fuzzer(skeleton_csv DEPS cogil::perception)
cogil_fuzzer(azure_json DEPS cogil::perception)
cogil_fuzzer(bvh DEPS cogil::perception)
cogil_fuzzer(wire DEPS cogil::wire)
# The frame reader alone: the bridge library would pull in the whole executive.
cogil_fuzzer(bridge_frames DEPS cogil::wire)
target_sources(fuzz_bridge_frames PRIVATE ${PROJECT_SOURCE_DIR}/src/bridge/frames.cpp)
target_include_directories(fuzz_bridge_frames PRIVATE ${PROJECT_BINARY_DIR}/include/bridge)
# fuzz_make_seeds DIR: rewrites the seed corpora (fuzz/corpus) from the project's writers.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE cogil_demo_tools cogil::primitives cogil::perception cogil::speech
                                              cogil::wire)
add_custom_target(fuzzers DEPENDS ${COGIL_FUZZ_HARNESSES})
