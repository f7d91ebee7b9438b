#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "speech/resample.h"
#include "speech/speaker.h"
#include "speech/stream.h"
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

// The same tone stored in each format a recorder writes reads back as its 16-bit samples: exactly
// from 24 and 32 bits (their low bits dropped) and from floats, within a step of 8 bits.
TEST(Wav, EveryCommonFormatReadsAsTheSame16BitSamples) {
  const std::vector<std::int16_t> s = tone(440, 16000, 0.05);
  std::string pcm8, pcm24, pcm32, float32, float64;
  for (std::int16_t v : s) {
    pcm8 += static_cast<char>((v >> 8) + 128);
    const std::uint32_t wide = static_cast<std::uint32_t>(v) << 16 | 0x9A5Bu;  // low bits noise
    pcm24 += u32(wide).substr(1);
    pcm32 += u32(wide);
    const float f = static_cast<float>(v / 32768.0);
    const double d = v / 32768.0;
    float32 += std::string(reinterpret_cast<const char*>(&f), 4);
    float64 += std::string(reinterpret_cast<const char*>(&d), 8);
  }
  const struct {
    const char* name;
    std::uint16_t tag, bits;
    const std::string& data;
    int tolerance;
  } formats[] = {{"pcm24", 1, 24, pcm24, 0},
                 {"pcm32", 1, 32, pcm32, 0},
                 {"float32", 3, 32, float32, 0},
                 {"float64", 3, 64, float64, 0},
                 {"pcm8", 1, 8, pcm8, 256}};
  for (const auto& f : formats) {
    write_bytes(file(std::string(f.name) + ".wav"), wav_bytes(f.tag, 1, 16000, f.bits, f.data));
    const Audio a = read_wav(file(std::string(f.name) + ".wav"));
    ASSERT_EQ(a.samples.size(), s.size()) << f.name;
    for (std::size_t i = 0; i < s.size(); ++i)
      ASSERT_LE(std::abs(a.samples[i] - s[i]), f.tolerance) << f.name << " sample " << i;
  }
  // Floats beyond full scale clip; NaN is silence.
  const float loud[3] = {2.0f, -2.0f, std::nanf("")};
  write_bytes(file("clip.wav"),
              wav_bytes(3, 1, 16000, 32, std::string(reinterpret_cast<const char*>(loud), 12)));
  EXPECT_EQ(read_wav(file("clip.wav")).samples, (std::vector<std::int16_t>{32767, -32768, 0}));
}

// G.711 (telephone recordings): the expansions are odd and grow with the code's magnitude, from
// the tables' smallest steps to their full scale.
TEST(Wav, GSevenElevenCodesExpandToTheirLinearValues) {
  for (std::uint16_t tag : {6, 7}) {
    std::string codes;
    for (int c = 0; c < 256; ++c) codes += static_cast<char>(c);
    write_bytes(file("g711.wav"), wav_bytes(tag, 1, 8000, 8, codes));
    const std::vector<std::int16_t> v = read_wav(file("g711.wav")).samples;
    ASSERT_EQ(v.size(), 256u);
    // mu-law: 0xFF is +0 and 0x80 full scale; A-law: 0xD5 is +8 and 0xAA full scale (G.711).
    const auto at = [&](int code) { return static_cast<int>(v[static_cast<std::size_t>(code)]); };
    if (tag == 7) {
      EXPECT_EQ(at(0xFF), 0);
      EXPECT_EQ(at(0x80), 32124);
      EXPECT_EQ(at(0x00), -32124);
    } else {
      EXPECT_EQ(at(0xD5), 8);
      EXPECT_EQ(at(0xAA), 32256);
      EXPECT_EQ(at(0x2A), -32256);
    }
    std::vector<int> positive, negative;
    for (int c = 0; c < 256; ++c)
      (at(c) > 0 || (tag == 7 && c == 0xFF) ? positive : negative).push_back(at(c));
    std::sort(positive.begin(), positive.end());
    std::sort(negative.begin(), negative.end());
    ASSERT_EQ(positive.size(), 128u) << tag;
    for (std::size_t i = 0; i < 128; ++i) EXPECT_EQ(positive[i], -negative[127 - i]) << tag;
    for (std::size_t i = 1; i < 128; ++i) EXPECT_LT(positive[i - 1], positive[i]) << tag;
  }
}

// A microphone array's recording: the mean of its channels; and WAVE_FORMAT_EXTENSIBLE's float.
TEST(Wav, ManyChannelsBecomeTheirMeanAndExtensibleFloatIsRead) {
  std::string data;
  for (std::int16_t v : {100, 200, -300, 400, 500, 600, 700, -800})
    data += u16(static_cast<std::uint16_t>(v));
  write_bytes(file("array.wav"), wav_bytes(1, 8, 16000, 16, data + data));
  EXPECT_EQ(read_wav(file("array.wav")).samples, (std::vector<std::int16_t>{175, 175}));
  const float x[2] = {0.25f, -0.5f};
  std::string fmt = u16(0xFFFE) + u16(1) + u32(16000) + u32(64000) + u16(4) + u16(32) + u16(22) +
                    u16(32) + u32(4) + u16(3) + std::string(14, '\x11');
  const std::string body = "WAVEfmt " + u32(40) + fmt + "data" + u32(8) +
                           std::string(reinterpret_cast<const char*>(x), 8);
  write_bytes(file("ext_float.wav"), "RIFF" + u32(static_cast<std::uint32_t>(body.size())) + body);
  EXPECT_EQ(read_wav(file("ext_float.wav")).samples, (std::vector<std::int16_t>{8192, -16384}));
}

