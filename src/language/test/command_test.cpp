#include <gtest/gtest.h>

#include "core/error.h"
#include "language/command.h"
#include "language/grammar.h"

namespace cogil {
namespace {

TEST(Command, PushTheBoxToTheRight) {
  const Command c = parse_command("Push the box to the right");
  EXPECT_FALSE(c.learning);
  EXPECT_EQ(c.form, "55");
  EXPECT_EQ(c.goal, "pushing right");
  EXPECT_EQ(c.verb, "push");
  EXPECT_EQ(c.object, "box");
  EXPECT_EQ(c.direction, Direction::right);
  EXPECT_TRUE(c.subgoals.empty());
}

TEST(Command, PoliteFormAndSubordinatedGoals) {
  const Command c = parse_command(
      "Could you push the box to the left while avoiding obstacles and keeping "
      "similar dynamics?");
  EXPECT_EQ(c.form, "57");
  EXPECT_EQ(c.goal, "pushing left");
  ASSERT_EQ(c.subgoals.size(), 2u);
  EXPECT_EQ(c.subgoals[0].verb, "avoid");
  EXPECT_EQ(c.subgoals[0].parameter, "obstacles");
  EXPECT_EQ(c.subgoals[0].relation, "");
  EXPECT_EQ(c.subgoals[1].verb, "keep");
  EXPECT_EQ(c.subgoals[1].relation, "&");
  EXPECT_TRUE(c.wants("avoid", "obstacles"));
}

TEST(Command, PlayYoYoNeedsTheYoYoMotion) {
  for (const char* text : {"play yo-yo", "Play the yoyo", "play the yo yo"}) {
    const Command c = parse_command(text);
    EXPECT_EQ(c.goal, "yo-yo motion") << text;
    EXPECT_EQ(c.object, "yo-yo") << text;
  }
}

TEST(Command, LearningCommandOfAppendixE) {
  const Command c = parse_command("I will show you how to use the reaching the object behavior");
  EXPECT_TRUE(c.learning);
  EXPECT_EQ(c.goal, "reaching");
  EXPECT_EQ(c.object, "object");
  const Command push = parse_command("learn pushing the box to the right");
  EXPECT_EQ(push.form, "59");
  EXPECT_EQ(push.goal, "pushing right");
}

TEST(Command, GraspIsTheSeedsGraps) {
  EXPECT_EQ(parse_command("grasp the ball").goal, "grasping");
}

TEST(Command, ErrorNamesTheWordAndWhatWouldFit) {
  try {
    parse_command("push the box to the up");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("word 4: 'to'"), std::string::npos) << m;
    EXPECT_NE(m.find("to the right"), std::string::npos) << m;
    EXPECT_NE(m.find("while"), std::string::npos) << m;
  }
  try {
    parse_command("jump the box");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("word 1"), std::string::npos) << m;
    EXPECT_NE(m.find("'jump'"), std::string::npos) << m;
    EXPECT_NE(m.find("push"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_command("push"), InputError);
  EXPECT_THROW(parse_command(""), InputError);
  EXPECT_THROW(parse_command("push the box while avoiding"), InputError);
}

// Every sentence the grammar generates parses back to the parts it was built from.
TEST(Command, EveryGeneratedSentenceParsesBackToItsParts) {
  const auto sentences = generate_sentences();
  ASSERT_GT(sentences.size(), 1000u);
  std::size_t learning = 0;
  for (const Sentence& s : sentences) {
    const Command c = parse_command(s.text);
    ASSERT_EQ(c.learning, s.parts.learning) << s.text;
    ASSERT_EQ(c.goal, s.parts.goal) << s.text;
    ASSERT_EQ(c.verb, s.parts.verb) << s.text;
    ASSERT_EQ(c.object, s.parts.object) << s.text;
    ASSERT_EQ(c.direction, s.parts.direction) << s.text;
    ASSERT_EQ(c.subgoals.size(), s.parts.subgoals.size()) << s.text;
    for (std::size_t i = 0; i < c.subgoals.size(); ++i) {
      ASSERT_EQ(c.subgoals[i].verb, s.parts.subgoals[i].verb) << s.text;
      ASSERT_EQ(c.subgoals[i].parameter, s.parts.subgoals[i].parameter) << s.text;
      ASSERT_EQ(c.subgoals[i].relation, s.parts.subgoals[i].relation) << s.text;
    }
    learning += c.learning;
  }
  EXPECT_GT(learning, 0u);
}

TEST(Grammar, TokenizeNormalizesYoYoAndPunctuation) {
  EXPECT_EQ(tokenize("Play, the Yo Yo!"), (std::vector<std::string>{"play", "the", "yo-yo"}));
  EXPECT_EQ(tokenize("yoyo"), (std::vector<std::string>{"yo-yo"}));
}

}  // namespace
}  // namespace cogil
