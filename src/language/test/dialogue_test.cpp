#include <gtest/gtest.h>

#include "language/command.h"
#include "language/dialogue.h"

namespace cogil {
namespace {

TEST(DialogueCue, EveryCueSentenceParsesBackToItself) {
  const std::vector<std::string> all = cue_sentences();
  EXPECT_EQ(all.size(), ordinal_words().size() + 3);
  for (const std::string& s : all) {
    const auto cue = parse_dialogue_cue(s);
    ASSERT_TRUE(cue) << s;
    EXPECT_EQ(cue_sentence(*cue), s);
  }
}

TEST(DialogueCue, AppendixESentencesAsTypedByAPerson) {
  const auto third = parse_dialogue_cue("That\xE2\x80\x99s the third demonstration.");
  ASSERT_TRUE(third);
  EXPECT_EQ(third->kind, CueKind::demonstration);
  EXPECT_EQ(third->ordinal, 3);
  EXPECT_EQ(parse_dialogue_cue("this is the first demonstration")->ordinal, 1);
  EXPECT_EQ(parse_dialogue_cue("I am ready!")->kind, CueKind::ready);
  EXPECT_EQ(parse_dialogue_cue("Stop   recording")->kind, CueKind::stop_recording);
  EXPECT_EQ(parse_dialogue_cue("That is the end of the demonstrations")->kind,
            CueKind::end_of_demonstrations);
}

TEST(DialogueCue, OtherSentencesAreNoCue) {
  for (const char* s :
       {"", "that's the demonstration", "that's the seventeenth demonstration", "i am not ready",
        "stop", "push the box to the right", "that's the end of the demonstration"})
    EXPECT_FALSE(parse_dialogue_cue(s)) << s;
}

TEST(DialogueCue, NoCueIsAlsoACommandOfTheGrammar) {
  for (const std::string& s : cue_sentences()) EXPECT_ANY_THROW(parse_command(s)) << s;
}

}  // namespace
}  // namespace cogil
