// speech: audio arriving on a byte stream (standard input, a pipe from arecord): a WAV stream
// (any format read_wav reads) whose data runs to the end of the stream, or headerless 16-bit
// little-endian mono PCM.
#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "speech/wav.h"

namespace cogil {

class AudioStream {
 public:
  // A stream that starts with "RIFF" is read as WAV (the header's format and rate; the data
  // chunk's size is ignored, as arecord writes it before it knows); any other as raw mono PCM at
  // `raw_rate` Hz. Throws InputError naming `name` for a bad WAV header, a rate outside
  // kMinSampleRate..kMaxSampleRate, or a start that is text, not audio.
  AudioStream(std::istream& in, std::string name, int raw_rate = kRecognizerRate);

  int sample_rate() const { return format_.sample_rate; }
  bool is_wav() const { return wav_; }
  // Appends up to `frames` mono samples (the channels averaged) to `out`; false at the end of the
  // stream. Blocks until that many arrive or the stream ends.
  bool read(std::size_t frames, std::vector<std::int16_t>& out);

 private:
  std::istream& in_;
  std::string name_;
  PcmFormat format_;
  bool wav_ = false;
  std::string pending_;  // bytes read while recognising the stream, not yet returned
  std::string bytes_;
};

}  // namespace cogil
