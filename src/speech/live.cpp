#include "speech/live.h"

#include <algorithm>
#include <chrono>

namespace cogil {

void listen_live(AudioStream& stream, Recognizer& recognizer, const ListenOptions& options,
                 const VadOptions& vad, const std::function<void(const LiveResult&)>& on_result) {
  Segmenter segmenter(stream.sample_rate(), vad);
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, stream.sample_rate() / 100));
  std::vector<std::int16_t> samples;
  samples.reserve(chunk);
  const auto answer = [&](const Utterance& u) {
    const auto start = std::chrono::steady_clock::now();
    LiveResult live{understand(recognizer, u.audio, options), u.start_s, u.end_s, u.closed_s, 0};
    live.understand_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    on_result(live);
  };
  for (bool more = true; more;) {
    samples.clear();
    more = stream.read(chunk, samples);
    for (const Utterance& u : segmenter.feed(samples)) answer(u);
  }
  if (auto u = segmenter.finish()) answer(*u);
}

Json to_json(const LiveResult& live) {
  Json j = to_json(live.result);
  j["start"] = live.start_s;
  j["end"] = live.end_s;
  return j;
}

}  // namespace cogil
