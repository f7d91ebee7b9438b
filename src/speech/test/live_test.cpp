// Live input: a stream of commands separated by silence yields one result per command, in
// order; bad streams are InputError; an hour of audio goes through the detector in flat memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "speech/live.h"
#include "test_set.h"

namespace cogil {
namespace {

using namespace speech_test;

std::string raw_bytes(const std::vector<std::int16_t>& samples) {
  std::string b;
  for (std::int16_t s : samples) {
    b += static_cast<char>(s & 0xFF);
    b += static_cast<char>((s >> 8) & 0xFF);
  }
  return b;
}

// A quiet room (low-passed noise near -60 dBFS) under the whole stream.
void add_room(std::vector<std::int16_t>& stream, std::minstd_rand& rng) {
  std::normal_distribution<double> n(0, 14);
  double low = 0;
  for (std::int16_t& s : stream) {
    low = 0.9 * low + n(rng);
    s = static_cast<std::int16_t>(std::clamp(s + low, -32768.0, 32767.0));
  }
}

struct Spoken {
  std::string text;
  double start_s, end_s;  // of the recording placed in the stream
};

TEST(Live, AStreamOfCommandsSeparatedBySilenceGivesOneResultPerCommandInOrder) {
  const std::vector<std::pair<std::string, SynthVoice>> said = {
      {"push the box to the right", calibration_voices()[0]},
      {"grasp the toy", held_out_voices()[5]},
      {"i am ready", calibration_voices()[4]},
      {"could you push the ball to the left", held_out_voices()[0]}};
  std::vector<std::int16_t> stream;
  std::vector<Spoken> placed;
  std::minstd_rand rng(7);
  stream.resize(static_cast<std::size_t>(0.8 * kRecognizerRate), 0);
  for (const auto& [text, voice] : said) {
    const Audio a = read_utterance(spoken_wav(text, voice, false));
    const double start = static_cast<double>(stream.size()) / kRecognizerRate;
    stream.insert(stream.end(), a.samples.begin(), a.samples.end());
    placed.push_back({text, start, static_cast<double>(stream.size()) / kRecognizerRate});
    stream.resize(stream.size() + kRecognizerRate, 0);
  }
  add_room(stream, rng);
  std::istringstream in(raw_bytes(stream));
  AudioStream audio(in, "test stream");
  Recognizer recognizer;
  std::vector<LiveResult> results;
  listen_live(audio, recognizer, {}, {}, [&](const LiveResult& r) {
    std::printf("result %.2f-%.2f s: \"%s\" %s\n", r.start_s, r.end_s, r.result.text.c_str(),
                r.result.reason.c_str());
    results.push_back(r);
  });
  for (const Spoken& p : placed)
    std::printf("placed %.2f-%.2f s: %s\n", p.start_s, p.end_s, p.text.c_str());
  ASSERT_EQ(results.size(), said.size());
  for (std::size_t i = 0; i < said.size(); ++i) {
    const ListenResult& r = results[i].result;
    EXPECT_TRUE(r.understood()) << said[i].first << ": " << r.reason;
    EXPECT_EQ(r.text, said[i].first);
    // The detector's utterance lies within the recording's, give or take its edges' quiet.
    EXPECT_GT(results[i].start_s, placed[i].start_s - 0.05) << said[i].first;
    EXPECT_LT(results[i].end_s, placed[i].end_s + 0.05) << said[i].first;
    EXPECT_LT(results[i].closed_s - results[i].end_s, 0.25) << said[i].first;
    std::printf("%s: %.2f-%.2f s (recording %.2f-%.2f s), understood in %.0f ms\n", r.text.c_str(),
                results[i].start_s, results[i].end_s, placed[i].start_s, placed[i].end_s,
                results[i].understand_ms);
  }
}

TEST(Live, AWavStreamOfUnknownLengthIsReadToItsEnd) {
  const Audio a = read_wav(spoken_wav("release the box", calibration_voices()[1], false));
  std::string header(44, '\0');
  {
    const std::string path = scratch_dir() + "/stream_header.wav";
    write_wav(path, {std::vector<std::int16_t>(2, 0), a.sample_rate});
    std::ifstream f(path, std::ios::binary);
    f.read(header.data(), 44);
  }
  for (int i = 40; i < 44; ++i) header[i] = '\xFF';         // as arecord writes to a pipe
  std::vector<std::int16_t> samples(a.sample_rate / 2, 0);  // half a second before the speech
  samples.insert(samples.end(), a.samples.begin(), a.samples.end());
  std::istringstream in(header + raw_bytes(samples));
  AudioStream audio(in, "stdin");
  EXPECT_TRUE(audio.is_wav());
  EXPECT_EQ(audio.sample_rate(), 22050);
  Recognizer recognizer;
  std::vector<LiveResult> results;
  listen_live(audio, recognizer, {}, {}, [&](const LiveResult& r) { results.push_back(r); });
  for (const LiveResult& r : results)
    std::printf("result %.2f-%.2f s of %.2f s: \"%s\"\n", r.start_s, r.end_s, a.seconds(),
                r.result.text.c_str());
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].result.text, "release the box");
}

