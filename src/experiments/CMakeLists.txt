# Chapter IV's experiments: 1A, 1B, 1C, 2, 3A, 3B and the body trials.
cogil_module(experiments
             SOURCES experiments.cpp learning_experiments.cpp experiment_2.cpp experiment_1c.cpp
                     body_experiments.cpp
             DEPS cogil::teaching cogil::execution)
cogil_test(experiments_test
           SOURCES test/learning_experiments_test.cpp test/body_experiments_test.cpp
                   test/experiment_1c_test.cpp
           DEPS cogil::experiments LABELS slow)
add_dependencies(experiments_test cogil)
