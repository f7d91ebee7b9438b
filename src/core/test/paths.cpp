#include "core/test/paths.h"

namespace cogil::test {

const std::string& source_dir() {
  static const std::string dir = COGIL_SOURCE_DIR;
  return dir;
}

const std::string& binary_dir() {
  static const std::string dir = COGIL_BINARY_DIR;
  return dir;
}

}  // namespace cogil::test
