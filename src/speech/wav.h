// speech: reading and writing RIFF/WAVE files of 16-bit PCM, the recogniser's audio input.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cogil {

// The recogniser's input rate, and the longest utterance `read_utterance` accepts.
inline constexpr int kRecognizerRate = 16000;
inline constexpr double kMaxUtteranceSeconds = 60.0;

struct Audio {
  std::vector<std::int16_t> samples;  // mono
  int sample_rate = kRecognizerRate;
  double seconds() const { return static_cast<double>(samples.size()) / sample_rate; }
};

// Reads PCM 16-bit mono or stereo (averaged to mono) at any rate from 4 kHz to 192 kHz.
// Throws InputError naming the file for: a missing or empty file, no RIFF/WAVE header, a format
// other than 16-bit PCM, more than 2 channels, a missing or empty data chunk, or more than
// `max_seconds` of audio (checked from the header, before the samples are read).
Audio read_wav(const std::string& path, double max_seconds = 3600.0);

// read_wav limited to kMaxUtteranceSeconds, resampled to 16 kHz.
Audio read_utterance(const std::string& path);

// The lowest and highest sample rates accepted anywhere (WAV headers, --rate).
inline constexpr int kMinSampleRate = 4000, kMaxSampleRate = 192000;

// A WAV file's "fmt " chunk, checked as read_wav checks it: 16-bit PCM, 1 or 2 channels, a rate
// from kMinSampleRate to kMaxSampleRate. Throws InputError naming `where`.
struct PcmFormat {
  int channels = 1;
  int sample_rate = kRecognizerRate;
};
PcmFormat parse_pcm_format(const std::string& fmt_chunk, const std::string& where);

// The unsigned 32-bit little-endian number at byte `at` of `bytes` (at + 4 <= bytes.size()).
std::uint32_t little_endian_u32(const std::string& bytes, std::size_t at);

// Writes mono 16-bit PCM. Throws InputError when the file cannot be written.
void write_wav(const std::string& path, const Audio& audio);

}  // namespace cogil
