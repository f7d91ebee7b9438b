cogil_module(language SOURCES grammar.cpp command.cpp dialogue.cpp DEPS cogil::core)
cogil_test(language_test SOURCES test/command_test.cpp test/dialogue_test.cpp DEPS cogil::language)
