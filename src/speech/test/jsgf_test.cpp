#include <gtest/gtest.h>

#include <algorithm>

#include "language/command.h"
#include "language/grammar.h"
#include "speech/jsgf.h"
#include "speech/listen.h"
#include "speech/recognizer.h"
#include "speech/speaker.h"

// The speech headers must not bring in sphinxbase (its int64 clashes with OpenCV's).
#ifdef _LIBUTIL_PRIM_TYPE_H_
#error "a speech header includes sphinxbase/prim_type.h"
#endif

namespace cogil {
namespace {

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

TEST(Jsgf, EveryGrammarWordIsInThePronunciationDictionary) {
  const auto missing = missing_words(default_model_dir() + "/cmudict-en-us.dict", grammar_words());
  ASSERT_TRUE(missing.empty()) << "cmudict-en-us.dict lacks: " << join(missing)
                               << " (add a spelling to speech/jsgf.cpp's kSpellings)";
}

TEST(Jsgf, EveryLexiconPhraseIsInTheGrammarInDictionarySpelling) {
  const std::string jsgf = command_jsgf();
  for (int s = 0; s <= static_cast<int>(Slot::behavior_word); ++s)
    for (const Phrase& p : phrases(static_cast<Slot>(s))) {
      std::string spelled = p.spoken;
      if (const auto at = spelled.find("yo-yo"); at != std::string::npos)
        spelled.replace(at, 5, "yoyo");
      EXPECT_NE(jsgf.find(spelled), std::string::npos) << p.spoken;
    }
  EXPECT_EQ(jsgf.find("yo-yo"), std::string::npos);
  EXPECT_NE(jsgf.find("public <utterance> = <command> | <cue> | <answer>;"), std::string::npos);
  for (const Form& f : forms()) EXPECT_NE(jsgf.find("<form" + f.equation + ">"), std::string::npos);
}

TEST(Jsgf, GrammarWordsAreTheWordsOfTheGeneratedSentences) {
  std::vector<std::string> words = grammar_words();
  std::sort(words.begin(), words.end());
  for (const Sentence& s : generate_sentences())
    for (const std::string& w : tokenize(s.text))
      EXPECT_TRUE(std::binary_search(words.begin(), words.end(), dictionary_spelling(w)))
          << w << " in \"" << s.text << "\"";
}

TEST(Jsgf, DecodedSpellingParsesAsWritten) {
  EXPECT_EQ(dictionary_spelling("yo-yo"), "yoyo");
  EXPECT_EQ(written_spelling("yoyo"), "yo-yo");
  EXPECT_EQ(written_text("play the yoyo while keeping similar dynamics"),
            "play the yo-yo while keeping similar dynamics");
  const Command c = parse_command(written_text("play the yoyo"));
  EXPECT_EQ(c.goal, "yo-yo motion");
  EXPECT_EQ(c.object, "yo-yo");
}

TEST(Jsgf, PocketSphinxAcceptsTheGrammar) {
  EXPECT_NO_THROW(Recognizer{});
  RecognizerOptions broken;
  broken.jsgf = "#JSGF V1.0;\ngrammar x;\npublic <a> = (;\n";
  EXPECT_THROW(Recognizer{broken}, std::runtime_error);
  RecognizerOptions nowhere;
  nowhere.model_dir = "/nonexistent";
  EXPECT_THROW(Recognizer{nowhere}, std::runtime_error);
}

}  // namespace
}  // namespace cogil
