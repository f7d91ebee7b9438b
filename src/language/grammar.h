// language: the command lexicons (eqs 60-64) and grammars (eqs 54-59) as data, so the parser, the
// sentence generator and the speech grammar share one source of truth.
#pragma once

#include <string>
#include <vector>

namespace cogil {

// One way of saying a lexicon entry: `spoken` as a user writes it, `value` as the parser reports
// it.
struct Phrase {
  std::string spoken;
  std::string value;
};

enum class Slot {
  polite,         // "could you", "please" ... (optional, not in the seed's grammar)
  verb1,          // eq 60: the main goal's verb
  object,         // eq 62: Parameter 1
  direction,      // eq 63: Parameter 2
  while_,         // "while": subordinated goals follow (eq 52)
  verb2,          // eq 61
  parameter3,     // eq 64
  conjunct,       // "and" (&) / "or" (|) between subordinated goals
  learn,          // the learning command's opening (eq 53)
  behavior,       // a behavior's name in a learning command
  behavior_word,  // the trailing word "behavior" of Appendix E's sentence
};

const char* to_string(Slot slot);
const std::vector<Phrase>& phrases(Slot slot);

// The sentence forms: eqs 54-57 (generation) and 58-59 (learning). `optional` slots may be left
// out.
struct FormStep {
  Slot slot;
  bool optional = false;
};
struct Form {
  std::string equation;  // "54" ... "59"
  std::vector<FormStep> steps;
  bool learning = false;
};
const std::vector<Form>& forms();

// The verb's behavior (push + right -> "pushing right", play + yo-yo -> "yo-yo motion").
std::string behavior_for(const std::string& verb, const std::string& object,
                         const std::string& direction);

// Lower-case words with punctuation removed; "yo yo" and "yoyo" become "yo-yo".
std::vector<std::string> tokenize(const std::string& text);

}  // namespace cogil
