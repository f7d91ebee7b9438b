// speech: calibration to one speaker (`cogil listen --calibrate DIR`): a few recordings of known
// sentences move the acceptance thresholds to where that speaker's sentences lie and, with
// --adapt, adapt the acoustic model to the speaker (MLLR, adaptation.h); the result is kept in a
// small JSON file that `listen` and `dialogue` read (--speaker FILE).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/json_field.h"
#include "speech/adaptation.h"
#include "speech/listen.h"

namespace cogil {

struct CalibrationRecording {
  std::string wav;   // path
  std::string text;  // the sentence said, written spelling
};

// The recordings of DIR: its .wav files, each sentence from DIR/key.txt (lines "FILE.wav
// sentence", '#' comments) or, without a key file, from the file's name ("push_the_box.wav").
// Throws InputError naming the folder or the key's line: no .wav files, a key line naming a file
// that is not there, a .wav the key does not list, or a name or key text that is not a sentence
// of the grammar (the set then has no key).
std::vector<CalibrationRecording> read_calibration_set(const std::string& dir);

struct CalibratedSentence {
  std::string wav, text, heard;
  double normalized_gap = 0;  // of the known sentence, aligned to the audio
};

struct SpeakerProfile {
  ListenOptions options;
  // The speaker's MLLR transform (composed with the recogniser's own); "" when the model was not
  // adapted to the speaker.
  std::string mllr;
  bool accents = true;  // measured with the accent variants' dictionary (RecognizerOptions)
  bool shift = true;    // measured with the calibration voices' shift (mllr.h; --no-shift: false)
  double normalized_gap_median = 0;  // over the speaker's known sentences
  std::vector<CalibratedSentence> sentences;
};

// The speaker's thresholds: each recording's normalized gap with the grammar held to its known
// sentence; max_normalized_gap becomes the median plus kGapSpread, never below `base`'s nor more
// than kMaxGapRaise above it; confirm_margin stays. With `adapt`, the model is first adapted to
// the recordings (their pronunciations as `recognizer` aligns them), and the gaps are measured
// with the adapted model, which `listen` then uses. Throws std::runtime_error when adapting fails.
SpeakerProfile calibrate_speaker(Recognizer& recognizer,
                                 const std::vector<CalibrationRecording>& recordings,
                                 const ListenOptions& base = {},
                                 const std::optional<MllrOptions>& adapt = std::nullopt);

// How far above a voice's median normalized gap its commands reach: the 95th percentile of the
// calibration voices' commands less their voice's median (1.21; the 99th is 1.63, but off-task
// speech of the held-out voices starts 0.8 above their median).
inline constexpr double kGapSpread = 1.2;
// The most a calibration may raise max_normalized_gap above the default: beyond it off-task
// speech of any voice starts to pass.
inline constexpr double kMaxGapRaise = 1.0;

Json to_json(const SpeakerProfile& profile);
// Writes / reads the profile file. Reading throws InputError naming the file and the field.
void write_speaker_profile(const std::string& path, const SpeakerProfile& profile);

// What a profile file gives `listen` and `dialogue`: the thresholds and the recogniser's options
// (the speaker's MLLR transform, if any).
struct Speaker {
  ListenOptions listen;
  RecognizerOptions recognizer;
  // listen()'s shared recogniser serves this speaker: the default transform and dictionary.
  bool default_recognizer() const {
    return recognizer.mllr == calibration_voices_mllr() && recognizer.accents;
  }
};
Speaker read_speaker(const std::string& path);

}  // namespace cogil
