// `cogil listen` and the spoken dialogue on the real binary: espeak-ng speaks, PocketSphinx
// listens, a real SQLite library learns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/test/cli_run.h"
#include "speech/resample.h"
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
  // Its one-word neighbour "... to the right" is the runner-up, unless not looked for.
  EXPECT_FALSE(j["runner_up"].is_null()) << j;
  const CliRun quick = run_cogil("listen " + (dir / "left.wav") + " --json --no-runner-up");
  ASSERT_EQ(quick.status, 0) << quick.err;
  const json q = json::parse(quick.out);
  EXPECT_EQ(q["parsed"], j["parsed"]);
  EXPECT_TRUE(q["runner_up"].is_null()) << q;
  EXPECT_EQ(q["confirm"], false);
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

// Three commands on stdin as one raw 16 kHz stream with silence between: three JSON lines, in
// order. The same stream behind a WAV header (its data size unknown, as arecord writes it).
TEST(ListenCli, AStreamOnStdinGivesOneLinePerCommandInOrder) {
  TempDir dir("listen_stream");
  const char* said[] = {"push the box to the right", "release the toy", "reach the ball"};
  std::vector<std::int16_t> stream(8000, 0);
  for (const char* text : said) {
    speak(text, dir / "s.wav", {"en-us+klatt", 150, 35});
    Audio a = read_wav(dir / "s.wav");
    a.samples = resample(a.samples, a.sample_rate, 16000);
    stream.insert(stream.end(), a.samples.begin(), a.samples.end());
    stream.resize(stream.size() + 16000, 0);
  }
  std::string raw;
  for (std::int16_t v : stream) raw += {static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)};
  write_file(dir / "stream.raw", raw);
  write_wav(dir / "stream.wav", {stream, 16000});
  for (const char* input : {"stream.raw", "stream.wav"}) {
    const CliRun r = run_with_input("listen - --json", dir / input);
    ASSERT_EQ(r.status, 0) << input << ": " << r.err;
    std::istringstream lines(r.out);
    std::vector<json> results;
    for (std::string line; std::getline(lines, line);) results.push_back(json::parse(line));
    ASSERT_EQ(results.size(), std::size(said)) << input << ": " << r.out;
    for (std::size_t i = 0; i < results.size(); ++i) {
      EXPECT_EQ(results[i]["text"], said[i]) << input;
      EXPECT_EQ(results[i]["understood"], true) << input;
      EXPECT_LT(results[i]["start"].get<double>(), results[i]["end"].get<double>());
      if (i) {
        EXPECT_GT(results[i]["start"].get<double>(), results[i - 1]["end"].get<double>());
      }
    }
  }
}

TEST(ListenCli, BadStreamsAndCalibrationSetsExitWithStatusTwoAndOneLine) {
  TempDir dir("listen_stream_bad");
  write_file(dir / "text.txt", "push the box to the right\n");
  std::string noise;
  for (int i = 0; i < 16000; ++i) noise += {static_cast<char>(i * 37), static_cast<char>(i % 7)};
  write_file(dir / "noise.raw", noise);
  std::filesystem::create_directories(dir / "nokey");
  write_wav(dir / "nokey/take1.wav", {std::vector<std::int16_t>(16000, 0), 16000});
  std::filesystem::create_directories(dir / "empty");
  const std::pair<std::string, std::string> cases[] = {
      {"listen -", dir / "text.txt"},
      {"listen - --rate 1000", dir / "noise.raw"},
      {"listen - --rate 400000", dir / "noise.raw"},
      {"listen --calibrate " + (dir / "nokey"), dir / "text.txt"},
      {"listen --calibrate " + (dir / "empty"), dir / "text.txt"}};
  for (const auto& [args, input] : cases) {
    const CliRun r = run_with_input(args, input);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "nokey/speaker.json"));
}

// A calibration folder: each sentence spoken by `voice` into a file named after it
// ("grasp_the_toy.wav").
void record_named(const std::string& folder, const Voice& voice,
                  const std::vector<std::string>& sentences) {
  std::filesystem::create_directories(folder);
  for (const std::string& text : sentences) {
    std::string name = text;
    std::replace(name.begin(), name.end(), ' ', '_');
    speak(text, folder + "/" + name + ".wav", voice);
  }
}

