// speech: adaptation of the acoustic model to one speaker by maximum likelihood linear regression
// (MLLR, Leggetter and Woodland 1995) of its Gaussian means, estimated from a few recordings of
// known sentences with SphinxTrain's own tools (sphinx_fe, bw, mllr_solve): CMU Sphinx's
// adaptation procedure. PocketSphinx applies the transform when it loads the model (-mllr).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cogil {

// One recording for adaptation: 16 kHz samples and the pronunciations the recogniser aligned
// to them, as dictionary entries ("the(2)").
struct AdaptationSentence {
  std::vector<std::int16_t> samples_16k;
  std::vector<std::string> entries;
};

struct MllrOptions {
  // A full matrix and a shift per feature stream (13 x 14 numbers each), or the shift alone (13):
  // on the calibration voices the full matrix lost 5 of 670 commands and the shift none, so the
  // shift is the default (README "Speech").
  bool full = false;
  // The transform the recogniser applies already (RecognizerOptions::mllr): the means are moved
  // by it before the counts are taken, and the result is the speaker's transform composed with it.
  std::string base;
};

// The programs estimate_mllr runs (SphinxTrain's in its library folder, the rest on PATH); ""
// when all are there, else the first one missing.
std::string missing_adaptation_tool();

// The MLLR transform (PocketSphinx's -mllr file format) for the model in `model_dir` (the
// folder holding en-us/ and cmudict-en-us.dict) from `sentences`. Throws std::runtime_error
// naming the program that failed and the last line it wrote.
std::string estimate_mllr(const std::string& model_dir,
                          const std::vector<AdaptationSentence>& sentences,
                          const MllrOptions& options = {});

// SphinxTrain's mixture_weights file from PocketSphinx's quantized `sendump` (each weight an
// 8-bit log base 1.0001, shifted): bw needs the weights, PocketSphinx's models ship only these.
// Throws std::runtime_error naming the file for a format it does not know.
void write_mixture_weights(const std::string& sendump, const std::string& out);

}  // namespace cogil
