// teaching: the dialogue as lines of text (cogil dialogue, the demo): a line naming a demonstration
// file (a path ending in .json or .csv, or any existing file) is read and shown to the dialogue;
// any other line is a sentence.
#pragma once

#include <filesystem>
#include <string>

#include "teaching/dialogue.h"

namespace cogil {

inline std::string trimmed(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r");
  const auto e = line.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : line.substr(b, e - b + 1);
}

inline bool names_file(const std::string& line) {
  auto ends = [&](const std::string& e) {
    return line.size() > e.size() && line.compare(line.size() - e.size(), e.size(), e) == 0;
  };
  return ends(".json") || ends(".csv") || std::filesystem::is_regular_file(line);
}

inline std::string dialogue_turn(Dialogue& dialogue, const std::string& raw) {
  const std::string line = trimmed(raw);
  if (!names_file(line)) return dialogue.reply(line);
  if (!dialogue.recording()) return dialogue.reply(Unexpected{});
  try {  // the teacher's file: what cannot be read is answered, as a person would
    return dialogue.reply(read_demonstration_file(line));
  } catch (const InputError& e) {
    return dialogue.reply(Unexpected{e.what()});
  }
}

}  // namespace cogil
