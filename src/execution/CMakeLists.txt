find_package(mujoco REQUIRED)  # mujoco::mujoco; needs libqhull-dev (DEPENDENCIES.md)

cogil_module(execution SOURCES mjcf.cpp world.cpp controller.cpp arm_control.cpp executor.cpp compensator.cpp
             calibration.cpp execution_report.cpp
             DEPS cogil::executive mujoco::mujoco)
target_link_libraries(cogil_execution PRIVATE tinyxml2::tinyxml2)

cogil_test(execution_test
           SOURCES test/world_test.cpp test/controller_test.cpp test/executor_test.cpp
                   test/compensator_test.cpp test/grasp_test.cpp test/avoidance_test.cpp
                   test/calibration_test.cpp test/two_goals_test.cpp
                   test/described_robots_world_test.cpp
           DEPS cogil::execution)
cogil_benchmark(execution_bench SOURCES bench/execution_bench.cpp DEPS cogil::execution)
