// Test support: a test program that links heap_counter.cpp counts every operator new of the whole
// program, so a test can check that a hot path allocates nothing.
#pragma once

namespace cogil::test {

// Allocations through operator new (any form) since the program started.
long heap_allocations();

}  // namespace cogil::test
