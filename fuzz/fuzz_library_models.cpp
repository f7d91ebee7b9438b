// fuzz: a library record's stored models (memory/behavior.h parse_learned_models). Bad input must
// be an InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "memory/behavior.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)parse_learned_models(fuzz::text_of(data, size), "fuzz");
  } catch (const InputError&) {
  }
  return 0;
}
