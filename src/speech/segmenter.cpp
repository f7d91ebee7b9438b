#include "speech/segmenter.h"

#include <algorithm>
#include <cmath>

namespace cogil {
namespace {

double frame_dbfs(const std::vector<std::int16_t>& frame) {
  double energy = 0;
  for (std::int16_t s : frame) energy += double(s) * s;
  return 10 * std::log10(energy / static_cast<double>(frame.size()) / (32768.0 * 32768.0) + 1e-12);
}

}  // namespace

Segmenter::Segmenter(int sample_rate, VadOptions options)
    : rate_(sample_rate),
      options_(options),
      frame_(static_cast<std::size_t>(std::max(1, sample_rate / 100))) {
  partial_.reserve(frame_);
  history_.reserve(kHistoryFrames);
}

std::size_t Segmenter::capacity_bound() const {
  const auto seconds = options_.pre_roll_ms / 1000 + options_.max_seconds;
  return static_cast<std::size_t>(seconds * rate_) + 2 * frame_;
}

std::vector<Utterance> Segmenter::feed(std::span<const std::int16_t> samples) {
  std::vector<Utterance> out;
  for (std::int16_t s : samples) {
    partial_.push_back(s);
    if (partial_.size() == frame_) frame_done(out);
  }
  return out;
}

void Segmenter::frame_done(std::vector<Utterance>& out) {
  const double db = frame_dbfs(partial_);
  const std::int64_t index = frames_seen_++;
  // The background is the 10th percentile of the last 3 s of frames: the pauses of speech and
  // the room between utterances, not the speech (before any frame: quiet enough for min_dbfs).
  if (history_.size() < kHistoryFrames) {
    history_.push_back(db);
  } else {
    history_[static_cast<std::size_t>(index) % kHistoryFrames] = db;
  }
  scratch_ = history_;
  const auto tenth = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 10);
  std::nth_element(scratch_.begin(), tenth, scratch_.end());
  background_db_ =
      history_.size() < kHistoryFrames / 10 ? options_.min_dbfs - options_.start_db : *tenth;
  const bool loud = db > background_db_ + options_.start_db && db > options_.min_dbfs;
  const bool voiced = db > background_db_ + options_.continue_db && db > options_.min_dbfs;
  const std::size_t pre_roll_max = static_cast<std::size_t>(options_.pre_roll_ms / 1000 * rate_);
  if (!open_) {
    loud_run_ = loud ? loud_run_ + 1 : 0;
    pre_roll_.insert(pre_roll_.end(), partial_.begin(), partial_.end());
    if (loud_run_ >= options_.start_frames) {
      open_ = true;
      first_loud_ = index - loud_run_ + 1;
      last_loud_ = index;
      loud_frames_ = loud_run_;
      quiet_run_ = 0;
      current_.assign(pre_roll_.begin(), pre_roll_.end());
      pre_roll_.clear();
    } else {
      // keep the pre-roll plus the loud run that may become an utterance
      const std::size_t keep = pre_roll_max + static_cast<std::size_t>(loud_run_) * frame_;
      while (pre_roll_.size() > keep) pre_roll_.pop_front();
    }
  } else {
    current_.insert(current_.end(), partial_.begin(), partial_.end());
    if (voiced) {
      last_loud_ = index, quiet_run_ = 0;
      loud_frames_ += loud;
      tentative_ = false;
    } else {
      ++quiet_run_;
      if (quiet_run_ == tail_frames()) tentative_ = true;  // until taken, or speech goes on
    }
    const double seconds = static_cast<double>(current_.size()) / rate_;
    if (quiet_run_ * 10.0 >= options_.end_ms || seconds >= options_.max_seconds)
      if (auto u = close(static_cast<double>(frames_seen_) * frame_ / rate_)) out.push_back(*u);
  }
  partial_.clear();
}

int Segmenter::tail_frames() const {
  return static_cast<int>(std::min(options_.tail_ms, options_.end_ms) / 10);
}

std::size_t Segmenter::kept_samples() const {
  const std::size_t beyond = static_cast<std::size_t>(std::max(0, quiet_run_ - tail_frames()));
  return current_.size() - std::min(current_.size(), beyond * frame_);
}

std::optional<Utterance> Segmenter::tentative() {
  if (!open_ || !tentative_ || loud_frames_ * 10.0 < options_.min_speech_ms) return std::nullopt;
  tentative_ = false;
  Utterance u = timed();
  u.audio = {std::vector<std::int16_t>(current_.begin(), current_.begin() + kept_samples()), rate_};
  return u;
}

Utterance Segmenter::timed() const {
  const double frame_s = static_cast<double>(frame_) / rate_;
  Utterance u;
  u.start_s = static_cast<double>(first_loud_) * frame_s;
  u.end_s = static_cast<double>(last_loud_ + 1) * frame_s;
  return u;
}

std::optional<Utterance> Segmenter::close(double closed_s) {
  open_ = false;
  tentative_ = false;
  loud_run_ = 0;
  std::optional<Utterance> u;
  if (loud_frames_ * 10.0 >= options_.min_speech_ms) {
    u = timed();
    current_.resize(kept_samples());
    u->audio = {std::move(current_), rate_};
    u->closed_s = closed_s;
  }
  current_ = {};
  loud_frames_ = 0;
  return u;
}

std::optional<Utterance> Segmenter::finish() {
  if (!open_) return std::nullopt;
  return close(static_cast<double>(frames_seen_) * frame_ / rate_);
}

}  // namespace cogil
