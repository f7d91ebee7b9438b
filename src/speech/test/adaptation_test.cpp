// Speaker adaptation (issue 15): PocketSphinx's quantized mixture weights read back as
// distributions, and an MLLR transform estimated by SphinxTrain's tools from five sentences of a
// held-out voice that PocketSphinx loads and that fits those sentences better than the model did.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "speech/adaptation.h"
#include "speech/jsgf.h"
#include "speech/mllr.h"
#include "speech/recognizer.h"
#include "speech/wav.h"
#include "test_set.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;
using namespace speech_test;

// Five clean sentences of `voice` (every seventh covering sentence), each aligned to its text by
// `recognizer`; their texts in `known`.
std::vector<AdaptationSentence> five_aligned(Recognizer& recognizer, const SynthVoice& voice,
                                             std::vector<std::string>& known) {
  const std::vector<Sentence> commands = covering_sentences();
  std::vector<AdaptationSentence> five;
  for (std::size_t i = 0; i < 5; ++i) {
    known.push_back(dictionary_text(commands[i * 7].text));
    const Audio a = read_utterance(spoken_wav(commands[i * 7].text, voice, false));
    AdaptationSentence s{a.samples, {}};
    for (const WordScore& w : recognizer.decode(a.samples, known.back()).words)
      s.entries.push_back(w.entry);
    five.push_back(s);
  }
  return five;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(Adaptation, MixtureWeightsFromTheSendumpAreEachSenonesDistributions) {
  const fs::path sendump = fs::path(default_model_dir()) / "en-us" / "sendump";
  const std::string out = scratch_dir() + "/mixture_weights";
  write_mixture_weights(sendump.string(), out);
  const std::string file = read_bytes(out);
  ASSERT_EQ(file.rfind("s3\n", 0), 0u);
  const std::size_t data = file.find("endhdr\n") + 7;
  ASSERT_EQ(data % 4, 0u) << "the data start on 4 bytes";
  std::uint32_t head[5];
  std::memcpy(head, file.data() + data, sizeof head);
  EXPECT_EQ(head[0], 0x11223344u);
  const std::uint32_t senones = head[1], features = head[2], codewords = head[3];
  EXPECT_EQ(features, 3u);  // the model's three streams (feat.params -svspec)
  ASSERT_EQ(head[4], senones * features * codewords);
  ASSERT_EQ(file.size(), data + sizeof head + 4 * std::size_t{head[4]});
  std::vector<float> w(head[4]);
  std::memcpy(w.data(), file.data() + data + sizeof head, 4 * w.size());
  // Quantized weights of one senone and stream sum to one within the quantization (8 bits of a
  // log base 1.0001 shifted by 10: about 11 % a step, rounded down). A wrong layout would sum a
  // codeword's weights over senones instead.
  double lowest = 2, highest = 0;
  for (std::size_t row = 0; row < std::size_t{senones} * features; ++row) {
    double sum = 0;
    for (std::size_t c = 0; c < codewords; ++c) {
      const float v = w[row * codewords + c];
      ASSERT_TRUE(v > 0 && v <= 1) << row << " " << c << " " << v;
      sum += v;
    }
    lowest = std::min(lowest, sum), highest = std::max(highest, sum);
  }
  EXPECT_GT(lowest, 0.8);
  EXPECT_LE(highest, 1.0 + 1e-6);
  std::printf("%u senones x %u streams x %u codewords, sums %.3f-%.3f\n", senones, features,
              codewords, lowest, highest);

  const std::string truncated = scratch_dir() + "/sendump.truncated";
  std::ofstream(truncated, std::ios::binary) << read_bytes(sendump).substr(0, 4000);
  try {
    write_mixture_weights(truncated, out);
    FAIL() << "a truncated sendump was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(truncated), std::string::npos) << e.what();
  }
}

// The numbers of a transform file, in order.
std::vector<double> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(Adaptation, TheTransformFitsTheSentencesItWasEstimatedOnBetter) {
  ASSERT_EQ(missing_adaptation_tool(), "") << "make build installs sphinxtrain";
  const SynthVoice voice = held_out_voices()[6];  // flite awb: the model fits it least
  RecognizerOptions raw;  // the model's own means, which estimate_mllr moves without a base
  raw.mllr.clear();
  Recognizer plain(raw);
  std::vector<std::string> known;
  const std::vector<AdaptationSentence> five = five_aligned(plain, voice, known);
  for (const AdaptationSentence& s : five) ASSERT_FALSE(s.entries.empty());
  for (const bool full : {true, false}) {
    MllrOptions how;
    how.full = full;
    const std::string mllr = estimate_mllr(default_model_dir(), five, how);
    // One class, three streams of 13: a 13 x 13 matrix, a shift and a variance scale each.
    const std::vector<double> v = numbers(mllr);
    ASSERT_EQ(v.size(), 2u + 3 * (1 + 13 * 13 + 13 + 13)) << mllr;
    EXPECT_EQ(v[0], 1);
    EXPECT_EQ(v[1], 3);
    double off_identity = 0;
    for (int s = 0; s < 3; ++s)
      for (int r = 0; r < 13; ++r)
        for (int c = 0; c < 13; ++c)
          off_identity =
              std::max(off_identity, std::abs(v[3 + s * 196 + r * 13 + c] - (r == c ? 1 : 0)));
    if (full) {
      EXPECT_GT(off_identity, 1e-3) << "a full transform moves the matrix";
    } else {
      EXPECT_LT(off_identity, 1e-9) << "a shift only keeps the matrix the identity";
    }
    // MLLR maximizes the likelihood of the adaptation data: the known sentences, each held to
    // its text, fit the adapted model better in total (PocketSphinx's path score, which counts
    // each frame against the frame's best senone).
    RecognizerOptions options;
    options.mllr = mllr;
    Recognizer adapted(options);
    double before = 0, after = 0;
    for (std::size_t i = 0; i < five.size(); ++i) {
      before += plain.decode(five[i].samples_16k, known[i]).grammar_score;
      after += adapted.decode(five[i].samples_16k, known[i]).grammar_score;
    }
    std::printf("%s: the five sentences' path score %.0f -> %.0f nats\n", full ? "full" : "shift",
                before, after);
    EXPECT_GT(after, before);
  }
}

TEST(Adaptation, ASentenceNoDictionaryEntryNamesIsAnError) {
  AdaptationSentence s{std::vector<std::int16_t>(16000, 0), {"notaword(7)"}};
  try {
    estimate_mllr(default_model_dir(), {s});
    FAIL() << "estimated from an unknown word";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("notaword(7)"), std::string::npos) << e.what();
  }
}

