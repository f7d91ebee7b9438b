# Beyond the seed: a global planner for the arm's way (OMPL 1.5, Debian's libompl-dev; its config
# names Boost and ODE, whose -dev packages the Makefile installs: DEPENDENCIES.md).
find_package(ompl REQUIRED)
cogil_module(global_planning SOURCES tool_path.cpp DEPS cogil::rehearsal)
target_include_directories(cogil_global_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(cogil_global_planning PRIVATE ${OMPL_LIBRARIES})
cogil_test(global_planning_test SOURCES test/tool_path_test.cpp DEPS cogil::global_planning)
