# Chapter IV's experiments: 1A, 1B, 1C, 2, 3A, 3B and the body trials, as tables (table.h).
cogil_module(experiments
             SOURCES table.cpp printed.cpp common.cpp experiments.cpp experiment_1a.cpp
                     experiment_1b.cpp experiment_1c.cpp experiment_2.cpp experiment_3a.cpp
                     experiment_3b.cpp tables_21_22.cpp failing_arm_reasons.cpp feasible_area.cpp
                     body_experiments.cpp table15.cpp figure_data.cpp
             DEPS cogil::teaching cogil::execution)
cogil_test(experiments_test
           SOURCES test/learning_experiments_test.cpp test/body_experiments_test.cpp
                   test/experiment_1c_test.cpp test/experiment_3a_robots_test.cpp
           DEPS cogil::experiments LABELS slow PROGRAMS cogil)
cogil_test(experiments_table_test SOURCES test/table_test.cpp DEPS cogil::experiments)
cogil_test(rehearsal_reference_test SOURCES test/rehearsal_reference_test.cpp
           DEPS cogil::experiments)
