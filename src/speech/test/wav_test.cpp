#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.h"
#include "speech/resample.h"
#include "speech/wav.h"
#include "test_set.h"

namespace cogil {
namespace {

using speech_test::scratch_dir;

std::string file(const std::string& name) {
  return scratch_dir() + "/" + name;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string u32(std::uint32_t v) {
  return {static_cast<char>(v), static_cast<char>(v >> 8), static_cast<char>(v >> 16),
          static_cast<char>(v >> 24)};
}
std::string u16(std::uint16_t v) {
  return {static_cast<char>(v), static_cast<char>(v >> 8)};
}

// A RIFF/WAVE file by hand, with any header values and chunks.
std::string wav_bytes(std::uint16_t tag, std::uint16_t channels, std::uint32_t rate,
                      std::uint16_t bits, const std::string& data, const std::string& extra = "") {
  const std::string fmt = u16(tag) + u16(channels) + u32(rate) + u32(rate * channels * bits / 8) +
                          u16(channels * bits / 8) + u16(bits);
  const std::string body = "WAVEfmt " + u32(16) + fmt + extra + "data" +
                           u32(static_cast<std::uint32_t>(data.size())) + data;
  return "RIFF" + u32(static_cast<std::uint32_t>(body.size())) + body;
}

std::vector<std::int16_t> tone(double hz, int rate, double seconds, double amplitude = 10000) {
  std::vector<std::int16_t> s(static_cast<std::size_t>(rate * seconds));
  for (std::size_t i = 0; i < s.size(); ++i)
    s[i] = static_cast<std::int16_t>(amplitude * std::sin(2 * std::numbers::pi * hz * i / rate));
  return s;
}

double rms(const std::vector<std::int16_t>& s) {  // away from the ends
  double e = 0;
  const std::size_t skip = s.size() / 10;
  for (std::size_t i = skip; i + skip < s.size(); ++i) e += double(s[i]) * s[i];
  return std::sqrt(e / static_cast<double>(s.size() - 2 * skip));
}

void expect_input_error(const std::string& path, const std::string& part) {
  try {
    read_utterance(path);
    ADD_FAILURE() << path << ": no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Wav, WritesAndReadsMono16k) {
  const Audio a{tone(440, 16000, 0.5), 16000};
  write_wav(file("tone.wav"), a);
  const Audio b = read_utterance(file("tone.wav"));
  EXPECT_EQ(b.sample_rate, 16000);
  EXPECT_EQ(b.samples, a.samples);
}

TEST(Wav, StereoBecomesTheMeanOfItsChannels) {
  std::string data;
  for (int i = 0; i < 100; ++i) data += u16(1000) + u16(static_cast<std::uint16_t>(-3000));
  write_bytes(file("stereo.wav"), wav_bytes(1, 2, 16000, 16, data));
  const Audio a = read_wav(file("stereo.wav"));
  ASSERT_EQ(a.samples.size(), 100u);
  EXPECT_EQ(a.samples[0], -1000);
}

TEST(Wav, SkipsOtherChunksAndAcceptsExtensiblePcm) {
  const std::string odd_chunk = "LIST" + u32(3) + "abc" + std::string(1, '\0');  // padded
  write_bytes(file("list.wav"), wav_bytes(1, 1, 16000, 16, u16(7) + u16(9), odd_chunk));
  EXPECT_EQ(read_wav(file("list.wav")).samples, (std::vector<std::int16_t>{7, 9}));
  // WAVE_FORMAT_EXTENSIBLE: cbSize, valid bits, channel mask, then the PCM sub-format GUID.
  std::string fmt = u16(0xFFFE) + u16(1) + u32(8000) + u32(16000) + u16(2) + u16(16) + u16(22) +
                    u16(16) + u32(4) + u16(1) + std::string(14, '\x11');
  const std::string body = "WAVEfmt " + u32(40) + fmt + "data" + u32(4) + u16(5) + u16(6);
  write_bytes(file("extensible.wav"), "RIFF" + u32(static_cast<std::uint32_t>(body.size())) + body);
  const Audio a = read_wav(file("extensible.wav"));
  EXPECT_EQ(a.sample_rate, 8000);
  EXPECT_EQ(a.samples, (std::vector<std::int16_t>{5, 6}));
}

TEST(Wav, ResamplesCommonRatesTo16kKeepingSpeechBandAndRemovingAliases) {
  for (int rate : {8000, 11025, 22050, 44100, 48000}) {
    const double pass_hz = std::min(3000.0, rate * 0.4);
    write_wav(file("rate.wav"), {tone(pass_hz, rate, 1.0), rate});
    const Audio a = read_utterance(file("rate.wav"));
    EXPECT_EQ(a.sample_rate, 16000);
    EXPECT_NEAR(static_cast<double>(a.samples.size()), 16000.0, 2.0) << rate;
    EXPECT_NEAR(rms(a.samples), 10000 / std::sqrt(2.0), 70) << rate << " Hz, tone " << pass_hz;
    if (rate > 17000) {  // above the new Nyquist frequency: must not fold back
      const auto alias = resample(tone(9000, rate, 1.0), rate, 16000);
      EXPECT_LT(rms(alias), 10000 / std::sqrt(2.0) * 1e-3) << rate;  // at least 60 dB down
    }
  }
  EXPECT_NEAR(rms(resample(tone(7000, 22050, 1.0), 22050, 16000)), 10000 / std::sqrt(2.0), 70);
}

// Rate pairs of many phases (7919 and 44111 Hz are prime: 16000 and 4096 phases) fill the filter
// bank as output samples need it, so a short piece must give the samples the whole signal gives
// wherever its filter lies inside the piece.
TEST(Wav, ResamplesRatesOfManyPhasesAlikeInShortAndLongInputs) {
  for (int rate : {7919, 44111}) {
    const auto whole = tone(1000, rate, 1.0);
    const auto out = resample(whole, rate, 16000);
    EXPECT_NEAR(static_cast<double>(out.size()), 16000.0, 2.0) << rate;
    EXPECT_NEAR(rms(out), 10000 / std::sqrt(2.0), 70) << rate;
    const std::vector<std::int16_t> piece(whole.begin(), whole.begin() + rate / 20);  // 50 ms
    const auto short_out = resample(piece, rate, 16000);
    ASSERT_GT(short_out.size(), 400u) << rate;
    for (std::size_t n = 0; n < 400; ++n)
      ASSERT_EQ(short_out[n], out[n]) << rate << " Hz, sample " << n;
  }
}

TEST(Wav, BadFilesAreInputErrorsNamingTheFile) {
  expect_input_error(file("missing.wav"), "cannot be opened");
  write_bytes(file("empty.wav"), "");
  expect_input_error(file("empty.wav"), "is empty");
  write_bytes(file("text.wav"), "push the box to the right\n");
  expect_input_error(file("text.wav"), "not a WAV file");
  write_bytes(file("eight_bit.wav"), wav_bytes(1, 1, 16000, 8, "abcd"));
  expect_input_error(file("eight_bit.wav"), "bits per sample: 8 is not supported");
  write_bytes(file("float.wav"), wav_bytes(3, 1, 16000, 32, std::string(8, '\0')));
  expect_input_error(file("float.wav"), "format: tag 3 is not supported");
  write_bytes(file("surround.wav"), wav_bytes(1, 6, 16000, 16, std::string(24, '\0')));
  expect_input_error(file("surround.wav"), "channels: 6 is not supported");
  write_bytes(file("no_samples.wav"), wav_bytes(1, 1, 16000, 16, ""));
  expect_input_error(file("no_samples.wav"), "has no samples");
  write_bytes(file("no_data.wav"), wav_bytes(1, 1, 16000, 16, "").substr(0, 36));
  expect_input_error(file("no_data.wav"), "data chunk: is missing");
}

TEST(Wav, UtterancesOverSixtySecondsAreRejectedNamingTheLimit) {
  write_wav(file("long.wav"), {std::vector<std::int16_t>(61 * 4000), 4000});
  expect_input_error(file("long.wav"), "61 s is over the limit of 60 s");
  write_wav(file("sixty.wav"), {std::vector<std::int16_t>(60 * 4000), 4000});
  EXPECT_NO_THROW(read_utterance(file("sixty.wav")));
}

}  // namespace
}  // namespace cogil
