// fuzz: the command grammar and the dialogue's cues (language/command.h, dialogue.h). Bad input
// must be an InputError; anything else escaping is a finding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "language/command.h"
#include "language/dialogue.h"

using namespace cogil;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = fuzz::text_of(data, size);
  (void)try_parse_command(text);
  (void)parse_dialogue_cue(text);
  try {
    (void)to_json(parse_command(text));
  } catch (const InputError&) {
  }
  return 0;
}
