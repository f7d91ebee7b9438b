// Time to understand one spoken command (both recogniser passes, the checks and the parse).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>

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

// Raw 16 kHz audio handed out as a microphone would: each 10 ms no sooner than its time, counted
// from the first read (so a reader that keeps up sees the stream in real time).
class RealTimeStream : public std::streambuf {
 public:
  explicit RealTimeStream(std::string bytes) : bytes_(std::move(bytes)) {}
  std::chrono::steady_clock::time_point wall_time_of(double stream_s) const {
    return start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(stream_s));
  }

 protected:
  int_type underflow() override {
    if (at_ >= bytes_.size()) return traits_type::eof();
    const auto now = std::chrono::steady_clock::now();
    if (at_ == 0) start_ = now;
    const std::size_t n = std::min(kChunk, bytes_.size() - at_);
    std::this_thread::sleep_until(wall_time_of(static_cast<double>(at_ + n) / kBytesPerSecond));
    char* p = bytes_.data() + at_;
    setg(p, p, p + n);
    at_ += n;
    return traits_type::to_int_type(*p);
  }

 private:
  static constexpr std::size_t kBytesPerSecond = 2 * kRecognizerRate, kChunk = 320;
  std::string bytes_;
  std::size_t at_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// The delay from a command's end on a live stream to its result, on a stream that arrives in real
// time: the wall time from the moment the last loud 10 ms of the command arrived to the result
// (goal: under 300 ms). Understanding starts once the speaker has paused for VadOptions::tail_ms
// (50 ms) and the result is given when the detector is sure of the end (end_ms, 200 ms), so the
// delay is the larger of end_ms and tail_ms plus the time to understand. Arguments: runner-up 1
// looks for it ("did you say"), 0 does not (`listen --no-runner-up`); ahead 0 keeps the whole
// end_ms of silence in the utterance, so that understanding starts only when the end is sure.
void BM_LiveResultDelay(benchmark::State& state) {
  Recognizer recognizer;
  ListenOptions options;
  options.runner_up = state.range(0) != 0;
  VadOptions vad;
  if (state.range(1) == 0) vad.tail_ms = vad.end_ms;
  const std::string bytes = stream_of(spoken("push the box to the right"), 0.4);
  double understand_ms = 0;
  for (auto _ : state) {
    RealTimeStream paced(bytes);
    std::istream in(&paced);
    AudioStream stream(in, "bench");
    double delay_s = 0;
    listen_live(stream, recognizer, options, vad, [&](const LiveResult& r) {
      if (!r.result.understood())
        state.SkipWithError(("not understood: " + r.result.reason).c_str());
      delay_s = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                              paced.wall_time_of(r.end_s))
                    .count();
      understand_ms = r.understand_ms;
    });
    state.SetIterationTime(delay_s);
  }
  state.counters["after_end_detected_ms"] = understand_ms;
}
BENCHMARK(BM_LiveResultDelay)
    ->ArgNames({"runner_up", "ahead"})
    ->Args({1, 1})
    ->Args({0, 1})
    ->Args({1, 0})
    ->Args({0, 0})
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
