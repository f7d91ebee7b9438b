#include "speech/wav.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/error.h"
#include "speech/resample.h"

namespace cogil {
namespace {

constexpr std::uint16_t kFormatPcm = 1;
constexpr std::uint16_t kFormatFloat = 3;
constexpr std::uint16_t kFormatALaw = 6;
constexpr std::uint16_t kFormatMuLaw = 7;
constexpr std::uint16_t kFormatExtensible = 0xFFFE;

std::uint32_t u32(const std::string& b, std::size_t at) {
  return little_endian_u32(b, at);
}
std::uint16_t u16(const std::string& b, std::size_t at) {
  return static_cast<std::uint16_t>(static_cast<unsigned char>(b[at]) |
                                    static_cast<unsigned char>(b[at + 1]) << 8);
}

// G.711's expansions (ITU-T G.711 tables 1 and 2) to 16-bit linear values.
int mu_law(unsigned char code) {
  const int u = ~code & 0xFF;
  const int magnitude = (((u & 0x0F) << 3) + 0x84) << ((u >> 4) & 7);
  return u & 0x80 ? 0x84 - magnitude : magnitude - 0x84;
}
int a_law(unsigned char code) {
  const int a = code ^ 0x55;
  const int exponent = (a >> 4) & 7, mantissa = a & 0x0F;
  const int magnitude =
      exponent == 0 ? (mantissa << 4) + 8 : ((mantissa << 4) + 0x108) << (exponent - 1);
  return a & 0x80 ? magnitude : -magnitude;
}

static_assert(std::endian::native == std::endian::little,
              "floats are read as the file stores them");

// One sample of `f` at `p`, on the 16-bit scale.
int sample_16(const PcmFormat& f, const unsigned char* p) {
  using E = PcmFormat::Encoding;
  switch (f.encoding) {
    case E::a_law:
      return a_law(p[0]);
    case E::mu_law:
      return mu_law(p[0]);
    case E::ieee_float: {
      double v = 0;
      if (f.bytes_per_sample == 4) {
        float x;
        std::memcpy(&x, p, 4);
        v = x;
      } else {
        std::memcpy(&v, p, 8);
      }
      if (!(v == v)) return 0;
      return static_cast<int>(std::lround(std::clamp(v * 32768.0, -32768.0, 32767.0)));
    }
    case E::pcm:
      break;
  }
  switch (f.bytes_per_sample) {
    case 1:
      return (p[0] - 128) * 256;
    case 2:
      return static_cast<std::int16_t>(p[0] | p[1] << 8);
    case 3:
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) << 8 |
                                       static_cast<std::uint32_t>(p[1]) << 16 |
                                       static_cast<std::uint32_t>(p[2]) << 24) >>
             16;
    default:
      return static_cast<std::int32_t>(p[0] | p[1] << 8 | p[2] << 16 |
                                       static_cast<std::uint32_t>(p[3]) << 24) >>
             16;
  }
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

std::string audio_container(const std::string& head, bool mp3_frames) {
  const auto starts = [&](std::string_view magic) { return head.rfind(magic, 0) == 0; };
  if (starts("fLaC")) return "FLAC audio";
  if (starts("OggS")) return "Ogg audio";
  if (starts("ID3") ||
      (mp3_frames && head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0xFF &&
       (static_cast<unsigned char>(head[1]) & 0xE0) == 0xE0))
    return "MP3 audio";
  if (starts("RF64")) return "an RF64 (64-bit) WAV file";
  if (starts("FORM")) return "AIFF audio";
  if (head.size() >= 8 && head.compare(4, 4, "ftyp") == 0) return "MP4/M4A audio";
  return "";
}

PcmFormat parse_pcm_format(const std::string& b, const std::string& where) {
  using E = PcmFormat::Encoding;
  const std::size_t size = b.size();
  if (size < 16)
    throw_input_error(where, "fmt chunk", std::to_string(size) + " bytes", "is too short");
  std::uint16_t tag = u16(b, 0);
  const std::uint16_t channels = u16(b, 2), bits = u16(b, 14);
  const std::uint32_t rate = u32(b, 4);
  if (tag == kFormatExtensible) {
    if (size < 26)
      throw_input_error(where, "fmt chunk", std::to_string(size) + " bytes",
                        "is too short for WAVE_FORMAT_EXTENSIBLE (its sub-format at byte 24)");
    tag = u16(b, 24);  // the sub-format GUID's first two bytes
  }
  PcmFormat f;
  const auto expect_bits = [&](std::initializer_list<int> allowed, const char* kind) {
    if (std::find(allowed.begin(), allowed.end(), bits) == allowed.end())
      throw_input_error(where, "bits per sample", std::to_string(bits),
                        std::string("is not supported; expected ") + kind);
  };
  switch (tag) {
    case kFormatPcm:
      f.encoding = E::pcm;
      expect_bits({8, 16, 24, 32}, "8, 16, 24 or 32 for PCM");
      break;
    case kFormatFloat:
      f.encoding = E::ieee_float;
      expect_bits({32, 64}, "32 or 64 for IEEE float");
      break;
    case kFormatALaw:
    case kFormatMuLaw:
      f.encoding = tag == kFormatALaw ? E::a_law : E::mu_law;
      expect_bits({8}, "8 for G.711");
      break;
    default:
      throw_input_error(where, "format", "tag " + std::to_string(tag),
                        "is not supported; expected PCM (1), IEEE float (3), A-law (6) or "
                        "mu-law (7)");
  }
  f.bytes_per_sample = bits / 8;
  if (channels < 1 || channels > kMaxChannels)
    throw_input_error(where, "channels", std::to_string(channels),
                      "is not supported; expected 1 to " + std::to_string(kMaxChannels));
  f.channels = channels;
  if (rate < kMinSampleRate || rate > kMaxSampleRate)
    throw_input_error(where, "sample rate", std::to_string(rate) + " Hz",
                      "is not supported; expected 4000 to 192000 Hz");
  f.sample_rate = static_cast<int>(rate);
  if (const std::uint16_t align = u16(b, 12); align != f.frame_bytes())
    throw_input_error(where, "block align", std::to_string(align),
                      "does not match " + std::to_string(channels) + " channels of " +
                          std::to_string(bits) + " bits (" + std::to_string(f.frame_bytes()) +
                          " bytes)");
  return f;
}

void append_mono(const PcmFormat& format, const char* bytes, std::size_t frames,
                 std::vector<std::int16_t>& out) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes);
  const auto frame = static_cast<std::size_t>(format.frame_bytes());
  for (std::size_t i = 0; i < frames; ++i, p += frame) {
    long sum = 0;
    for (int c = 0; c < format.channels; ++c)
      sum += sample_16(format, p + static_cast<std::size_t>(c * format.bytes_per_sample));
    out.push_back(static_cast<std::int16_t>(sum / format.channels));
  }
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
  if (header.size() < 12 || header.compare(0, 4, "RIFF") != 0 ||
      header.compare(8, 4, "WAVE") != 0) {
    const std::string kind = audio_container(header, true);
    throw_input_error(path, "", "",
                      kind.empty() ? "is not a WAV file (no RIFF/WAVE header)"
                                   : "is " + kind + ", not WAV: convert it first (sox or ffmpeg)");
  }
  PcmFormat format;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= file_size;) {
    const std::string chunk = read(8);
    const std::string id = chunk.substr(0, 4);
    const std::uint32_t size = u32(chunk, 4);
    const std::size_t available = std::min<std::size_t>(size, file_size - at - 8);  // truncated
    if (id == "fmt ") {
      const std::string body = read(available);
      if (available < size) throw_input_error(path, "fmt chunk", "", "is truncated");
      format = parse_pcm_format(body, path);
      have_format = true;
    } else if (id == "data") {
      if (!have_format) throw_input_error(path, "data chunk", "", "comes before the fmt chunk");
      const auto frame = static_cast<std::size_t>(format.frame_bytes());
      const std::size_t frames = available / frame;
      if (frames == 0) throw_input_error(path, "data chunk", "", "has no samples");
      const double seconds = static_cast<double>(frames) / format.sample_rate;
      if (seconds > max_seconds)
        throw_input_error(path, "length", seconds_text(seconds),
                          "is over the limit of " + seconds_text(max_seconds));
      const std::string body = read(frames * frame);
      Audio audio;
      audio.sample_rate = format.sample_rate;
      append_mono(format, body.data(), body.size() / frame, audio.samples);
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
