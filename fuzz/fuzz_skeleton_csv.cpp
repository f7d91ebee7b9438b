// fuzz: a Kinect skeleton CSV stream (perception/skeleton.h read_kinect_csv). Bad input must be an
// InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "perception/skeleton.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, ".csv");
  try {
    (void)read_kinect_csv(path, {});
  } catch (const InputError&) {
  }
  return 0;
}
