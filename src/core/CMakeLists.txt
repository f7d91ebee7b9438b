cogil_module(core SOURCES error.cpp types.cpp features.cpp json_field.cpp files.cpp parallel.cpp beside.cpp
             read_file.cpp
             DEPS Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(cogil_core PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # data_path()
# Test support: the source and build folders (core/test/paths.h), linked into every test.
add_library(cogil_test_paths STATIC test/paths.cpp)
target_include_directories(cogil_test_paths PUBLIC ${PROJECT_BINARY_DIR}/include/core)
target_compile_definitions(cogil_test_paths PRIVATE COGIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                    COGIL_BINARY_DIR="${PROJECT_BINARY_DIR}")
cogil_test(core_test SOURCES test/files_test.cpp test/features_test.cpp test/parallel_test.cpp
           DEPS cogil::core)
# Test support: linked into a test, counts the whole program's heap allocations (heap_counter.h).
add_library(cogil_heap_counter OBJECT test/heap_counter.cpp)
target_include_directories(cogil_heap_counter PUBLIC ${PROJECT_BINARY_DIR}/include/core)
cogil_test(core_reader_regressions_test SOURCES test/reader_regressions_test.cpp DEPS cogil::core)
