// Time to understand one spoken command (both recogniser passes, the checks and the parse).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "speech/listen.h"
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
