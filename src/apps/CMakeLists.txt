cogil_module(apps SOURCES report.cpp plan_report.cpp experiments.cpp DEPS cogil::executive)
target_compile_definitions(cogil_apps PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(cogil cli/main.cpp cli/library_cmd.cpp cli/graph_cmd.cpp cli/sequence_cmd.cpp
                     cli/demo_cmd.cpp cli/plan_cmd.cpp cli/experiment_cmd.cpp cli/bench_cmd.cpp)
target_link_libraries(cogil PRIVATE cogil::apps CLI11::CLI11)
set_target_properties(cogil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
cogil_test(cli_test SOURCES test/cli_test.cpp DEPS cogil::core)
add_dependencies(cli_test cogil)
