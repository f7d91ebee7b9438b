// Spoken commands synthesized by espeak-ng: every sentence form in four voices, clean and in
// room noise, must be understood; off-task speech and silence must not be.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>

#include "core/error.h"
#include "language/grammar.h"
#include "speech/listen.h"
#include "test_set.h"

namespace cogil {
namespace {

using namespace speech_test;

struct Case {
  std::string text;
  std::optional<Command> expected;  // none: must be rejected
  std::string voice;
  bool noisy = false;
  std::string path;
  ListenResult result;
};

// Synthesizes (once) and decodes every case on two threads, one recogniser each. Without the
// runner-up, which these tests do not look at (generalize_test does).
void decode_all(std::vector<Case>& cases) {
  parallel_for(cases.size(), 2, [&](std::size_t i, int) {
    if (!cases[i].path.empty()) return;
    for (const Voice& v : test_voices())
      if (v.name == cases[i].voice) cases[i].path = spoken_wav(cases[i].text, v, cases[i].noisy);
  });
  std::vector<Recognizer> recognizers(2);
  parallel_for(cases.size(), 2, [&](std::size_t i, int thread) {
    ListenOptions options;
    options.runner_up = false;
    cases[i].result = understand(recognizers[thread], read_utterance(cases[i].path), options);
  });
}

std::vector<Case> spoken(const std::vector<std::pair<std::string, std::optional<Command>>>& what) {
  std::vector<Case> cases;
  for (const auto& [text, expected] : what)
    for (const Voice& v : test_voices())
      for (bool noisy : {false, true}) cases.push_back({text, expected, v.name, noisy, "", {}});
  return cases;
}

bool same_parse(const Command& got, const Command& want) {
  return got.goal == want.goal && got.object == want.object && got.direction == want.direction;
}

void print_timing(const std::vector<Case>& cases) {
  std::vector<double> ms;
  for (const Case& c : cases)
    if (c.result.decoding.decode_ms > 0) ms.push_back(c.result.decoding.decode_ms);
  if (ms.empty()) return;
  std::sort(ms.begin(), ms.end());
  std::printf("decode time (both passes): median %.0f ms, 90th percentile %.0f ms\n",
              ms[ms.size() / 2], ms[ms.size() * 9 / 10]);
}

TEST(Listen, UnderstandsEverySentenceFormInFourVoicesCleanAndInRoomNoise) {
  std::vector<std::pair<std::string, std::optional<Command>>> what;
  std::map<std::string, int> per_form;
  for (const Sentence& s : covering_sentences()) {
    what.emplace_back(s.text, s.parts);
    ++per_form[s.parts.form];
  }
  for (const Form& f : forms()) EXPECT_GT(per_form[f.equation], 0) << "form " << f.equation;
  std::vector<Case> cases = spoken(what);
  decode_all(cases);
  int right = 0;
  std::vector<double> gaps;
  for (const Case& c : cases) {
    const ListenResult& r = c.result;
    if (r.command && same_parse(*r.command, *c.expected)) {
      ++right;
    } else {
      std::printf("missed: %s %s \"%s\" heard as \"%s\" (%s; gap %.2f) %s\n", c.voice.c_str(),
                  c.noisy ? "noisy" : "clean", c.text.c_str(), r.text.c_str(),
                  r.understood() ? "wrong parse" : r.reason.c_str(), r.decoding.gap_per_frame(),
                  c.path.c_str());
    }
    if (!r.decoding.words.empty()) gaps.push_back(r.decoding.gap_per_frame());
  }
  std::sort(gaps.begin(), gaps.end());
  const double accuracy = static_cast<double>(right) / static_cast<double>(cases.size());
  std::printf("sentence accuracy %d/%zu = %.1f %%; gap per frame median %.2f, max %.2f nats\n",
              right, cases.size(), 100 * accuracy, gaps[gaps.size() / 2], gaps.back());
  print_timing(cases);
  EXPECT_GE(accuracy, 0.98);
}

// Appendix E's cues: the learning command itself is a form of the grammar (eq 53); these are
// the teacher's other sentences.
// The dialogue only counts with the ordinal ("Show me the fifth demonstration"); what it acts on
// is the kind of cue, so that must be right as often as a command, the ordinal nearly as often
// ("fifth" and "sixth", "fifteenth" and "sixteenth" sound alike in noise).
TEST(Listen, UnderstandsTheCuesOfTheLearningDialogue) {
  std::vector<std::pair<std::string, std::optional<Command>>> what;
  for (const std::string& s : cue_sentences()) what.emplace_back(s, std::nullopt);
  std::vector<Case> cases = spoken(what);
  decode_all(cases);
  int kind_right = 0, ordinal_right = 0;
  for (const Case& c : cases) {
    const auto want = parse_dialogue_cue(c.text);
    const ListenResult& r = c.result;
    const bool kind = r.cue && r.cue->kind == want->kind;
    kind_right += kind;
    ordinal_right += kind && r.cue->ordinal == want->ordinal;
    if (!kind || r.cue->ordinal != want->ordinal)
      std::printf("missed cue: %s %s \"%s\" heard as \"%s\" (%s)\n", c.voice.c_str(),
                  c.noisy ? "noisy" : "clean", c.text.c_str(), r.text.c_str(),
                  r.understood() ? "wrong" : r.reason.c_str());
  }
  const double n = static_cast<double>(cases.size());
  std::printf("cue kind %d/%zu = %.1f %%, with its ordinal %d/%zu = %.1f %%\n", kind_right,
              cases.size(), 100 * kind_right / n, ordinal_right, cases.size(),
              100 * ordinal_right / n);
  EXPECT_GE(kind_right / n, 0.98);
  EXPECT_GE(ordinal_right / n, 0.90);
}

TEST(Listen, RejectsOffTaskSpeech) {
  std::vector<std::pair<std::string, std::optional<Command>>> what;
  for (const std::string& s : off_task_sentences()) what.emplace_back(s, std::nullopt);
  std::vector<Case> cases = spoken(what);
  decode_all(cases);
  int rejected = 0;
  std::map<Rejection, int> why;
  double smallest_gap = 1e9;  // among those the grammar could fit
  for (const Case& c : cases) {
    if (!c.result.decoding.words.empty())
      smallest_gap = std::min(smallest_gap, c.result.decoding.gap_per_frame());
    if (!c.result.understood()) {
      ++rejected;
      ++why[c.result.rejection];
    } else {
      std::printf("accepted off-task: %s %s \"%s\" as \"%s\" (gap %.2f)\n", c.voice.c_str(),
                  c.noisy ? "noisy" : "clean", c.text.c_str(), c.result.text.c_str(),
                  c.result.decoding.gap_per_frame());
    }
  }
  const double rate = static_cast<double>(rejected) / static_cast<double>(cases.size());
  std::printf("off-task rejected %d/%zu = %.1f %% (", rejected, cases.size(), 100 * rate);
  for (const auto& [reason, n] : why) std::printf(" %s: %d", to_string(reason), n);
  std::printf(" ); smallest gap per frame %.2f nats\n", smallest_gap);
  print_timing(cases);
  EXPECT_GE(rate, 0.90);
}

// Voices the thresholds were not set on (espeak-ng's default voices and variants): measured, with
// a floor that catches a regression, not the test set's 98 %.
TEST(Listen, OtherVoicesAreMostlyUnderstoodAndOffTaskSpeechStillRejected) {
  const std::vector<Voice> voices = {
      {"en-us", 175, 50}, {"en-gb", 160, 50}, {"en-us+f3", 150, 60}, {"en-us+m3", 170, 45}};
  const char* commands[] = {"push the box to the right",
                            "could you push the box to the left",
                            "play the yo-yo",
                            "push the box forward while avoiding obstacles",
                            "reach the object",
                            "push the cube backward",
                            "release the box",
                            "i will show you how to use the reaching the object behavior",
                            "wave the toy",
                            "that is the third demonstration"};
  const char* off_task[] = {"what time is it", "please pass me the salt", "how are you doing",
                            "bring me a cup of coffee", "good morning robot"};
  std::vector<std::string> paths(voices.size() * (std::size(commands) + std::size(off_task)));
  parallel_for(paths.size(), 2, [&](std::size_t i, int) {
    const std::size_t per_voice = std::size(commands) + std::size(off_task);
    const std::size_t k = i % per_voice;
    const char* text = k < std::size(commands) ? commands[k] : off_task[k - std::size(commands)];
    paths[i] = spoken_wav(text, voices[i / per_voice], false);
  });
  Recognizer recognizer;
  int understood = 0, accepted = 0, n_commands = 0, n_off = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const std::size_t k = i % (std::size(commands) + std::size(off_task));
    const ListenResult r = understand(recognizer, read_utterance(paths[i]));
    if (k < std::size(commands)) {
      ++n_commands;
      const auto want_cue = parse_dialogue_cue(commands[k]);
      understood += want_cue ? (r.cue && r.cue->kind == want_cue->kind)
                             : (r.command && same_parse(*r.command, parse_command(commands[k])));
    } else {
      ++n_off;
      accepted += r.understood();
    }
  }
  std::printf("other voices: %d of %d commands understood, %d of %d off-task accepted\n",
              understood, n_commands, accepted, n_off);
  EXPECT_GE(understood, n_commands * 6 / 10);
  EXPECT_LE(accepted, n_off / 10);
}

TEST(Listen, RejectsSilenceAndNoise) {
  Recognizer recognizer;
  int rejected = 0;
  const auto paths = silence_wavs();
  for (const std::string& path : paths) {
    const ListenResult r = understand(recognizer, read_utterance(path));
    if (!r.understood()) ++rejected;
    EXPECT_FALSE(r.understood()) << path << " heard as \"" << r.text << "\"";
    EXPECT_FALSE(r.reason.empty()) << path;
    std::printf("%s: %s (loudest %.0f dBFS, floor %.0f dBFS)\n", path.c_str(),
                to_string(r.rejection), r.levels.loudest_dbfs, r.levels.floor_dbfs);
  }
  std::printf("silence and noise rejected %d/%zu\n", rejected, paths.size());
}

// A long sentence in a voice unlike the model's loses its only path through the grammar at the
// usual beams; the retry with wider beams finds it, and without the retry it is lost. Scored
// with PocketSphinx's default four Gaussians a codebook: with the recogniser's sixteen the first
// pass keeps this sentence's path.
TEST(Listen, TheWideBeamRetryFindsALongSentenceTheFirstPassLost) {
  const std::string text =
      "can you push the ball while avoiding the obstacle or keep similar dynamics";
  const Audio audio = read_utterance(spoken_wav(text, {"en-us", 175, 50}, false));
  RecognizerOptions coarse;
  coarse.top_gaussians = kChoiceTopGaussians;
  RecognizerOptions first_pass_only = coarse;
  first_pass_only.retry_widening = 1;
  Recognizer no_retry(first_pass_only);
  ASSERT_TRUE(no_retry.decode(audio.samples).hypothesis.empty())
      << "the first pass no longer loses this sentence: the test needs a harder one";
  Recognizer with_retry(coarse);
  const ListenResult r = understand(with_retry, audio);
  ASSERT_TRUE(r.understood()) << r.reason;
  const Command want = parse_command(text);
  EXPECT_TRUE(same_parse(*r.command, want)) << "heard \"" << r.text << "\"";
}

TEST(Listen, ARecogniserScoresAtLeastOneGaussianACodebook) {
  RecognizerOptions none;
  none.top_gaussians = 0;
  try {
    Recognizer recognizer(none);
    ADD_FAILURE() << "a recogniser scoring no Gaussians was made";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("top_gaussians 0"), std::string::npos) << e.what();
  }
}

