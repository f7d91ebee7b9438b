# Teaching: generalize, fit and store a behavior; Appendix E's learning dialogue.
cogil_module(teaching SOURCES teach.cpp dialogue.cpp acquire.cpp stream_dialogue.cpp
             DEPS cogil::learning cogil::executive cogil::perception)
cogil_test(teaching_test SOURCES test/teach_test.cpp DEPS cogil::teaching)
