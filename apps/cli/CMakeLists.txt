# The cogil program: main and one thin file per subcommand (parse options, call a module, print).
add_executable(cogil main.cpp library_cmd.cpp graph_cmd.cpp sequence_cmd.cpp plan_cmd.cpp
                     execute_cmd.cpp calibrate_cmd.cpp teach_cmd.cpp dialogue_cmd.cpp listen_cmd.cpp render_cmd.cpp
                     perceive_cmd.cpp acquire_cmd.cpp serve_cmd.cpp bridge_cmd.cpp experiment_cmd.cpp bench_cmd.cpp demo_cmd.cpp)
target_include_directories(cogil PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cogil PRIVATE cogil::demo cogil::server cogil::bridge CLI11::CLI11)
set_target_properties(cogil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(COGIL_PCH)  # CLI11 is another 6 s per file to parse
  target_precompile_headers(cogil PRIVATE ${COGIL_PCH_HEADERS} <CLI/CLI.hpp>)
endif()

foreach(t cli_test plan_cli_test teach_cli_test vision_cli_test calibrate_cli_test)
  cogil_test(${t} SOURCES test/${t}.cpp DEPS cogil::core cogil::primitives)
  add_dependencies(${t} cogil)
endforeach()
cogil_test(voice_cli_test SOURCES test/voice_cli_test.cpp DEPS cogil::speech LABELS slow PROGRAMS cogil)
# Hardening (issue 17): the execution guard; the library under SIGKILL and concurrent programs.
cogil_test(execute_guard_cli_test SOURCES test/execute_guard_cli_test.cpp DEPS cogil::core)
add_dependencies(execute_guard_cli_test cogil)
# About a minute or two (200 teach runs killed): labelled slow.
cogil_test(library_crash_cli_test SOURCES test/library_crash_cli_test.cpp DEPS cogil::memory
           LABELS slow PROGRAMS cogil)
