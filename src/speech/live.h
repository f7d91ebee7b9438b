// speech: listening to a live stream (CONTRACT.md's `cogil listen -`): utterances cut out by
// voice activity detection, each understood as soon as it ends.
#pragma once

#include <functional>

#include "speech/listen.h"
#include "speech/segmenter.h"
#include "speech/stream.h"

namespace cogil {

struct LiveResult {
  ListenResult result;
  double start_s = 0, end_s = 0;  // the utterance's loud part, in stream time
  double closed_s = 0;            // when the detector decided it had ended (end_s + end_ms)
  double understand_ms = 0;       // wall time from the end's detection to the result
};

// Reads `stream` 10 ms at a time until it ends and calls `on_result` once per utterance, in
// order, as each ends. Each utterance is understood from the moment its speaker has paused for
// VadOptions::tail_ms, on a thread of its own while reading goes on; the result is given when the
// detector is sure of the end (end_ms), or dropped if the speaker goes on. Memory stays within
// the segmenter's bound however long the stream is.
void listen_live(AudioStream& stream, Recognizer& recognizer, const ListenOptions& options,
                 const VadOptions& vad, const std::function<void(const LiveResult&)>& on_result);

// The result line of `cogil listen -`: to_json(result) plus "start", "end" (s).
Json to_json(const LiveResult& live);

}  // namespace cogil
