// fuzz: a CSV demonstration (learning/csv.h) with the JSON beside it. Bad input must be an
// InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "learning/csv.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Json meta = Json::parse(R"({"behavior": "reaching", "teacher": "t1", "arm": "right",
      "source": "observation", "target": {"name": "box", "start": [40, -40, -46],
      "end": [40, -40, -46], "size": [18, 18, 12]}, "obstacles": []})");
  try {
    (void)parse_demonstration_csv(fuzz::text_of(data, size), "fuzz.csv", meta, "fuzz.json");
  } catch (const InputError&) {
  }
  return 0;
}
