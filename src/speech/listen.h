// speech: from a recorded utterance to a parsed command (CONTRACT.md's `cogil listen`), with
// "not understood" for silence, noise and speech that is not a command of the grammar.
#pragma once

#include <optional>
#include <string>

#include "core/json_field.h"
#include "language/command.h"
#include "language/dialogue.h"
#include "speech/recognizer.h"
#include "speech/wav.h"

namespace cogil {

// Loudness of the 10 ms frames of an utterance, in dB relative to full scale.
struct Levels {
  double loudest_dbfs = -120;  // the 98th-percentile frame: speech if there is any
  double floor_dbfs = -120;    // the 10th-percentile frame: the background
};
Levels measure_levels(const Audio& audio);

// Thresholds. The gap's 2.5 nats per frame lies above every command of the espeak-ng test set
// (largest 2.39, median 0.61) and below all but 6 of its 160 off-task utterances (median 3.8); on
// eight voices the test set does not use, commands reach 2.4-3.0 while off-task speech starts at
// 2.34 (1 of 96 accepted): a compromise for voices it was not calibrated on.
struct ListenOptions {
  double min_loudest_dbfs = -50;   // quieter than this is silence
  double min_contrast_db = 10;     // loudest minus floor: less is steady noise, not speech
  double max_gap_per_frame = 2.5;  // Decoding::gap_per_frame above this: not a grammar sentence
};

enum class Rejection { none, silence, steady_noise, no_sentence, off_grammar, unparsable };
const char* to_string(Rejection rejection);

struct ListenResult {
  std::string text;                // the decoded sentence in written spelling ("yo-yo")
  std::optional<Command> command;  // a command of eqs 52-53, or ...
  std::optional<DialogueCue> cue;  // ... a cue of the learning dialogue (Appendix E)
  Rejection rejection = Rejection::none;
  std::string reason;  // why not understood, one sentence
  Decoding decoding;
  Levels levels;
  bool understood() const { return command.has_value() || cue.has_value(); }
};

// Decodes the audio (resampled to 16 kHz if need be) with `recognizer` and decides whether it
// was a command: silence and steady noise by level, then the grammar's fit (Decoding).
ListenResult understand(Recognizer& recognizer, const Audio& audio,
                        const ListenOptions& options = {});

// Reads the WAV (read_utterance: throws InputError for bad files) and understands it with a
// recogniser built on first use and shared by later calls, one call at a time.
ListenResult listen(const std::string& wav_path, const ListenOptions& options = {});

// {"text", "understood", "parsed" (to_json(Command) or null), "cue" ({"kind", "ordinal"} or
//  null), "rejection", "reason",
//  "scores": {"gap_per_frame", "grammar", "phone_loop", "frames", "word_frames", "decode_ms",
//             "loudest_dbfs", "floor_dbfs"}}
Json to_json(const ListenResult& result);

}  // namespace cogil
