// fuzz: the camera file (perception/camera.h read_camera). Bad input must be an InputError;
// anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "perception/camera.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, ".json");
  try {
    (void)read_camera(path);
  } catch (const InputError&) {
  }
  return 0;
}
