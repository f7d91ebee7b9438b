#include "speech/wav.h"

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "speech/resample.h"

namespace cogil {
namespace {

constexpr std::uint16_t kFormatPcm = 1;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;

std::uint32_t u32(const std::string& b, std::size_t at) {
  return little_endian_u32(b, at);
}
std::uint16_t u16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                    static_cast<unsigned char>(b[at + 1]) << 8);
}

struct Format {
  std::uint16_t tag = 0, channels = 0, bits = 0;
  std::uint32_t rate = 0;
};

Format parse_format(const std::string& b, std::size_t at, std::uint32_t size,
                    const std::string& path) {
  if (size < 16)
    throw_input_error(path, "fmt chunk", std::to_string(size) + " bytes", "is too short");
  Format f{u16(b, at), u16(b, at + 2), u16(b, at + 14), u32(b, at + 4)};
  if (f.tag == kFormatExtensible && size >= 26) f.tag = u16(b, at + 24);  // the sub-format GUID
  if (f.tag != kFormatPcm)
    throw_input_error(path, "format", "tag " + std::to_string(f.tag),
                      "is not supported; expected PCM (tag 1)");
  if (f.bits != 16)
    throw_input_error(path, "bits per sample", std::to_string(f.bits),
                      "is not supported; expected 16");
  if (f.channels < 1 || f.channels > 2)
    throw_input_error(path, "channels", std::to_string(f.channels),
                      "is not supported; expected 1 or 2");
  if (f.rate < kMinSampleRate || f.rate > kMaxSampleRate)
    throw_input_error(path, "sample rate", std::to_string(f.rate) + " Hz",
                      "is not supported; expected 4000 to 192000 Hz");
  return f;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g s", s);
  return text;
}

}  // namespace

std::uint32_t little_endian_u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

PcmFormat parse_pcm_format(const std::string& fmt_chunk, const std::string& where) {
  const Format f = parse_format(fmt_chunk, 0, static_cast<std::uint32_t>(fmt_chunk.size()), where);
  return {f.channels, static_cast<int>(f.rate)};
}

Audio read_wav(const std::string& path, double max_seconds) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw_input_error(path, "", "", "cannot be opened");
  const auto file_size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  if (file_size == 0) throw_input_error(path, "", "", "is empty");
  auto read = [&in](std::size_t n) {
    std::string bytes(n, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(n));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
  };
  const std::string header = read(12);
  if (header.size() < 12 || header.compare(0, 4, "RIFF") != 0 || header.compare(8, 4, "WAVE") != 0)
    throw_input_error(path, "", "", "is not a WAV file (no RIFF/WAVE header)");
  Format format;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= file_size;) {
    const std::string chunk = read(8);
    const std::string id = chunk.substr(0, 4);
    const std::uint32_t size = u32(chunk, 4);
    const std::size_t available = std::min<std::size_t>(size, file_size - at - 8);  // truncated
    if (id == "fmt ") {
      const std::string body = read(available);
      if (available < size) throw_input_error(path, "fmt chunk", "", "is truncated");
      format = parse_format(body, 0, size, path);
      have_format = true;
    } else if (id == "data") {
      if (!have_format) throw_input_error(path, "data chunk", "", "comes before the fmt chunk");
      const std::size_t frames = available / (2u * format.channels);
      if (frames == 0) throw_input_error(path, "data chunk", "", "has no samples");
      const double seconds = static_cast<double>(frames) / format.rate;
      if (seconds > max_seconds)
        throw_input_error(path, "length", seconds_text(seconds),
                          "is over the limit of " + seconds_text(max_seconds));
      const std::string body = read(frames * 2u * format.channels);
      Audio audio;
      audio.sample_rate = static_cast<int>(format.rate);
      audio.samples.resize(frames);
      for (std::size_t i = 0; i < frames; ++i) {
        int sum = 0;
        for (std::size_t c = 0; c < format.channels; ++c)
          sum += static_cast<std::int16_t>(u16(body, 2 * (i * format.channels + c)));
        audio.samples[i] = static_cast<std::int16_t>(sum / format.channels);
      }
      return audio;
    }
    // Chunks are padded to even sizes. In 64 bits: 8 + size in 32 wrapped to 0 for a size near
    // 2^32, and the loop read the same chunk for ever (found by fuzz/fuzz_wav).
    at += 8 + std::size_t{size} + (size & 1u);
    in.seekg(static_cast<std::streamoff>(at));
  }
  throw_input_error(path, have_format ? "data chunk" : "fmt chunk", "", "is missing");
}

Audio read_utterance(const std::string& path) {
  Audio audio = read_wav(path, kMaxUtteranceSeconds);
  audio.samples = resample(audio.samples, audio.sample_rate, kRecognizerRate);
  audio.sample_rate = kRecognizerRate;
  return audio;
}

void write_wav(const std::string& path, const Audio& audio) {
  const auto data_bytes = static_cast<std::uint32_t>(audio.samples.size() * 2);
  std::string b;
  auto put32 = [&b](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b += static_cast<char>((v >> (8 * i)) & 0xFF);
  };
  auto put16 = [&b](std::uint16_t v) {
    b += static_cast<char>(v & 0xFF);
    b += static_cast<char>(v >> 8);
  };
  const auto rate = static_cast<std::uint32_t>(audio.sample_rate);
  b += "RIFF";
  put32(36 + data_bytes);
  b += "WAVEfmt ";
  put32(16);
  put16(kFormatPcm);
  put16(1);
  put32(rate);
  put32(rate * 2);
  put16(2);
  put16(16);
  b += "data";
  put32(data_bytes);
  for (std::int16_t s : audio.samples) put16(static_cast<std::uint16_t>(s));
  std::ofstream out(path, std::ios::binary);
  if (!out.write(b.data(), static_cast<std::streamsize>(b.size())))
    throw_input_error(path, "", "", "cannot be written");
}

}  // namespace cogil
