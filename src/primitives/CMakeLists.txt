cogil_module(primitives
  SOURCES trajectory.cpp lwr.cpp spring_damper.cpp dmp.cpp rhythmic_dmp.cpp potential_field.cpp
          reproduction.cpp gripper.cpp generation_method.cpp
  DEPS cogil::core)
# sum()'s AVX2 clone must give the baseline's bits: no multiply-add is fused in either.
set_source_files_properties(lwr.cpp test/lwr_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
cogil_test(primitives_test
  SOURCES test/trajectory_test.cpp test/lwr_test.cpp test/dmp_test.cpp test/rhythmic_dmp_test.cpp
          test/potential_field_test.cpp test/reproduction_test.cpp test/generation_method_test.cpp
          test/json_test.cpp
          test/no_allocation_test.cpp
  DEPS cogil::primitives cogil_heap_counter)
cogil_benchmark(primitives_bench SOURCES bench/primitives_bench.cpp DEPS cogil::primitives)
