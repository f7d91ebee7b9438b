cogil_module(motion SOURCES generate.cpp DEPS cogil::planning cogil::primitives)
cogil_test(motion_test SOURCES test/generate_test.cpp DEPS cogil::motion)