// On a base transform (the recogniser's default shift) the speaker's transform is estimated from
// the means the base moved and composed with it: still a shift, not the base, and the five
// sentences fit it better than the base alone.
TEST(Adaptation, OnABaseTheSpeakersTransformIsComposedWithIt) {
  const SynthVoice voice = held_out_voices()[6];  // flite awb
  Recognizer shifted;                             // the default: the calibration voices' shift
  ASSERT_EQ(shifted.mllr(), calibration_voices_mllr());
  std::vector<std::string> known;
  const std::vector<AdaptationSentence> five = five_aligned(shifted, voice, known);
  MllrOptions how;
  how.base = shifted.mllr();
  const std::string mllr = estimate_mllr(default_model_dir(), five, how);
  const MllrTransform t = parse_mllr(mllr), base = calibration_voices_shift();
  ASSERT_EQ(t.streams.size(), 3u);
  double moved = 0;
  for (int s = 0; s < 3; ++s) {
    EXPECT_TRUE(t.streams[s].a.isIdentity(1e-9));
    moved = std::max(moved, (t.streams[s].b - base.streams[s].b).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(moved, 1e-3);
  // Without the composition the speaker's shift alone would be applied to the model's own means.
  MllrTransform alone = t;
  for (int s = 0; s < 3; ++s) alone.streams[s].b -= base.streams[s].b;
  const auto score = [&](const std::string& transform) {
    RecognizerOptions options;
    options.mllr = transform;
    Recognizer r(options);
    double sum = 0;
    for (std::size_t i = 0; i < five.size(); ++i)
      sum += r.decode(five[i].samples_16k, known[i]).grammar_score;
    return sum;
  };
  const double before = score(shifted.mllr()), after = score(mllr),
               uncomposed = score(to_text(alone));
  std::printf("on the shift: the five sentences' path score %.0f -> %.0f nats (%.0f uncomposed)\n",
              before, after, uncomposed);
  EXPECT_GT(after, before);
  EXPECT_GT(after, uncomposed);
}

// bw's backward pass underflowed at the widest beam on "drop the object to the left" in two
// calibration voices and aborted on the whole set; the narrower beams are tried in turn.
TEST(Adaptation, ASentenceWhoseBackwardPassUnderflowsStillAdapts) {
  RecognizerOptions raw;  // the model's own means, as when it aborted
  raw.mllr.clear();
  Recognizer recognizer(raw);
  const std::string text = "drop the object to the left";
  for (const SynthVoice& voice : calibration_voices()) {
    const Audio a = read_utterance(spoken_wav(text, voice, false));
    AdaptationSentence s{a.samples, {}};
    for (const WordScore& w : recognizer.decode(a.samples, dictionary_text(text)).words)
      s.entries.push_back(w.entry);
    ASSERT_FALSE(s.entries.empty()) << voice.label();
    EXPECT_NO_THROW(estimate_mllr(default_model_dir(), {s})) << voice.label();
  }
}

}  // namespace
}  // namespace cogil