// sox's own conversions of one recording into each encoding (with WAVE_FORMAT_EXTENSIBLE headers
// for more than 16 bits and for four channels) read as sox converts them back to 16 bits, within
// its rounding of a step; and a stream of the same bytes on standard input reads alike.
TEST(Wav, ReadsSoxsEncodingsAsSoxDecodesThemAndStreamsAlike) {
  std::vector<std::int16_t> s = tone(440, 16000, 0.2, 12000);
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = static_cast<std::int16_t>(s[i] + i % 7 * 3);
  write_wav(file("sox_source.wav"), {s, 16000});
  const struct {
    std::vector<std::string> options;
    int tolerance;
  } cases[] = {{{"-e", "mu-law", "-b", "8"}, 0},          {{"-e", "a-law", "-b", "8"}, 0},
               {{"-e", "floating-point", "-b", "32"}, 1}, {{"-e", "floating-point", "-b", "64"}, 1},
               {{"-e", "signed", "-b", "24"}, 1},         {{"-e", "signed", "-b", "32"}, 1},
               {{"-e", "unsigned", "-b", "8"}, 0},        {{"-c", "4"}, 1}};
  for (const auto& c : cases) {
    std::string label;
    for (const std::string& o : c.options) label += o + " ";
    std::vector<std::string> to = {"sox", "-D", "-V1", file("sox_source.wav")};
    to.insert(to.end(), c.options.begin(), c.options.end());
    to.push_back(file("sox_coded.wav"));
    ASSERT_EQ(run_program(to), 0) << label;
    ASSERT_EQ(run_program({"sox", "-D", "-V1", file("sox_coded.wav"), "-e", "signed", "-b", "16",
                           "-c", "1", file("sox_back.wav")}),
              0)
        << label;
    const Audio ours = read_wav(file("sox_coded.wav")), theirs = read_wav(file("sox_back.wav"));
    ASSERT_EQ(ours.samples.size(), theirs.samples.size()) << label;
    for (std::size_t i = 0; i < ours.samples.size(); ++i)
      ASSERT_LE(std::abs(ours.samples[i] - theirs.samples[i]), c.tolerance) << label << i;
    std::ifstream in(file("sox_coded.wav"), std::ios::binary);
    AudioStream stream(in, "stdin");
    std::vector<std::int16_t> streamed;
    while (stream.read(1000, streamed)) {
    }
    EXPECT_EQ(streamed, ours.samples) << label;
  }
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
  write_bytes(file("song.wav"), "fLaC" + std::string(60, '\x01'));
  expect_input_error(file("song.wav"), "is FLAC audio, not WAV");
  write_bytes(file("song.mp3"), "\xFF\xFB\x90\x64" + std::string(60, '\x02'));
  expect_input_error(file("song.mp3"), "is MP3 audio, not WAV");
  std::istringstream ogg("OggS" + std::string(60, '\x03'));
  try {
    AudioStream s(ogg, "stdin");
    ADD_FAILURE() << "an Ogg stream read as raw PCM";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is Ogg audio"), std::string::npos) << e.what();
  }
  write_bytes(file("twelve_bit.wav"), wav_bytes(1, 1, 16000, 12, "abcd"));
  expect_input_error(file("twelve_bit.wav"), "bits per sample: 12 is not supported");
  write_bytes(file("half_float.wav"), wav_bytes(3, 1, 16000, 16, std::string(8, '\0')));
  expect_input_error(file("half_float.wav"), "bits per sample: 16 is not supported");
  write_bytes(file("adpcm.wav"), wav_bytes(2, 1, 16000, 4, std::string(8, '\0')));
  expect_input_error(file("adpcm.wav"), "format: tag 2 is not supported");
  write_bytes(file("many.wav"), wav_bytes(1, 33, 16000, 16, std::string(66, '\0')));
  expect_input_error(file("many.wav"), "channels: 33 is not supported");
  std::string misaligned = wav_bytes(1, 2, 16000, 16, std::string(8, '\0'));
  misaligned[32] = 3;  // block align 3 for two 16-bit channels
  write_bytes(file("misaligned.wav"), misaligned);
  expect_input_error(file("misaligned.wav"), "block align: 3 does not match 2 channels of 16 bits");
  write_bytes(file("short_ext.wav"), wav_bytes(0xFFFE, 1, 16000, 16, std::string(4, '\0')));
  expect_input_error(file("short_ext.wav"), "fmt chunk: 16 bytes is too short for WAVE_FORMAT_EXT");
  write_bytes(file("no_channels.wav"), wav_bytes(1, 0, 16000, 16, std::string(4, '\0')));
  expect_input_error(file("no_channels.wav"), "channels: 0 is not supported");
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
