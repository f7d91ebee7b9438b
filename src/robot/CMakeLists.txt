cogil_module(robot SOURCES robot_model.cpp urdf_reader.cpp kinematics.cpp
             DEPS cogil::core Eigen3::Eigen)
target_link_libraries(cogil_robot PRIVATE tinyxml2::tinyxml2)
# The forward kinematics' short path is tested bit for bit against the general chain; a compiler
# free to fuse a multiply and an add (FMA, the default on aarch64) could fuse them differently.
set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
if(COGIL_FUZZ)
  # The fuzzers explore the readers, not the IK that solves each arm's home when a model is built:
  # instrumented, its iterations on odd arms were nearly all of an input's time (URDF fuzzer:
  # 78 exec/s). It runs under ASan and UBSan in make test-sanitize (the robot tests' IK sweeps).
  set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=fuzzer-no-link,address,undefined"
                              SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
endif()

cogil_test(robot_test
           SOURCES test/urdf_reader_test.cpp test/kinematics_test.cpp test/reachability_test.cpp
                   test/allocation_test.cpp test/description_test.cpp test/redundant_arm_test.cpp
           DEPS cogil::robot cogil_heap_counter)
cogil_benchmark(robot_bench SOURCES bench/robot_bench.cpp DEPS cogil::robot)