// Calibration from file names writes a profile that listen then reads; a profile whose
// confirm_margin is wide makes the dialogue ask back before it acts, and "yes" acts.
TEST(ListenCli, CalibrationWritesAProfileThatListenAndTheDialogueUse) {
  TempDir dir("listen_calibrate");
  const Voice me{"en-us+f3", 150, 60};
  record_named(dir / "me", me,
               {"push the box to the right", "grasp the toy", "reach the ball", "release the box",
                "i am ready"});
  const CliRun cal = run_cogil("listen --calibrate " + (dir / "me") + " --json");
  ASSERT_EQ(cal.status, 0) << cal.err;
  const json profile = json::parse(cal.out);
  EXPECT_EQ(profile["sentences"].size(), 5u);
  EXPECT_GE(profile["max_normalized_gap"].get<double>(), 0.9);
  ASSERT_TRUE(std::filesystem::exists(dir / "me/speaker.json"));
  speak("push the box to the left", dir / "left.wav", me);
  const CliRun heard = run_cogil("listen " + (dir / "left.wav") + " --speaker " +
                                 (dir / "me/speaker.json") + " --json");
  ASSERT_EQ(heard.status, 0) << heard.err;
  EXPECT_EQ(json::parse(heard.out)["parsed"]["goal"], "pushing left") << heard.out;
  // The profile says whether the accent variants were heard; without them (the profile's
  // "accents": false, or --no-accents) the command is still understood.
  EXPECT_EQ(profile["accents"], true);
  json plain = profile;
  plain["accents"] = false;
  write_file(dir / "plain.json", plain.dump());
  for (const std::string& args :
       {"listen " + (dir / "left.wav") + " --speaker " + (dir / "plain.json") + " --json",
        "listen " + (dir / "left.wav") + " --no-accents --no-runner-up --json"}) {
    const CliRun r = run_cogil(args);
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_EQ(json::parse(r.out)["parsed"]["goal"], "pushing left") << args << ": " << r.out;
  }
  plain["accents"] = "yes";
  write_file(dir / "bad_accents.json", plain.dump());
  const CliRun no_bool =
      run_cogil("listen " + (dir / "left.wav") + " --speaker " + (dir / "bad_accents.json"));
  EXPECT_EQ(no_bool.status, 2) << no_bool.err;
  EXPECT_EQ(std::count(no_bool.err.begin(), no_bool.err.end(), '\n'), 1) << no_bool.err;
  EXPECT_NE(no_bool.err.find("accents"), std::string::npos) << no_bool.err;

  json wide = profile;
  wide["confirm_margin"] = 1e6;
  write_file(dir / "ask.json", wide.dump());
  const std::string db = table4_library(dir);
  speak("push the box to the right", dir / "right.wav", {"en-us+klatt", 150, 35});
  write_file(dir / "script.txt", dir / "right.wav" + "\nyes\n");
  const CliRun talk =
      run_with_input("dialogue --library " + db + " --speaker " + (dir / "ask.json") + " --json",
                     dir / "script.txt");
  ASSERT_EQ(talk.status, 0) << talk.err;
  const json turns = json::parse(talk.out)["turns"];
  ASSERT_EQ(turns.size(), 2u) << talk.out;
  EXPECT_EQ(turns[0]["robot"], "Did you say \"push the box to the right\"?") << turns[0];
  EXPECT_FALSE(turns[0]["runner_up"].get<std::string>().empty());
  EXPECT_NE(turns[1]["robot"].get<std::string>().find("pushing right"), std::string::npos)
      << turns[1];
  EXPECT_NE(turns[1]["robot"], "I did not ask anything.");
  const CliRun bad =
      run_cogil("listen " + (dir / "left.wav") + " --speaker " + (dir / "script.txt"));
  EXPECT_EQ(bad.status, 2) << bad.err;
}

