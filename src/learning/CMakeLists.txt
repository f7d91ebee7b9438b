cogil_module(learning SOURCES dtw.cpp features.cpp segmentation.cpp cycles.cpp coaching.cpp
             csv.cpp demo_sets.cpp
             DEPS cogil::core)
# dtw_two is tested bit for bit against dtw(): no fused multiply-adds in one and not the other.
set_source_files_properties(dtw.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
cogil_test(learning_test
           SOURCES test/dtw_test.cpp test/features_test.cpp test/segmentation_test.cpp
                   test/cycles_test.cpp test/coaching_test.cpp test/csv_test.cpp
           DEPS cogil::learning cogil_heap_counter)
cogil_benchmark(learning_bench SOURCES bench/dtw_bench.cpp DEPS cogil::learning)
