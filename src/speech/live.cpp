#include "speech/live.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <optional>

namespace cogil {

namespace {

// An utterance being understood ahead of its end: on a thread of its own, while the detector
// waits to be sure the speaker has finished.
struct Ahead {
  std::future<ListenResult> result;
  double start_s = 0, end_s = 0;
  std::size_t samples = 0;
  bool is_for(const Utterance& u) const {
    return u.start_s == start_s && u.end_s == end_s && u.audio.samples.size() == samples;
  }
};

}  // namespace

void listen_live(AudioStream& stream, Recognizer& recognizer, const ListenOptions& options,
                 const VadOptions& vad, const std::function<void(const LiveResult&)>& on_result) {
  Segmenter segmenter(stream.sample_rate(), vad);
  const std::size_t chunk = static_cast<std::size_t>(std::max(1, stream.sample_rate() / 100));
  std::vector<std::int16_t> samples;
  samples.reserve(chunk);
  std::optional<Ahead> ahead;
  const auto settle = [&ahead] {  // the recogniser is free again (a stale result is dropped)
    if (ahead && ahead->result.valid()) ahead->result.wait();
    ahead.reset();
  };
  const auto answer = [&](const Utterance& u) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<ListenResult> result;
    if (ahead && ahead->is_for(u)) result = ahead->result.get();
    settle();
    if (!result) result = understand(recognizer, u.audio, options);
    LiveResult live{std::move(*result), u.start_s, u.end_s, u.closed_s, 0};
    live.understand_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    on_result(live);
  };
  const auto look_ahead = [&](Utterance u) {
    settle();
    Ahead a{{}, u.start_s, u.end_s, u.audio.samples.size()};
    a.result = std::async(std::launch::async, [&recognizer, &options, audio = std::move(u.audio)] {
      return understand(recognizer, audio, options);
    });
    ahead = std::move(a);
  };
  for (bool more = true; more;) {
    samples.clear();
    more = stream.read(chunk, samples);
    for (const Utterance& u : segmenter.feed(samples)) answer(u);
    if (auto u = segmenter.tentative()) look_ahead(std::move(*u));
  }
  if (auto u = segmenter.finish()) answer(*u);
  settle();
}

Json to_json(const LiveResult& live) {
  Json j = to_json(live.result);
  j["start"] = live.start_s;
  j["end"] = live.end_s;
  return j;
}

}  // namespace cogil
