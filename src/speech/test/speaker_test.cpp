#include <gtest/gtest.h>

#include "speech/speaker.h"
#include "speech/wav.h"
#include "test_set.h"

namespace cogil {
namespace {

TEST(Speaker, SpeaksTheRobotsAnswerIntoAWavFile) {
  const std::string path = speech_test::scratch_dir() + "/answer.wav";
  speak("I cannot push the box to the right: the obstacle is in the way.", path);
  const Audio a = read_wav(path);
  EXPECT_EQ(a.sample_rate, 22050);
  EXPECT_GT(a.seconds(), 2.0);
  EXPECT_TRUE(std::any_of(a.samples.begin(), a.samples.end(), [](auto s) { return s > 1000; }));
}

TEST(Speaker, TextIsNeverReadAsOptions) {
  const std::string path = speech_test::scratch_dir() + "/dash.wav";
  speak("--help -v", path);  // spoken, not interpreted
  EXPECT_GT(read_wav(path).seconds(), 0.2);
}

TEST(Speaker, AnUnknownVoiceIsAnError) {
  EXPECT_THROW(speak("hello", speech_test::scratch_dir() + "/x.wav", {"zz-nosuch", 160, 50}),
               std::runtime_error);
}

TEST(Speaker, RunProgramReportsExitStatus) {
  EXPECT_EQ(run_program({"true"}), 0);
  EXPECT_EQ(run_program({"sh", "-c", "exit 3"}), 3);
  EXPECT_EQ(run_program({"sh", "-c", "cat >/dev/null"}, std::string(1 << 20, 'x')), 0);  // > a pipe
  EXPECT_EQ(run_program({"no-such-program-cogil"}), -1);
}

}  // namespace
}  // namespace cogil
