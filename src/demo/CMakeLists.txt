# The guided demonstration (cogil demo): the whole flow, narrated.
cogil_module(demo SOURCES guided_demo.cpp
             DEPS cogil::experiments cogil::speech cogil::perception)
