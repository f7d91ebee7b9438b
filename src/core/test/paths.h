// Where the tests find the source tree and the build. The two paths are compiled into one file
// (paths.cpp), not into every test, so that a clone elsewhere reuses every other test object
// from the compiler cache.
#pragma once

#include <string>

namespace cogil::test {

const std::string& source_dir();
const std::string& binary_dir();

}  // namespace cogil::test