// The calibration voices' shift of the model's means is on by default; --no-shift (also with
// --no-accents) decodes with the model as it is, and so does a profile without "shift" (written
// before the shift) or with "shift": false, while "shift": true keeps it.
TEST(ListenCli, NoShiftDecodesWithTheModelAsItIs) {
  TempDir dir("listen_shift");
  speak("push the box to the left", dir / "left.wav", {"en-us", 150, 50});
  const auto grammar_score = [&](const std::string& flags) {
    const CliRun r = run_cogil("listen " + (dir / "left.wav") + " --no-runner-up --json" + flags);
    EXPECT_EQ(r.status, 0) << flags << ": " << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["parsed"]["goal"], "pushing left") << flags << ": " << r.out;
    return j["scores"]["grammar"].get<double>();
  };
  const double shifted = grammar_score(""), raw = grammar_score(" --no-shift");
  EXPECT_NE(shifted, raw);
  EXPECT_NE(grammar_score(" --no-accents"), grammar_score(" --no-accents --no-shift"));
  json profile = {{"max_normalized_gap", 0.9}, {"confirm_margin", 8.0}};
  write_file(dir / "old.json", profile.dump());
  profile["shift"] = false;
  write_file(dir / "off.json", profile.dump());
  profile["shift"] = true;
  write_file(dir / "on.json", profile.dump());
  EXPECT_EQ(grammar_score(" --speaker " + (dir / "old.json")), raw);
  EXPECT_EQ(grammar_score(" --speaker " + (dir / "off.json")), raw);
  EXPECT_EQ(grammar_score(" --speaker " + (dir / "on.json")), shifted);
  EXPECT_EQ(grammar_score(" --speaker " + (dir / "on.json") + " --no-shift"), raw);
}

// Calibration with --adapt stores the speaker's MLLR transform in the profile; listen and the
// dialogue load the adapted model from it. A profile whose transform is not one, and --adapt
// without --calibrate, are bad input.
TEST(ListenCli, AdaptedCalibrationStoresATransformThatListenAndTheDialogueLoad) {
  TempDir dir("listen_adapt");
  const Voice me{"en-us+m3", 200, 45};
  record_named(dir / "me", me,
               {"push the box to the right", "grasp the toy", "reach the ball", "release the box",
                "shake the box while avoid obstacles"});
  const CliRun cal = run_cogil("listen --calibrate " + (dir / "me") + " --adapt --json");
  ASSERT_EQ(cal.status, 0) << cal.err;
  const json profile = json::parse(cal.out);
  ASSERT_TRUE(profile.contains("mllr")) << cal.out;
  EXPECT_EQ(profile["mllr"].get<std::string>().rfind("1\n3\n13\n", 0), 0u) << profile["mllr"];
  speak("push the box to the left", dir / "left.wav", me);
  const CliRun heard = run_cogil("listen " + (dir / "left.wav") + " --speaker " +
                                 (dir / "me/speaker.json") + " --json");
  ASSERT_EQ(heard.status, 0) << heard.err;
  EXPECT_EQ(json::parse(heard.out)["parsed"]["goal"], "pushing left") << heard.out;
  const std::string db = table4_library(dir);
  write_file(dir / "script.txt", dir / "left.wav" + "\n");
  const CliRun talk = run_with_input(
      "dialogue --library " + db + " --speaker " + (dir / "me/speaker.json") + " --json",
      dir / "script.txt");
  ASSERT_EQ(talk.status, 0) << talk.err;
  const json turns = json::parse(talk.out)["turns"];
  ASSERT_EQ(turns.size(), 1u) << talk.out;
  EXPECT_NE(turns[0]["robot"].get<std::string>().find("pushing left"), std::string::npos)
      << turns[0];

  json bad = profile;
  bad["mllr"] = "1\n3\n13\n1 2 3\n";
  write_file(dir / "bad.json", bad.dump());
  for (const std::string& args :
       {"listen " + (dir / "left.wav") + " --speaker " + (dir / "bad.json"),
        "listen " + (dir / "left.wav") + " --adapt",
        "listen " + (dir / "left.wav") + " --adapt-full"}) {
    const CliRun r = run_cogil(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  const CliRun r = run_cogil("listen " + (dir / "left.wav") + " --speaker " + (dir / "bad.json"));
  EXPECT_NE(r.err.find("mllr"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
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
