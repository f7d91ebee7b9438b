// fuzz: the wire packets (wire/packets.h): the first byte picks via-point or demonstration. Bad
// input must be an InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "wire/packets.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> packet(data + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      (void)wire::encode(wire::decode_via_points(packet));
    } else {
      (void)wire::to_demonstration(wire::decode_demonstration(packet), 0.1, "box",
                                   Vec3(18, 18, 12));
    }
  } catch (const InputError&) {
  }
  return 0;
}
