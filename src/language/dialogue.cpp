#include "language/dialogue.h"

#include <cctype>

namespace cogil {
namespace {

// Lower case, curly apostrophes straightened, everything but letters, digits, ' and - a space.
std::string normalized(const std::string& text) {
  std::string in = text, out;
  for (std::size_t p; (p = in.find("\xE2\x80\x99")) != std::string::npos;) in.replace(p, 3, "'");
  for (char c : in) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'' || c == '-') {
      out += static_cast<char>(std::tolower(u));
    } else if (!out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

// "that is the x" and "this is the x" -> "that's the x".
std::string contracted(std::string s) {
  for (const char* opening : {"that is the ", "this is the "})
    if (s.rfind(opening, 0) == 0) return "that's the " + s.substr(std::string(opening).size());
  return s;
}

}  // namespace

const char* to_string(CueKind kind) {
  switch (kind) {
    case CueKind::demonstration:
      return "demonstration";
    case CueKind::ready:
      return "ready";
    case CueKind::stop_recording:
      return "stop_recording";
    case CueKind::end_of_demonstrations:
      return "end_of_demonstrations";
  }
  return "?";
}

const std::vector<std::string>& ordinal_words() {
  static const std::vector<std::string> words = {
      "first",      "second",     "third",     "fourth",   "fifth",    "sixth",
      "seventh",    "eighth",     "ninth",     "tenth",    "eleventh", "twelfth",
      "thirteenth", "fourteenth", "fifteenth", "sixteenth"};
  return words;
}

std::string cue_sentence(const DialogueCue& cue) {
  switch (cue.kind) {
    case CueKind::demonstration:
      return "that's the " + ordinal_words().at(static_cast<std::size_t>(cue.ordinal - 1)) +
             " demonstration";
    case CueKind::ready:
      return "i am ready";
    case CueKind::stop_recording:
      return "stop recording";
    case CueKind::end_of_demonstrations:
      return "that's the end of the demonstrations";
  }
  return "";
}

std::vector<std::string> cue_sentences() {
  std::vector<std::string> all;
  for (int i = 1; i <= static_cast<int>(ordinal_words().size()); ++i)
    all.push_back(cue_sentence({CueKind::demonstration, i}));
  for (CueKind k : {CueKind::ready, CueKind::stop_recording, CueKind::end_of_demonstrations})
    all.push_back(cue_sentence({k, 0}));
  return all;
}

std::optional<DialogueCue> parse_dialogue_cue(const std::string& text) {
  const std::string s = contracted(normalized(text));
  for (int i = 1; i <= static_cast<int>(ordinal_words().size()); ++i)
    if (s == cue_sentence({CueKind::demonstration, i}))
      return DialogueCue{CueKind::demonstration, i};
  for (CueKind k : {CueKind::ready, CueKind::stop_recording, CueKind::end_of_demonstrations})
    if (s == cue_sentence({k, 0})) return DialogueCue{k, 0};
  return std::nullopt;
}

}  // namespace cogil
