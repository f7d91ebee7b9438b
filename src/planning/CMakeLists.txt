cogil_module(planning SOURCES behavior_graph.cpp graph_report.cpp DEPS cogil::memory)
cogil_test(planning_test SOURCES test/behavior_graph_test.cpp DEPS cogil::planning)
cogil_benchmark(planning_bench SOURCES bench/planning_bench.cpp DEPS cogil::planning)
