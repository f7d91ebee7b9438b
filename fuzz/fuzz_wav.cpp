// fuzz: WAV audio (speech/wav.h read_wav and read_utterance, which resamples). Bad input must be an
// InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "speech/wav.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = fuzz::write_input(data, size, ".wav");
  try {
    (void)read_utterance(path);
  } catch (const InputError&) {
  }
  return 0;
}
