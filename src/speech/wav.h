// speech: reading RIFF/WAVE files (PCM of 8 to 32 bits, IEEE float, G.711 A-law and mu-law, one
// to 32 channels) and writing 16-bit PCM ones, the recogniser's audio input.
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

// Reads any format parse_pcm_format accepts at any rate from 4 kHz to 192 kHz, as 16-bit mono
// (the mean of the channels). Throws InputError naming the file for: a missing or empty file, no
// RIFF/WAVE header, a format parse_pcm_format refuses, a missing or empty data chunk, or more
// than `max_seconds` of audio (checked from the header, before the samples are read).
Audio read_wav(const std::string& path, double max_seconds = 3600.0);

// read_wav limited to kMaxUtteranceSeconds, resampled to 16 kHz.
Audio read_utterance(const std::string& path);

// The lowest and highest sample rates accepted anywhere (WAV headers, --rate).
inline constexpr int kMinSampleRate = 4000, kMaxSampleRate = 192000;

// How a WAV file's samples are stored. Raw streams are 16-bit PCM mono (the default).
struct PcmFormat {
  enum class Encoding { pcm, ieee_float, a_law, mu_law };
  Encoding encoding = Encoding::pcm;
  int channels = 1;
  int sample_rate = kRecognizerRate;
  int bytes_per_sample = 2;
  int frame_bytes() const { return channels * bytes_per_sample; }
};
inline constexpr int kMaxChannels = 32;  // a microphone array's recording

// A WAV file's "fmt " chunk (WAVE_FORMAT_EXTENSIBLE's sub-format too): PCM of 8 (unsigned), 16,
// 24 or 32 bits, IEEE float of 32 or 64 bits, or G.711 A-law or mu-law of 8 bits; 1 to
// kMaxChannels channels; a rate from kMinSampleRate to kMaxSampleRate. Throws InputError naming
// `where` and the field (format tag, bits per sample, channels, sample rate).
PcmFormat parse_pcm_format(const std::string& fmt_chunk, const std::string& where);

// Appends `frames` frames of `bytes` (format.frame_bytes() each) to `out` as 16-bit samples, each
// the mean of its channels: integers scaled to 16 bits (the low bits dropped, 8-bit raised),
// floats times 32768 rounded and clipped (NaN as 0), G.711 by its tables' linear values.
void append_mono(const PcmFormat& format, const char* bytes, std::size_t frames,
                 std::vector<std::int16_t>& out);

// What audio a file or stream that is not RIFF/WAVE holds, by its first bytes ("FLAC audio",
// "MP3 audio", ...; "" if none known). `mp3_frames`: also a bare MP3 frame's sync bits, which raw
// PCM may start with (streams leave it out).
std::string audio_container(const std::string& head, bool mp3_frames);

// The unsigned 32-bit little-endian number at byte `at` of `bytes` (at + 4 <= bytes.size()).
std::uint32_t little_endian_u32(const std::string& bytes, std::size_t at);

// Writes mono 16-bit PCM. Throws InputError when the file cannot be written.
void write_wav(const std::string& path, const Audio& audio);

}  // namespace cogil
