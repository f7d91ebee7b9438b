// speech: voice activity detection on a stream, cutting it into utterances as they end, in
// memory bounded by the longest utterance (kMaxUtteranceSeconds) and a short pre-roll.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "speech/wav.h"

namespace cogil {

// An energy detector over 10 ms frames against the background level (segmenter.cpp). A frame is
// loud when it is `start_db` over the background (and over `min_dbfs`); `start_frames` loud frames
// in a row start an utterance; `end_ms` without a frame `continue_db` over the background end
// it. Utterances shorter than `min_speech_ms` of loud frames are clicks, not speech.
struct VadOptions {
  double start_db = 10;
  double continue_db = 6;
  double min_dbfs = -55;
  int start_frames = 3;
  double end_ms = 200;
  // The silence kept after the last loud frame: an utterance's audio ends there, so that it can
  // be decoded once the speaker has paused this long, while the detector waits for end_ms to be
  // sure (Segmenter::tentative); at most end_ms. Tails of 30, 50, 100 and 200 ms were understood
  // alike (README "Speech").
  double tail_ms = 50;
  double min_speech_ms = 150;
  double pre_roll_ms = 200;                   // kept before the first loud frame (a soft onset)
  double max_seconds = kMaxUtteranceSeconds;  // longer is cut here and goes on as the next
};

struct Utterance {
  Audio audio;          // pre-roll, speech, and up to tail_ms of the silence after it
  double start_s = 0;   // stream time of the first loud frame
  double end_s = 0;     // stream time of the end of the last loud frame
  double closed_s = 0;  // stream time at which the detector decided it had ended
};

class Segmenter {
 public:
  explicit Segmenter(int sample_rate, VadOptions options = {});

  // Feeds samples in stream order; returns the utterances that ended within them.
  std::vector<Utterance> feed(std::span<const std::int16_t> samples);
  // The end of the stream: an utterance still open ends here.
  std::optional<Utterance> finish();
  // The open utterance as it will be if it ends in the pause under way, once that pause has
  // lasted tail_ms: once per pause, the same audio, start_s and end_s as the Utterance that
  // feed() returns if no voiced frame comes within end_ms (closed_s 0). Call after feed().
  std::optional<Utterance> tentative();

  // Samples held now: never more than the pre-roll plus max_seconds of audio.
  std::size_t buffered_samples() const { return pre_roll_.size() + current_.size(); }
  std::size_t capacity_bound() const;
  double background_dbfs() const { return background_db_; }

 private:
  void frame_done(std::vector<Utterance>& out);
  std::optional<Utterance> close(double closed_s);
  int tail_frames() const;
  std::size_t kept_samples() const;  // of current_, up to tail_ms after the last loud frame
  Utterance timed() const;           // the open utterance's start_s and end_s, no audio

  int rate_;
  VadOptions options_;
  std::size_t frame_ = 160;
  std::vector<std::int16_t> partial_;  // the frame being filled
  std::deque<std::int16_t> pre_roll_;
  std::vector<std::int16_t> current_;  // the open utterance
  bool open_ = false;
  bool tentative_ = false;  // the pause under way has lasted tail_ms, not yet announced
  int loud_run_ = 0, quiet_run_ = 0, loud_frames_ = 0;
  std::int64_t frames_seen_ = 0, first_loud_ = 0, last_loud_ = 0;
  static constexpr std::size_t kHistoryFrames = 300;
  std::vector<double> history_, scratch_;  // frame levels (dBFS), a ring of the last 3 s
  double background_db_ = 0;
};

}  // namespace cogil
