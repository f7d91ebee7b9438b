cogil_module(memory SOURCES behavior.cpp sqlite.cpp library.cpp behavior_report.cpp
             DEPS cogil::core cogil::primitives SQLite::SQLite3)
cogil_test(memory_test SOURCES test/library_test.cpp DEPS cogil::memory)
cogil_test(memory_concurrency_test SOURCES test/library_concurrency_test.cpp DEPS cogil::memory)
