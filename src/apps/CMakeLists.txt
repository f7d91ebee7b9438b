cogil_module(apps SOURCES report.cpp DEPS cogil::planning cogil::language)
add_executable(cogil cli/main.cpp cli/library_cmd.cpp cli/graph_cmd.cpp cli/sequence_cmd.cpp
                     cli/demo_cmd.cpp)
target_link_libraries(cogil PRIVATE cogil::apps CLI11::CLI11)
set_target_properties(cogil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
cogil_test(cli_test SOURCES test/cli_test.cpp DEPS cogil::core)
add_dependencies(cli_test cogil)
