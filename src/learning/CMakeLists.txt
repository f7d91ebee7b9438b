cogil_module(learning SOURCES dtw.cpp DEPS cogil::core)
cogil_test(learning_test SOURCES test/dtw_test.cpp DEPS cogil::learning)
cogil_benchmark(learning_bench SOURCES bench/dtw_bench.cpp DEPS cogil::learning)
