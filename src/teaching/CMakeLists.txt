# Teaching: generalize, fit and store a behavior; Appendix E's learning dialogue.
cogil_module(teaching SOURCES teach.cpp dialogue.cpp DEPS cogil::learning cogil::executive)
