# The synthetic demonstration generator (a developer tool, outside the production libraries).
# cogil_make_demos [DIR]: rewrites the bundled sets of data/demos (bundled_test checks them).
add_library(cogil_demo_tools STATIC generator.cpp bundled_sets.cpp skeleton_streams.cpp)
target_include_directories(cogil_demo_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cogil_demo_tools PUBLIC cogil::learning)
cogil_use_pch(cogil_demo_tools cogil_pch)
add_executable(cogil_make_demos make_demos.cpp)
target_link_libraries(cogil_make_demos PRIVATE cogil_demo_tools)
cogil_test(demo_tools_test SOURCES test/generator_test.cpp test/bundled_test.cpp
           DEPS cogil_demo_tools)
# Skeleton streams from known hand paths, read back by `cogil acquire` (Appendix A).
cogil_test(acquisition_test SOURCES test/acquisition_test.cpp test/acquire_cli_test.cpp DEPS cogil_demo_tools cogil::teaching)
add_dependencies(acquisition_test cogil)
cogil_benchmark(acquisition_bench SOURCES bench/acquisition_bench.cpp
                DEPS cogil_demo_tools cogil::teaching)
