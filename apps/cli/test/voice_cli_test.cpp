// `cogil listen` and the spoken dialogue on the real binary: espeak-ng speaks, PocketSphinx
// listens, a real SQLite library learns.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/test/cli_run.h"
#include "speech/speaker.h"
#include "speech/wav.h"

namespace cogil::test {
namespace {

using nlohmann::json;

TEST(ListenCli, UnderstandsASpokenCommand) {
  TempDir dir("listen");
  speak("could you push the box to the left", dir / "left.wav", {"en-us", 150, 50});
  const CliRun r = run_cogil("listen " + (dir / "left.wav") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["understood"], true);
  EXPECT_EQ(j["parsed"]["goal"], "pushing left");
  EXPECT_EQ(j["parsed"]["direction"], "left");
  EXPECT_EQ(j["parsed"]["object"], "box");
  const CliRun text = run_cogil("listen " + (dir / "left.wav"));
  EXPECT_NE(text.out.find("pushing left"), std::string::npos) << text.out;
}

TEST(ListenCli, SilenceAndOffTaskSpeechAreNotUnderstood) {
  TempDir dir("listen_no");
  write_wav(dir / "silence.wav", {std::vector<std::int16_t>(16000 * 2, 0), 16000});
  speak("what a lovely day it is today", dir / "chat.wav");
  for (const char* file : {"silence.wav", "chat.wav"}) {
    const CliRun r = run_cogil("listen " + (dir / file) + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["understood"], false) << file << ": " << j;
    EXPECT_TRUE(j["parsed"].is_null()) << file;
    EXPECT_FALSE(j["reason"].get<std::string>().empty()) << file;
  }
}

TEST(ListenCli, BadFilesExitWithStatusTwoAndOneLineNamingTheFile) {
  TempDir dir("listen_bad");
  write_file(dir / "text.wav", "this is not a WAV file at all\n");
  write_file(dir / "empty.wav", "");
  // Ten minutes of 16 kHz audio: over the utterance limit (speech/wav.h), said so at once.
  write_wav(dir / "long.wav", {std::vector<std::int16_t>(16000 * 600, 0), 16000});
  for (const char* file : {"text.wav", "empty.wav", "long.wav", "missing.wav"}) {
    const CliRun r = run_cogil("listen " + (dir / file));
    EXPECT_EQ(r.status, 2) << file << ": " << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

// Appendix E by voice: the teacher's sentences are WAV files, the demonstrations are files, the
// robot answers in WAV files of its own.
TEST(DialogueCli, LearnsFromASpokenDialogueAndSpeaksItsAnswers) {
  TempDir dir("voice_dialogue");
  const std::string db = dir / "lib.db";
  int n = 0;
  auto said = [&](const std::string& text) {
    const std::string wav = dir / ("said" + std::to_string(++n) + ".wav");
    speak(text, wav, {"en-us", 150, 50});
    return wav + "\n";
  };
  std::string script = said("I will show you how to use the reaching the object behavior");
  const char* ordinals[] = {"first", "second", "third"};
  for (int i = 0; i < 3; ++i)
    script += said(std::string("that's the ") + ordinals[i] + " demonstration") +
              said("I am ready") + demos("reaching_coaching/0" + std::to_string(i + 1) + ".json") +
              "\n" + said("stop recording");
  script += said("that's the end of the demonstrations") + said("push the box to the right");
  write_file(dir / "script.txt", script);
  const CliRun r = run_with_input(
      "dialogue --library " + db + " --speak " + (dir / "answers") + " --json", dir / "script.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["learned"].size(), 1u) << j["turns"].dump(1);
  EXPECT_EQ(j["learned"][0]["behavior"], "reaching");
  EXPECT_EQ(j["learned"][0]["demonstrations"], 3);
  const json& turns = j["turns"];
  ASSERT_EQ(turns.size(), 1 + 3 * 4 + 2u);
  EXPECT_EQ(
      turns[0]["heard"].get<std::string>().rfind("i will show you how to use the reaching", 0), 0u)
      << turns[0];
  EXPECT_NE(turns.back()["robot"].get<std::string>().find("pushing right"), std::string::npos)
      << turns.back();
  for (const json& t : turns) {
    const std::string wav = t["spoken"];
    ASSERT_TRUE(std::filesystem::exists(wav)) << wav;
    EXPECT_GT(read_wav(wav).samples.size(), 4000u) << wav;  // a spoken sentence, not silence
  }
}

}  // namespace
}  // namespace cogil::test
