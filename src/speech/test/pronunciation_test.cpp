// Accent variants of the grammar's pronunciations (pronunciation.h): each rule's rewrite, the
// variants' closure, and the dictionary that keeps every entry of CMUdict under its own name.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/read_file.h"
#include "speech/jsgf.h"
#include "speech/pronunciation.h"
#include "speech/recognizer.h"

namespace cogil {
namespace {

using Phones = std::vector<std::string>;

Phones phones(const std::string& text) {
  std::istringstream in(text);
  Phones out;
  for (std::string p; in >> p;) out.push_back(p);
  return out;
}

bool has_variant(const std::string& word, const std::string& from, const std::string& to) {
  const auto all = accent_variants(word, phones(from));
  return std::find(all.begin(), all.end(), phones(to)) != all.end();
}

TEST(Pronunciation, EachRuleRewritesOnlyWhereItApplies) {
  EXPECT_EQ(apply_accent_rule(AccentRule::lot, "box", phones("B AA K S")), phones("B AO K S"));
  EXPECT_EQ(apply_accent_rule(AccentRule::lot, "calm", phones("K AA M")), phones("K AA M"));
  EXPECT_EQ(apply_accent_rule(AccentRule::bath, "grasp", phones("G R AE S P")),
            phones("G R AA S P"));
  EXPECT_EQ(apply_accent_rule(AccentRule::bath, "class", phones("K L AE S")), phones("K L AA S"));
  EXPECT_EQ(apply_accent_rule(AccentRule::bath, "that", phones("DH AE T")), phones("DH AE T"));
  EXPECT_EQ(apply_accent_rule(AccentRule::bath, "passing", phones("P AE S IH NG")),
            phones("P AE S IH NG"));  // a vowel after the S: TRAP in every accent
}

TEST(Pronunciation, VariantsStartWithTheWordsOwnAndHoldNoRepeat) {
  for (const char* text : {"F AO R W ER D", "DH AH", "G R AE S P IH NG", "AA B S T AH K AH L",
                           "B AO L", "K AA S AE S T AA F"}) {
    const auto all = accent_variants("cost", phones(text));
    ASSERT_FALSE(all.empty());
    EXPECT_EQ(all.front(), phones(text));
    for (std::size_t i = 1; i < all.size(); ++i) {
      EXPECT_EQ(all[i].size(), all[0].size()) << text;  // the rules change phones, never add
      EXPECT_EQ(std::count(all.begin(), all.end(), all[i]), 1) << text;
    }
  }
  // Both rules where both apply: the word's own, each one's, and both together.
  EXPECT_EQ(accent_variants("cost", phones("K AA S AE S T AA F")).size(), 4u);
  EXPECT_TRUE(has_variant("grasping", "G R AE S P IH NG", "G R AA S P IH NG"));
  EXPECT_TRUE(has_variant("obstacle", "AA B S T AH K AH L", "AO B S T AH K AH L"));
  EXPECT_EQ(accent_variants("ball", phones("B AO L")).size(), 1u);  // nothing to rewrite
}

// The recogniser's dictionary: CMUdict's entries of the grammar's words exactly (the speaker
// calibration names entries such as "the(2)" that bw must find), the variants after them.
TEST(Pronunciation, TheGrammarDictionaryKeepsEveryEntryAndNumbersVariantsAfter) {
  const std::string cmudict = read_file_contents(default_model_dir() + "/cmudict-en-us.dict");
  const std::vector<std::string> words = grammar_words();
  const std::string plain = grammar_dictionary(cmudict, words, false);
  const std::string accents = grammar_dictionary(cmudict, words, true);
  std::istringstream in(plain);
  int own = 0;
  for (std::string line; std::getline(in, line); ++own)
    EXPECT_NE(accents.find(line + "\n"), std::string::npos) << line;
  EXPECT_GT(own, static_cast<int>(words.size()) - 1);
  EXPECT_NE(accents.find("box(2) B AO K S\n"), std::string::npos);
  EXPECT_NE(accents.find("grasp(2) G R AA S P\n"), std::string::npos);
  EXPECT_EQ(plain.find("box(2)"), std::string::npos);
  // drop(2) D R AO P is CMUdict's own: no third entry repeats it.
  EXPECT_NE(plain.find("drop(2) D R AO P\n"), std::string::npos);
  EXPECT_EQ(accents.find("drop(3) D R AO P\n"), std::string::npos);
  EXPECT_EQ(grammar_dictionary(cmudict, {"nosuchwordhere"}, true), "");
}

// Each word's own lines first and as written, then its variants numbered on from its highest
// entry without a gap (a dictionary may skip numbers).
TEST(Pronunciation, VariantsAreNumberedOnFromTheWordsHighestEntry) {
  const std::string dictionary =
      "block B L AA K\nbox B AA K S\nbox(3) B AA K S IH Z\ngrasp G R AE S P\n";
  EXPECT_EQ(grammar_dictionary(dictionary, {"box", "grasp"}, true),
            "box B AA K S\nbox(3) B AA K S IH Z\nbox(4) B AO K S\nbox(5) B AO K S IH Z\n"
            "grasp G R AE S P\ngrasp(2) G R AA S P\n");
  EXPECT_EQ(grammar_dictionary(dictionary, {"box"}, false), "box B AA K S\nbox(3) B AA K S IH Z\n");
  EXPECT_EQ(dictionary_word("the(2)"), "the");
  EXPECT_EQ(dictionary_word("(paren"), "(paren");
}

}  // namespace
}  // namespace cogil
