// fuzz: URDF text (robot/robot_model.h parse_robot_model). Bad input must be an InputError;
// anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "robot/robot_model.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parse_robot_model(fuzz::text_of(data, size), "fuzz.urdf");
  } catch (const InputError&) {
  }
  return 0;
}
