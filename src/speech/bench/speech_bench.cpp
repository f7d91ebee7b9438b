// Time to understand one spoken command (both recogniser passes, the checks and the parse).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "speech/listen.h"
#include "speech/live.h"
#include "speech/resample.h"
#include "speech/speaker.h"
#include "speech/wav.h"

namespace cogil {
namespace {

Audio spoken(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "cogil_speech_bench.wav";
  speak(text, path.string(), {"en-us+klatt", 150, 35});
  Audio audio = read_utterance(path.string());
  std::filesystem::remove(path);
  return audio;
}

void understand_command(benchmark::State& state, const std::string& text) {
  Recognizer recognizer;
  const Audio audio = spoken(text);
  for (auto _ : state) {
    ListenResult r = understand(recognizer, audio);
    if (!r.understood()) state.SkipWithError(("not understood: " + r.reason).c_str());
    benchmark::DoNotOptimize(r);
  }
  state.counters["audio_s"] = audio.seconds();
}

void BM_UnderstandCommand(benchmark::State& state) {
  understand_command(state, "push the box to the right");  // CONTRACT.md's example, 1.7 s
}
BENCHMARK(BM_UnderstandCommand)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_UnderstandLongCommand(benchmark::State& state) {
  understand_command(state,
                     "could you push the box to the right while avoiding obstacles and "
                     "keeping similar dynamics");
}
BENCHMARK(BM_UnderstandLongCommand)->Unit(benchmark::kMillisecond)->UseRealTime();

// Off-task speech that no sentence of the grammar survives: the grammar pass, the wide-beam retry
// and the phone loop all run.
void BM_RejectOffTaskSpeech(benchmark::State& state) {
  Recognizer recognizer;
  const Audio audio = spoken("turn on the lights in the kitchen");
  for (auto _ : state) {
    ListenResult r = understand(recognizer, audio);
    if (r.understood()) state.SkipWithError(("understood as " + r.text).c_str());
    benchmark::DoNotOptimize(r);
  }
  state.counters["audio_s"] = audio.seconds();
}
BENCHMARK(BM_RejectOffTaskSpeech)->Unit(benchmark::kMillisecond)->UseRealTime();

std::string stream_of(const Audio& command, double silence_s) {
  std::vector<std::int16_t> s(static_cast<std::size_t>(0.5 * kRecognizerRate), 0);
  s.insert(s.end(), command.samples.begin(), command.samples.end());
  s.resize(s.size() + static_cast<std::size_t>(silence_s * kRecognizerRate), 0);
  std::string bytes;
  for (std::int16_t v : s) bytes += {static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)};
  return bytes;
}

// The delay from a command's end on a live stream to its result: the silence the detector
// waits for (VadOptions::end_ms, in stream time) plus the wall time of understanding it once
// the end is detected. The iteration time reported is that delay (goal: under 300 ms). Argument:
// 1 looks for the runner-up ("did you say"), 0 does not (`listen --no-runner-up`).
void BM_LiveResultDelay(benchmark::State& state) {
  Recognizer recognizer;
  ListenOptions options;
  options.runner_up = state.range(0) != 0;
  const std::string bytes = stream_of(spoken("push the box to the right"), 1.0);
  double waited_ms = 0, understand_ms = 0;
  for (auto _ : state) {
    std::istringstream in(bytes);
    AudioStream stream(in, "bench");
    double delay_s = 0;
    listen_live(stream, recognizer, options, {}, [&](const LiveResult& r) {
      if (!r.result.understood())
        state.SkipWithError(("not understood: " + r.result.reason).c_str());
      waited_ms = 1000 * (r.closed_s - r.end_s);
      understand_ms = r.understand_ms;
      delay_s = r.closed_s - r.end_s + r.understand_ms / 1000;
    });
    state.SetIterationTime(delay_s);
  }
  state.counters["end_wait_ms"] = waited_ms;
  state.counters["understand_ms"] = understand_ms;
}
BENCHMARK(BM_LiveResultDelay)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(10);

// The detector alone over a minute of audio (an hour is 60 times this).
void BM_SegmenterMinute(benchmark::State& state) {
  std::vector<std::int16_t> minute(60 * kRecognizerRate);
  for (std::size_t i = 0; i < minute.size(); ++i)
    minute[i] = static_cast<std::int16_t>((i / 16000) % 6 < 1 ? (i * 7919) % 8000 - 4000
                                                              : (i * 31) % 41 - 20);
  for (auto _ : state) {
    Segmenter segmenter(kRecognizerRate);
    benchmark::DoNotOptimize(segmenter.feed(minute));
  }
}
BENCHMARK(BM_SegmenterMinute)->Unit(benchmark::kMillisecond);

void BM_Resample22050To16000(benchmark::State& state) {  // 3 s of audio
  std::vector<std::int16_t> in(22050 * 3);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<std::int16_t>((i * 7919) % 20000);
  for (auto _ : state) benchmark::DoNotOptimize(resample(in, 22050, 16000));
}
BENCHMARK(BM_Resample22050To16000)->Unit(benchmark::kMillisecond);

void BM_RecognizerStartup(benchmark::State& state) {
  for (auto _ : state) {
    Recognizer recognizer;
    benchmark::DoNotOptimize(recognizer);
  }
}
BENCHMARK(BM_RecognizerStartup)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();

}  // namespace
}  // namespace cogil
