// speech: PocketSphinx decoding of 16 kHz audio with the command grammar, plus an unconstrained
// phone-loop pass over the same audio whose score tells fitting speech from speech the grammar
// merely forces into some sentence. PocketSphinx's headers stay inside recognizer.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "speech/mllr.h"

namespace cogil {

// PocketSphinx's model folder for US English (acoustic model "en-us", cmudict-en-us.dict);
// from pkg-config at build time.
std::string default_model_dir();

// PocketSphinx's own -topn: Gaussians scored a codebook by the runner-up's decoders.
inline constexpr int kChoiceTopGaussians = 4;

struct RecognizerOptions {
  std::string model_dir = default_model_dir();
  std::string jsgf;                     // empty: command_jsgf()
  std::vector<std::string> extra_args;  // more PocketSphinx options: {"-beam", "1e-40"}
  // The MLLR transform of the model's means (mllr.h): by default the calibration voices' shift
  // (only for the default model_dir: it is the en-us model's); a speaker's (estimate_mllr,
  // adaptation.h, composed with that shift); "": the model as it is.
  std::string mllr = calibration_voices_mllr();
  // When the grammar pass finds no sentence, it is decoded again with its beams this many times
  // wider (1: no retry). choose() uses these beams too.
  double retry_widening = 1e20;
  // The grammar's words also in the pronunciations of other accents (pronunciation.h); only
  // for the default grammar (`jsgf` empty).
  bool accents = true;
  // Gaussians of each of the model's codebooks scored in every frame by the grammar and phone-loop
  // passes (PocketSphinx's -topn; the runner-up's decoders keep kChoiceTopGaussians). Chosen on the
  // calibration voices; more understands voices the model fits badly (README "Speech"). >= 1.
  int top_gaussians = 16;
};

// One word of the grammar's best sentence. Scores are acoustic log-likelihoods in nats.
struct WordScore {
  std::string word;                     // dictionary spelling
  int first_frame = 0, last_frame = 0;  // 10 ms frames, inclusive
  double grammar_score = 0;             // of the word's phones on the grammar's path
  double phone_loop_score = 0;          // of the phone loop's best phones over the same frames
  int phones = 1;                       // in the pronunciation the grammar's path took
  std::string entry;                    // that pronunciation's dictionary entry: "the(2)"
  int frames() const { return last_frame - first_frame + 1; }
  double gap_per_frame() const { return (phone_loop_score - grammar_score) / frames(); }
};

struct Alternative {
  std::string sentence;
  double margin = 0;
};

struct Choice {
  std::string sentence;       // dictionary spelling
  double acoustic_score = 0;  // of the whole path, silences included, nats
};

struct Decoding {
  std::string hypothesis;  // the grammar's best sentence, dictionary spelling; "" if none
  std::vector<WordScore> words;
  int frames = 0;               // frames decoded
  double grammar_score = 0;     // the grammar's whole best path (silences included)
  double phone_loop_score = 0;  // the best phone sequence, any phones, same frames
  double decode_ms = 0;         // wall time of both passes
  // Other sentences of another meaning with how much worse their acoustic score is than the
  // best path's, in nats (negative: the other fits the sound better); filled by
  // find_runner_up (listen.h), not by decode().
  std::vector<Alternative> alternatives;

  int word_frames() const;
  // How much worse than free phones the grammar explains the frames of its words, per frame:
  // near 0 for a sentence of the grammar, large for off-task speech forced into a sentence.
  double gap_per_frame() const;
  // The same for the word that fits worst (one wrong word in an otherwise fitting sentence).
  double worst_word_gap() const;
  // How well the acoustic model fits this voice at all: the phone loop's score per frame
  // (nats, <= 0; lower for a voice, speed or room the model knows less).
  double phone_loop_per_frame() const { return frames ? phone_loop_score / frames : 0.0; }
  // The acceptance score: gap_per_frame() less the voice's misfit -phone_loop_per_frame(). A
  // voice the model fits badly widens the gap of every sentence it says, grammatical or not;
  // the misfit takes most of that widening out (README "Speech").
  double normalized_gap() const { return gap_per_frame() + phone_loop_per_frame(); }
};

// Owns one decoder; not thread-safe (use one per thread). Movable, not copyable.
class Recognizer {
 public:
  // Throws std::runtime_error naming what is missing: the model files, a grammar word the
  // dictionary does not know, or a grammar PocketSphinx rejects.
  explicit Recognizer(RecognizerOptions options = {});
  ~Recognizer();
  Recognizer(Recognizer&&) noexcept;
  Recognizer& operator=(Recognizer&&) noexcept;
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  // With `sentence` (dictionary spelling, words of the grammar) the grammar pass is held to that
  // one sentence: its fit to audio of known text.
  Decoding decode(std::span<const std::int16_t> samples_16k, const std::string& sentence = "");

  // The one of `sentences` (dictionary spelling) that fits the audio best, by the grammar pass
  // held to them alone (no phone loop; the retry's beams; every senone scored in every frame, so
  // that scores from different calls on the same audio compare); nullopt if none survives.
  std::optional<Choice> choose(std::span<const std::int16_t> samples_16k,
                               const std::vector<std::string>& sentences);
  // choose(first) and choose(second) at the same time, on two decoders.
  std::pair<std::optional<Choice>, std::optional<Choice>> choose_both(
      std::span<const std::int16_t> samples_16k, const std::vector<std::string>& first,
      const std::vector<std::string>& second);

  // Whether its dictionary holds the accent variants (RecognizerOptions::accents, with the
  // default grammar).
  bool accents() const;
  const std::string& mllr() const;  // the transform it was made with

 private:
  struct Decoder;
  std::unique_ptr<Decoder> decoder_;
};

// The words of `words` that the pronunciation dictionary at `dict_path` does not list.
std::vector<std::string> missing_words(const std::string& dict_path,
                                       const std::vector<std::string>& words);

}  // namespace cogil