TEST(Live, StreamsThatAreNotAudioOrAtARateOutOfRangeAreBadInput) {
  std::istringstream text("push the box to the right\nand more text\n");
  EXPECT_THROW(AudioStream(text, "stdin"), InputError);
  std::istringstream empty("");
  EXPECT_THROW(AudioStream(empty, "stdin"), InputError);
  const std::string noise = raw_bytes(std::vector<std::int16_t>(8000, 1234));
  for (int rate : {100, 3999, 192001}) {
    std::istringstream in(noise);
    try {
      AudioStream s(in, "stdin", rate);
      ADD_FAILURE() << "rate " << rate << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::to_string(rate)), std::string::npos) << e.what();
    }
  }
  std::istringstream riff(std::string("RIFF\x10\0\0\0WAVX", 12));
  EXPECT_THROW(AudioStream(riff, "stdin"), InputError);
  // A WAV header of 12-bit samples (8-bit ones are read: speech/wav.h).
  std::string header(44, '\0');
  const std::string path = scratch_dir() + "/header8.wav";
  write_wav(path, {std::vector<std::int16_t>(2, 0), 16000});
  std::ifstream f(path, std::ios::binary);
  f.read(header.data(), 44);
  header[34] = 12;
  std::istringstream twelve(header);
  try {
    AudioStream s(twelve, "stdin");
    ADD_FAILURE() << "12 bits accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bits per sample: 12"), std::string::npos) << e.what();
  }
}

// What the detector announces (Segmenter::tentative) and closes over `stream`, fed 10 ms at a
// time as listen_live feeds it.
struct Detected {
  std::vector<Utterance> announced, closed;
  std::vector<std::size_t> announced_before;  // how many were announced when each closed
};

Detected detect(const std::vector<std::int16_t>& stream, const VadOptions& vad) {
  Segmenter segmenter(kRecognizerRate, vad);
  Detected d;
  for (std::size_t at = 0; at < stream.size(); at += 160) {
    const std::span<const std::int16_t> chunk(stream.data() + at,
                                              std::min<std::size_t>(160, stream.size() - at));
    for (Utterance& u : segmenter.feed(chunk)) {
      d.closed.push_back(std::move(u));
      d.announced_before.push_back(d.announced.size());
    }
    if (auto u = segmenter.tentative()) d.announced.push_back(std::move(*u));
  }
  return d;
}

// Bursts of tone in a quiet room separated by pauses shorter than tail_ms, between tail_ms and
// end_ms, and longer than end_ms: every utterance the detector closes was announced once by
// tentative() with the same audio and times, a pause between tail_ms and end_ms is announced but
// closes nothing (the speaker went on), and each utterance's audio ends tail_ms after its last
// loud frame.
TEST(Live, TheDetectorAnnouncesEachEndAtItsTailWithTheAudioItWillClose) {
  const VadOptions vad;
  std::minstd_rand rng(5);
  std::normal_distribution<double> n(0, 20);
  std::vector<std::int16_t> stream(kRecognizerRate, 0);  // a second of room first
  const auto burst = [&](double seconds) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(seconds * kRecognizerRate); ++i)
      stream.push_back(static_cast<std::int16_t>(4000 * std::sin(2 * M_PI * 220 * i / 16000.0)));
  };
  const auto pause = [&](double seconds) {
    stream.resize(stream.size() + static_cast<std::size_t>(seconds * kRecognizerRate), 0);
  };
  for (double gap : {0.03, 0.12, 0.6, 0.12, 0.03, 0.6}) burst(0.4), pause(gap);
  for (std::int16_t& v : stream) v = static_cast<std::int16_t>(v + n(rng));
  const auto [announced, closed, announced_before] = detect(stream, vad);
  ASSERT_EQ(closed.size(), 2u);     // three bursts each, the 30 and 120 ms pauses inside
  ASSERT_EQ(announced.size(), 4u);  // at each 120 ms pause and at each end
  for (const Utterance& a : announced) EXPECT_EQ(a.closed_s, 0);
  for (std::size_t i = 0; i < closed.size(); ++i) {
    const Utterance& a = announced[announced_before[i] - 1];
    const Utterance& c = closed[i];
    EXPECT_EQ(a.audio.samples, c.audio.samples) << i;
    EXPECT_EQ(a.start_s, c.start_s);
    EXPECT_EQ(a.end_s, c.end_s);
    EXPECT_NEAR(c.closed_s - c.end_s, vad.end_ms / 1000, 0.011);
    // pre-roll, the speech, and the tail
    const double seconds = c.audio.seconds();
    EXPECT_NEAR(seconds, vad.pre_roll_ms / 1000 + (c.end_s - c.start_s) + vad.tail_ms / 1000, 0.011)
        << i;
    // the announcement at the 120 ms pause before it ended within the utterance, then speech
    const Utterance& dropped = announced[announced_before[i] - 2];
    EXPECT_EQ(dropped.start_s, c.start_s);
    EXPECT_LT(dropped.end_s, c.end_s - 0.5);
  }
}

