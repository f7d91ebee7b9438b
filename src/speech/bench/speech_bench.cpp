// Decoding time of one spoken command (both passes: grammar and phone loop), and its parts.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "language/command.h"
#include "speech/listen.h"
#include "speech/resample.h"
#include "speech/speaker.h"
#include "speech/wav.h"

namespace cogil {
namespace {

// "push the box to the right while avoiding obstacles" (about 2.5 s), synthesized once.
const Audio& utterance() {
  static const Audio audio = [] {
    const std::string path =
        (std::filesystem::temp_directory_path() / "cogil_speech_bench.wav").string();
    speak("push the box to the right while avoiding obstacles", path, {"en-us+klatt", 150, 35});
    Audio a = read_utterance(path);
    std::filesystem::remove(path);
    return a;
  }();
  return audio;
}

RecognizerOptions options() { RecognizerOptions o; if (const char* x = std::getenv("XARGS")) { std::istringstream in(x); for (std::string w; in >> w;) o.extra_args.push_back(w); } return o; }
void BM_Understand(benchmark::State& state) {
  Recognizer recognizer(options());
  const Audio& audio = utterance();
  for (auto _ : state) {
    ListenResult r = understand(recognizer, audio);
    if (!r.understood()) state.SkipWithError(("not understood: " + r.reason).c_str());
    benchmark::DoNotOptimize(r);
  }
  state.counters["audio_s"] = audio.seconds();
}
BENCHMARK(BM_Understand)->Unit(benchmark::kMillisecond);

void BM_Resample22050To16000(benchmark::State& state) {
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
BENCHMARK(BM_RecognizerStartup)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace cogil
