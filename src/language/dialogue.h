// language: the teacher's cues of Appendix E's learning dialogue ("That's the first
// demonstration", "I am ready", "Stop recording", "That's the end of the demonstrations"),
// the sentences besides eqs 52-53 that the robot must understand, typed or spoken.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace cogil {

enum class CueKind { demonstration, ready, stop_recording, end_of_demonstrations };
const char* to_string(CueKind kind);

struct DialogueCue {
  CueKind kind = CueKind::ready;
  int ordinal = 0;  // demonstration: 1 for "first" ... 16 for "sixteenth"
};

// "first" ... "sixteenth": Appendix E counts the demonstrations; 16 is Experiment 1A's set.
const std::vector<std::string>& ordinal_words();

// Case and punctuation do not matter, nor "that is" for "that's" or "this is the".
std::optional<DialogueCue> parse_dialogue_cue(const std::string& text);

// The words of a cue as typed: "that's the third demonstration".
std::string cue_sentence(const DialogueCue& cue);

// Every cue sentence in its canonical (spoken) form, for the speech grammar and the tests.
std::vector<std::string> cue_sentences();

}  // namespace cogil
