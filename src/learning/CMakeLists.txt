cogil_module(learning SOURCES dtw.cpp features.cpp segmentation.cpp cycles.cpp coaching.cpp
             csv.cpp generator.cpp demo_sets.cpp
             DEPS cogil::core)
cogil_test(learning_test
           SOURCES test/dtw_test.cpp test/features_test.cpp test/segmentation_test.cpp
                   test/cycles_test.cpp test/coaching_test.cpp test/csv_test.cpp
                   test/generator_test.cpp test/bundled_test.cpp
           DEPS cogil::learning cogil_heap_counter)
cogil_benchmark(learning_bench SOURCES bench/dtw_bench.cpp DEPS cogil::learning)
# learning_make_demos [DIR]: rewrites the bundled sets of data/demos (bundled_test checks them).
add_executable(learning_make_demos tools/make_demos.cpp)
target_link_libraries(learning_make_demos PRIVATE cogil::learning)