// A speaker who pauses between tail_ms and end_ms inside a sentence: the utterance understood
// ahead at the pause is dropped, and the whole sentence is one result.
TEST(Live, APauseInsideASentenceDropsWhatWasUnderstoodAheadOfIt) {
  const SynthVoice voice = calibration_voices()[0];
  std::vector<std::int16_t> stream(static_cast<std::size_t>(0.8 * kRecognizerRate), 0);
  const double first_start = 0.8;
  double second_start = 0;
  for (const char* part : {"push the box", "to the right"}) {
    const Audio a = read_utterance(spoken_wav(part, voice, false));
    // espeak-ng's own silence around the words is cut, so that the pause is the one placed here
    std::size_t b = 0, e = a.samples.size();
    while (b < e && std::abs(a.samples[b]) < 300) ++b;
    while (e > b && std::abs(a.samples[e - 1]) < 300) --e;
    if (std::string(part) == "to the right") {
      stream.resize(stream.size() + static_cast<std::size_t>(0.13 * kRecognizerRate), 0);
      second_start = static_cast<double>(stream.size()) / kRecognizerRate;
    }
    stream.insert(stream.end(), a.samples.begin() + b, a.samples.begin() + e);
  }
  stream.resize(stream.size() + kRecognizerRate, 0);
  std::minstd_rand rng(9);
  add_room(stream, rng);
  const Detected detected = detect(stream, {});  // the pause is one the detector announces
  ASSERT_EQ(detected.announced.size(), 2u);
  EXPECT_LT(detected.announced[0].end_s, second_start);
  std::istringstream in(raw_bytes(stream));
  AudioStream audio(in, "test stream");
  Recognizer recognizer;
  std::vector<LiveResult> results;
  listen_live(audio, recognizer, {}, {}, [&](const LiveResult& r) { results.push_back(r); });
  for (const LiveResult& r : results)
    std::printf("result %.2f-%.2f s: \"%s\" %s\n", r.start_s, r.end_s, r.result.text.c_str(),
                r.result.reason.c_str());
  ASSERT_EQ(results.size(), 1u);
  EXPECT_LT(results[0].start_s, first_start + 0.05);
  EXPECT_GT(results[0].end_s, second_start + 0.3);
  EXPECT_EQ(results[0].result.text, "push the box to the right");
}

// An hour of audio straight into the detector: a quiet room with a 1.2 s burst shaped like a
// word every 6 s, and one 90 s stretch of speech-like sound without a pause (a 220 Hz tone,
// 150 ms on, 50 ms off). Decoding an hour would take many minutes
// here, so the recogniser is left out; what is measured is what grows with the stream.
TEST(Live, AnHourOfAudioGoesThroughTheDetectorInFlatMemory) {
  Segmenter segmenter(kRecognizerRate);
  std::minstd_rand rng(3);
  std::normal_distribution<double> n(0, 1);
  std::vector<std::int16_t> chunk(kRecognizerRate);  // one second at a time
  std::size_t most = 0, utterances = 0, longest = 0;
  const int hour = 3600;
  for (int second = 0; second < hour; ++second) {
    const bool loud_stretch = second >= 1800 && second < 1890;
    for (int i = 0; i < kRecognizerRate; ++i) {
      const double t = (second % 6) + static_cast<double>(i) / kRecognizerRate;
      double v = 20 * n(rng);
      if (loud_stretch)
        v += std::fmod(t, 0.2) < 0.15 ? 4000 * std::sin(2 * M_PI * 220 * t) : 0;
      else if (t >= 2 && t < 3.2)
        v += 4000 * std::sin(2 * M_PI * 220 * t) * std::sin(M_PI * (t - 2) / 1.2);
      chunk[static_cast<std::size_t>(i)] =
          static_cast<std::int16_t>(std::clamp(v, -32768.0, 32767.0));
    }
    for (const Utterance& u : segmenter.feed(chunk)) {
      ++utterances;
      longest = std::max(longest, u.audio.samples.size());
    }
    most = std::max(most, segmenter.buffered_samples());
  }
  if (segmenter.finish()) ++utterances;
  // 600 bursts; the stretch covers 15 of them and is cut at 60 s into two utterances.
  EXPECT_EQ(utterances, 600u - 15u + 2u);
  EXPECT_LE(most, segmenter.capacity_bound());
  EXPECT_LE(longest, static_cast<std::size_t>((kMaxUtteranceSeconds + 0.3) * kRecognizerRate));
  std::printf("an hour: %zu utterances, at most %zu samples held (bound %zu)\n", utterances, most,
              segmenter.capacity_bound());
}

}  // namespace
}  // namespace cogil
