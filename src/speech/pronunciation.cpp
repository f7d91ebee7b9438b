#include "speech/pronunciation.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <unordered_set>

namespace cogil {

std::vector<std::string> apply_accent_rule(AccentRule rule, std::string_view spelling,
                                           const std::vector<std::string>& phones) {
  static const std::unordered_set<std::string> vowels = {
      "AA", "AE", "AH", "AO", "AW", "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW"};
  std::vector<std::string> out = phones;
  for (std::size_t i = 0; i < phones.size(); ++i) {
    if (rule == AccentRule::lot && phones[i] == "AA" &&
        spelling.find('o') != std::string_view::npos)
      out[i] = "AO";
    if (rule == AccentRule::bath && phones[i] == "AE" && i + 1 < phones.size() &&
        (phones[i + 1] == "S" || phones[i + 1] == "F" || phones[i + 1] == "TH") &&
        (i + 2 == phones.size() || !vowels.count(phones[i + 2])))
      out[i] = "AA";
  }
  return out;
}

std::vector<std::vector<std::string>> accent_variants(std::string_view spelling,
                                                      const std::vector<std::string>& phones) {
  std::vector<std::vector<std::string>> all = {phones};
  for (AccentRule rule : kAccentRules) {
    const std::size_t before = all.size();
    for (std::size_t i = 0; i < before; ++i) {
      std::vector<std::string> v = apply_accent_rule(rule, spelling, all[i]);
      if (std::find(all.begin(), all.end(), v) == all.end()) all.push_back(std::move(v));
    }
  }
  return all;
}

std::string_view dictionary_word(std::string_view entry) {
  const auto paren = entry.find('(');
  return paren == 0 || paren == std::string_view::npos ? entry : entry.substr(0, paren);
}

std::string grammar_dictionary(const std::string& dictionary, const std::vector<std::string>& words,
                               bool accents) {
  struct Word {
    std::string lines;  // its own, as the dictionary has them
    std::vector<std::vector<std::string>> pronunciations;
    int last = 0;  // the highest entry number: "word(3)" is 3, "word" 1
  };
  const std::unordered_set<std::string_view> wanted(words.begin(), words.end());
  std::vector<std::string> order;
  std::map<std::string, Word> found;
  std::string_view rest = dictionary;
  while (!rest.empty()) {
    const std::string_view line = rest.substr(0, rest.find('\n'));
    rest.remove_prefix(std::min(line.size() + 1, rest.size()));
    const std::string_view entry = line.substr(0, line.find_first_of(" \t"));
    const std::string_view word = dictionary_word(entry);
    if (entry.empty() || !wanted.count(word)) continue;
    Word& w = found[std::string(word)];
    if (w.pronunciations.empty()) order.emplace_back(word);
    ((w.lines += line) += '\n');
    const int number = entry.size() > word.size() ? std::atoi(entry.data() + word.size() + 1) : 1;
    w.last = std::max(w.last, number);
    std::vector<std::string> phones;
    std::istringstream fields{std::string(line.substr(entry.size()))};
    for (std::string p; fields >> p;) phones.push_back(p);
    w.pronunciations.push_back(std::move(phones));
  }
  std::string text;
  for (const std::string& word : order) {
    Word& w = found[word];
    text += w.lines;
    const std::size_t own = w.pronunciations.size();
    for (std::size_t i = 0; accents && i < own; ++i)
      for (std::vector<std::string>& v : accent_variants(word, w.pronunciations[i])) {
        if (std::find(w.pronunciations.begin(), w.pronunciations.end(), v) !=
            w.pronunciations.end())
          continue;
        text += word + "(" + std::to_string(++w.last) + ")";
        for (const std::string& p : v) (text += ' ') += p;
        text += '\n';
        w.pronunciations.push_back(std::move(v));
      }
  }
  return text;
}

}  // namespace cogil
