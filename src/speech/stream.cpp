#include "speech/stream.h"

#include <algorithm>

#include "core/error.h"

namespace cogil {
namespace {

constexpr std::size_t kSniffBytes = 4096;

std::string read_bytes(std::istream& in, std::size_t n) {
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

// Sixteen-bit audio has about every byte value; text only printable ones and line ends.
bool looks_like_text(const std::string& bytes) {
  return !bytes.empty() && std::all_of(bytes.begin(), bytes.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u >= 0x20 && u < 0x7F) || u == '\n' || u == '\r' || u == '\t';
  });
}

}  // namespace

AudioStream::AudioStream(std::istream& in, std::string name, int raw_rate)
    : in_(in), name_(std::move(name)) {
  std::string head = read_bytes(in_, 12);
  if (head.size() >= 4 && head.compare(0, 4, "RIFF") == 0) {
    if (head.size() < 12 || head.compare(8, 4, "WAVE") != 0)
      throw_input_error(name_, "", "", "starts with RIFF but is not a WAV stream (no WAVE)");
    wav_ = true;
    bool have_format = false;
    for (;;) {
      const std::string chunk = read_bytes(in_, 8);
      if (chunk.size() < 8)
        throw_input_error(name_, have_format ? "data chunk" : "fmt chunk", "", "is missing");
      const std::string id = chunk.substr(0, 4);
      const std::uint32_t size = little_endian_u32(chunk, 4);
      if (id == "data") {
        if (!have_format) throw_input_error(name_, "data chunk", "", "comes before the fmt chunk");
        return;
      }
      if (size > (1u << 20))
        throw_input_error(name_, id + " chunk", std::to_string(size) + " bytes",
                          "is too long for a header");
      const std::string body = read_bytes(in_, size + (size & 1u));
      if (body.size() < size) throw_input_error(name_, id + " chunk", "", "is truncated");
      if (id == "fmt ") {
        format_ = parse_pcm_format(body.substr(0, size), name_);
        have_format = true;
      }
    }
  }
  if (const std::string kind = audio_container(head, false); !kind.empty())
    throw_input_error(name_, "", "",
                      "is " + kind +
                          ", not a WAV stream or raw 16-bit PCM: convert it first (sox "
                          "or ffmpeg)");
  if (raw_rate < kMinSampleRate || raw_rate > kMaxSampleRate)
    throw_input_error(name_, "--rate", std::to_string(raw_rate) + " Hz",
                      "is out of range; expected " + std::to_string(kMinSampleRate) + " to " +
                          std::to_string(kMaxSampleRate) + " Hz");
  format_ = PcmFormat{};  // 16-bit mono
  format_.sample_rate = raw_rate;
  pending_ = head + read_bytes(in_, kSniffBytes - head.size());
  if (pending_.empty()) throw_input_error(name_, "", "", "is empty (no audio)");
  if (looks_like_text(pending_))
    throw_input_error(
        name_, "", "\"" + pending_.substr(0, std::min<std::size_t>(pending_.find('\n'), 20)) + "\"",
        "is text, not audio (expected a WAV stream or raw 16-bit PCM)");
}

bool AudioStream::read(std::size_t frames, std::vector<std::int16_t>& out) {
  const auto frame_bytes = static_cast<std::size_t>(format_.frame_bytes());
  const std::size_t want = frames * frame_bytes;
  bytes_ = std::move(pending_);
  pending_.clear();
  if (bytes_.size() < want) bytes_ += read_bytes(in_, want - bytes_.size());
  if (bytes_.size() > want) {
    pending_ = bytes_.substr(want);
    bytes_.resize(want);
  }
  const std::size_t got = bytes_.size() / frame_bytes;  // a cut-off last frame is dropped
  append_mono(format_, bytes_.data(), got, out);
  return got == frames;
}

}  // namespace cogil
