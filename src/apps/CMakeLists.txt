cogil_module(apps SOURCES report.cpp plan_report.cpp experiments.cpp DEPS cogil::executive)
target_compile_definitions(cogil_apps PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(cogil cli/main.cpp cli/library_cmd.cpp cli/graph_cmd.cpp cli/sequence_cmd.cpp
                     cli/demo_cmd.cpp cli/plan_cmd.cpp cli/experiment_cmd.cpp cli/bench_cmd.cpp cli/execute_cmd.cpp)
target_link_libraries(cogil PRIVATE cogil::apps cogil::execution CLI11::CLI11)
set_target_properties(cogil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
cogil_test(cli_test SOURCES test/cli_test.cpp DEPS cogil::core)
add_dependencies(cli_test cogil)
cogil_test(plan_cli_test SOURCES test/plan_cli_test.cpp DEPS cogil::core)
add_dependencies(plan_cli_test cogil)
# Teaching (cogil teach, cogil dialogue) and Experiments 1A, 1B, 2.
target_sources(cogil_apps PRIVATE teach.cpp dialogue.cpp learning_experiments.cpp)
target_link_libraries(cogil_apps PUBLIC cogil::learning)
target_sources(cogil PRIVATE cli/teach_cmd.cpp cli/dialogue_cmd.cpp)
# Voice: cogil listen, spoken dialogue turns and answers, the demo's voice path.
target_sources(cogil PRIVATE cli/listen_cmd.cpp)
target_link_libraries(cogil PRIVATE cogil::speech)
cogil_test(teach_cli_test SOURCES test/teach_cli_test.cpp DEPS cogil::primitives)
add_dependencies(teach_cli_test cogil)
cogil_test(learning_experiments_test SOURCES test/learning_experiments_test.cpp DEPS cogil::apps)
add_dependencies(learning_experiments_test cogil)
# The experiments' plans executed on the simulated body (issue 5).
target_sources(cogil_apps PRIVATE body_experiments.cpp)
target_link_libraries(cogil_apps PUBLIC cogil::execution)
cogil_test(voice_cli_test SOURCES test/voice_cli_test.cpp DEPS cogil::speech)
add_dependencies(voice_cli_test cogil)
cogil_test(body_experiments_test SOURCES test/body_experiments_test.cpp DEPS cogil::apps)
target_sources(cogil_apps PRIVATE experiment_2.cpp)  # Experiment 2, split from learning_experiments.cpp
# Vision (Appendix A's object tracking): cogil render, cogil perceive.
target_sources(cogil PRIVATE cli/render_cmd.cpp cli/perceive_cmd.cpp)
target_link_libraries(cogil PRIVATE cogil::perception)
cogil_test(vision_cli_test SOURCES test/vision_cli_test.cpp DEPS cogil::core)
add_dependencies(vision_cli_test cogil)
