cogil_module(rehearsal SOURCES rehearsal.cpp collision.cpp arms.cpp DEPS cogil::motion cogil::robot)
cogil_test(rehearsal_test SOURCES test/rehearsal_test.cpp test/allocation_test.cpp test/grasp_test.cpp
                   test/arms_test.cpp test/avoidance_margin_test.cpp test/skip_test.cpp
           DEPS cogil::rehearsal cogil_heap_counter)
