cogil_module(core SOURCES error.cpp types.cpp json_field.cpp files.cpp
             DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
cogil_test(core_test SOURCES test/files_test.cpp DEPS cogil::core)