TEST(Listen, ListensToAFileAndReportsJson) {
  const std::string path = spoken_wav("push the box to the right", test_voices()[0], false);
  const ListenResult r = listen(path);  // 22050 Hz: resampled on reading
  ASSERT_TRUE(r.understood()) << r.reason;
  EXPECT_EQ(r.text, "push the box to the right");
  EXPECT_EQ(r.command->goal, "pushing right");
  const Json j = to_json(r);
  EXPECT_EQ(j["text"], "push the box to the right");
  EXPECT_EQ(j["parsed"]["goal"], "pushing right");
  EXPECT_EQ(j["understood"], true);
  EXPECT_TRUE(j["scores"].contains("gap_per_frame"));
  const ListenResult yoyo = listen(spoken_wav("play the yo-yo", test_voices()[1], true));
  ASSERT_TRUE(yoyo.understood()) << yoyo.reason;
  EXPECT_EQ(yoyo.text, "play the yo-yo");
  EXPECT_EQ(yoyo.command->goal, "yo-yo motion");
  EXPECT_THROW(listen(scratch_dir() + "/no-such-file.wav"), InputError);
  const Json silent = to_json(listen(silence_wavs().front()));
  EXPECT_EQ(silent["understood"], false);
  EXPECT_TRUE(silent["parsed"].is_null());
  EXPECT_EQ(silent["rejection"], "silence");
}

}  // namespace
}  // namespace cogil
