#include "speech/jsgf.h"

#include <algorithm>
#include <set>
#include <sstream>

#include "language/dialogue.h"
#include "language/grammar.h"

namespace cogil {
namespace {

// CMUdict writes the toy as one word.
constexpr std::pair<const char*, const char*> kSpellings[] = {{"yo-yo", "yoyo"}};

std::vector<std::string> split(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string spoken(const std::string& phrase) {
  std::string out;
  for (const std::string& w : split(phrase))
    out += (out.empty() ? "" : " ") + dictionary_spelling(w);
  return out;
}

std::string rule_name(Slot slot) {
  switch (slot) {
    case Slot::polite:
      return "polite";
    case Slot::verb1:
      return "verb1";
    case Slot::object:
      return "object";
    case Slot::direction:
      return "direction";
    case Slot::while_:
      return "while";
    case Slot::verb2:
      return "verb2";
    case Slot::parameter3:
      return "parameter3";
    case Slot::conjunct:
      return "conjunct";
    case Slot::learn:
      return "learn";
    case Slot::behavior:
      return "behavior";
    case Slot::behavior_word:
      return "behavior_word";
  }
  return "unknown";
}

// The parser skips articles; a speaker puts one before a behavior's name as before any noun
// (Appendix E: "I will show you how to use the reaching the object behavior"). Objects carry
// their article in the lexicon already.
bool takes_optional_article(Slot slot) {
  return slot == Slot::behavior;
}

std::vector<Slot> all_slots() {
  std::vector<Slot> slots;
  for (int s = 0; s <= static_cast<int>(Slot::behavior_word); ++s)
    slots.push_back(static_cast<Slot>(s));
  return slots;
}

}  // namespace

std::string dictionary_spelling(const std::string& word) {
  for (const auto& [written, dict] : kSpellings)
    if (word == written) return dict;
  return word;
}

std::string written_spelling(const std::string& word) {
  for (const auto& [written, dict] : kSpellings)
    if (word == dict) return written;
  return word;
}

std::string written_text(const std::string& hypothesis) {
  std::string out;
  for (const std::string& w : split(hypothesis))
    out += (out.empty() ? "" : " ") + written_spelling(w);
  return out;
}

std::string command_jsgf() {
  std::ostringstream g;
  g << "#JSGF V1.0;\ngrammar cogil;\n";
  for (Slot slot : all_slots()) {
    std::set<std::string> alternatives;  // several values may share one spoken form
    for (const Phrase& p : phrases(slot)) alternatives.insert(spoken(p.spoken));
    g << "<" << rule_name(slot) << "> =";
    const char* bar = " ";
    for (const std::string& a : alternatives) {
      g << bar << a;
      bar = " | ";
    }
    g << ";\n";
  }
  std::string command;
  for (const Form& form : forms()) {
    std::string body;
    for (const FormStep& step : form.steps) {
      // eq 52: each conjunct brings one more subordinated goal, any number of times.
      std::string item = step.slot == Slot::conjunct ? "(<conjunct> <verb2> <parameter3>)*"
                                                     : "<" + rule_name(step.slot) + ">";
      if (takes_optional_article(step.slot)) item = "[the] " + item;
      if (step.optional && step.slot != Slot::conjunct) item = "[" + item + "]";
      body += (body.empty() ? "" : " ") + item;
    }
    g << "<form" << form.equation << "> = " << body << ";\n";
    command += (command.empty() ? "" : " | ") + ("<form" + form.equation + ">");
  }
  g << "<command> = " << command << ";\n";
  // Appendix E's cues of the learning dialogue.
  g << "<ordinal> =";
  const char* bar = " ";
  for (const std::string& w : ordinal_words()) {
    g << bar << w;
    bar = " | ";
  }
  // parse_dialogue_cue() takes "that is" and "this is" for "that's"; a speaker says them too.
  g << ";\n<this_is> = that's | that is | this is;\n"
       "<cue> = <this_is> the <ordinal> demonstration | i am ready | stop recording"
       " | <this_is> the end of the demonstrations;\n";
  // The answer to the dialogue's "did you say ...?" (README "Speech").
  g << "<answer> = yes | no;\n";
  g << "public <utterance> = <command> | <cue> | <answer>;\n";
  return g.str();
}

std::vector<std::string> grammar_words() {
  std::set<std::string> seen;
  std::vector<std::string> words;
  for (Slot slot : all_slots()) {
    if (takes_optional_article(slot) && seen.insert("the").second) words.push_back("the");
    for (const Phrase& p : phrases(slot))
      for (const std::string& w : split(spoken(p.spoken)))
        if (seen.insert(w).second) words.push_back(w);
  }
  for (const std::string& sentence : cue_sentences())
    for (const std::string& w : split(sentence + " that is this yes no"))
      if (seen.insert(w).second) words.push_back(w);
  return words;
}

std::string dictionary_text(const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string w; in >> w;) {
    std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return std::tolower(c); });
    out += (out.empty() ? "" : " ") + dictionary_spelling(w);
  }
  return out;
}

}  // namespace cogil
