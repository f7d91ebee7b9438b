// fuzz: the JSON robot description naming a URDF beside it (robot/robot_model.h). Bad input must be
// an InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "robot/robot_model.h"

using namespace cogil;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fuzz::copy_beside(COGIL_SOURCE_DIR "/data/robot/isac.urdf");
  fuzz::copy_beside(COGIL_SOURCE_DIR "/data/robot/dual_ur5e.urdf");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, ".json");
  try {
    (void)read_robot_description(path);
  } catch (const InputError&) {
  }
  return 0;
}
