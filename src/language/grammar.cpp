#include "language/grammar.h"

#include <cctype>
#include <map>

namespace cogil {
namespace {

std::vector<Phrase> same(std::initializer_list<const char*> words) {
  std::vector<Phrase> out;
  for (const char* w : words) out.push_back({w, w});
  return out;
}

}  // namespace

const char* to_string(Slot slot) {
  switch (slot) {
    case Slot::polite:
      return "polite opening";
    case Slot::verb1:
      return "verb";
    case Slot::object:
      return "object";
    case Slot::direction:
      return "direction";
    case Slot::while_:
      return "while";
    case Slot::verb2:
      return "subordinated verb";
    case Slot::parameter3:
      return "subordinated parameter";
    case Slot::conjunct:
      return "and/or";
    case Slot::learn:
      return "learning opening";
    case Slot::behavior:
      return "behavior";
    case Slot::behavior_word:
      return "'behavior'";
  }
  return "?";
}

const std::vector<Phrase>& phrases(Slot slot) {
  // eq 60, with "grasp" for the seed's "graps".
  static const std::vector<Phrase> verb1 =
      same({"reach", "push", "move", "lift", "drop", "wave", "shake", "play", "release", "grasp"});
  static const std::vector<Phrase> verb2 = {
      {"avoid", "avoid"}, {"avoiding", "avoid"}, {"keep", "keep"}, {"keeping", "keep"}};
  // eq 62, plus Experiment 2's yo-yo, Appendix E's "the object", and the text's "cube".
  static const std::vector<Phrase> object = {{"the box", "box"},       {"the ball", "ball"},
                                             {"the toy", "toy"},       {"the yo-yo", "yo-yo"},
                                             {"the object", "object"}, {"the cube", "cube"}};
  static const std::vector<Phrase> direction = {{"to the left", "left"},
                                                {"to the right", "right"},
                                                {"forward", "forward"},
                                                {"backward", "backward"}};
  static const std::vector<Phrase> parameter3 = {{"obstacles", "obstacles"},
                                                 {"the obstacle", "obstacles"},
                                                 {"dynamics", "dynamics"},
                                                 {"similar dynamics", "dynamics"}};
  static const std::vector<Phrase> polite = {
      {"could you", ""}, {"can you", ""}, {"would you", ""}, {"please", ""}};
  static const std::vector<Phrase> while_ = same({"while"});
  static const std::vector<Phrase> conjunct = {{"and", "&"}, {"or", "|"}};
  static const std::vector<Phrase> learn = {
      {"learn", ""}, {"i will show you how to use", ""}, {"i will show you", ""}};
  static const std::vector<Phrase> behavior =
      same({"reaching", "pushing left", "pushing right", "pushing forward", "pushing backward",
            "pushing", "moving", "lifting", "dropping", "waving", "shaking", "playing", "releasing",
            "grasping", "yo-yo motion"});
  static const std::vector<Phrase> behavior_word = same({"behavior"});
  switch (slot) {
    case Slot::polite:
      return polite;
    case Slot::verb1:
      return verb1;
    case Slot::object:
      return object;
    case Slot::direction:
      return direction;
    case Slot::while_:
      return while_;
    case Slot::verb2:
      return verb2;
    case Slot::parameter3:
      return parameter3;
    case Slot::conjunct:
      return conjunct;
    case Slot::learn:
      return learn;
    case Slot::behavior:
      return behavior;
    case Slot::behavior_word:
      return behavior_word;
  }
  return verb1;
}

const std::vector<Form>& forms() {
  using S = Slot;
  static const std::vector<Form> all = {
      {"54", {{S::polite, true}, {S::verb1}, {S::object}}, false},
      {"55", {{S::polite, true}, {S::verb1}, {S::object}, {S::direction}}, false},
      {"56",
       {{S::polite, true},
        {S::verb1},
        {S::object},
        {S::while_},
        {S::verb2},
        {S::parameter3},
        {S::conjunct, true}},
       false},
      {"57",
       {{S::polite, true},
        {S::verb1},
        {S::object},
        {S::direction},
        {S::while_},
        {S::verb2},
        {S::parameter3},
        {S::conjunct, true}},
       false},
      {"58", {{S::learn}, {S::behavior}, {S::object, true}, {S::behavior_word, true}}, true},
      {"59",
       {{S::learn}, {S::behavior}, {S::object}, {S::direction}, {S::behavior_word, true}},
       true},
  };
  return all;
}

std::string behavior_for(const std::string& verb, const std::string& object,
                         const std::string& direction) {
  static const std::map<std::string, std::string> gerund = {
      {"reach", "reaching"},    {"push", "pushing"},  {"move", "moving"},   {"lift", "lifting"},
      {"drop", "dropping"},     {"wave", "waving"},   {"shake", "shaking"}, {"play", "playing"},
      {"release", "releasing"}, {"grasp", "grasping"}};
  if (verb == "play" && object == "yo-yo") return "yo-yo motion";
  if (verb == "push" && !direction.empty()) return "pushing " + direction;
  const auto it = gerund.find(verb);
  return it == gerund.end() ? verb : it->second;
}

std::vector<std::string> tokenize(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(word);
    word.clear();
  };
  for (char c : text) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '\'') {
      word += static_cast<char>(std::tolower(u));
    } else if (c == '-' && !word.empty()) {
      word += c;
    } else {
      flush();
    }
  }
  flush();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i] == "yoyo") {
      out.push_back("yo-yo");
    } else if (words[i] == "yo" && i + 1 < words.size() && words[i + 1] == "yo") {
      out.push_back("yo-yo");
      ++i;
    } else {
      out.push_back(words[i]);
    }
  }
  return out;
}

}  // namespace cogil
