// speech: from a recorded utterance to a parsed command (CONTRACT.md's `cogil listen`), with
// "not understood" for silence, noise and speech that is not a command of the grammar.
#pragma once

#include <optional>
#include <span>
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

// Thresholds. max_normalized_gap is set on the calibration voices (test_set.h: four espeak-ng
// Klatt voices and flite's kal16, clean and in 15 dB noise): above all but 0.5 % of their
// commands, below all but 2 of their 156 off-task sentences that the grammar could fit. A
// speaker's calibration (speaker.h) moves it and confirm_margin.
struct ListenOptions {
  double min_loudest_dbfs = -50;    // quieter than this is silence
  double min_contrast_db = 10;      // loudest minus floor: less is steady noise, not speech
  double max_normalized_gap = 0.9;  // Decoding::normalized_gap above this: not a grammar sentence
  // A runner-up sentence with another meaning within this many nats of the best: ask.
  double confirm_margin = 8;
  // Look for the runner-up of an accepted sentence (find_runner_up): about five times the cost of
  // the decoding itself. Off, `confirm` is never set.
  bool runner_up = true;
};

enum class Rejection { none, silence, steady_noise, no_sentence, off_grammar, unparsable };
const char* to_string(Rejection rejection);

struct ListenResult {
  std::string text;                // the decoded sentence in written spelling ("yo-yo")
  std::optional<Command> command;  // a command of eqs 52-53, or ...
  std::optional<DialogueCue> cue;  // ... a cue of the learning dialogue (Appendix E), or ...
  std::optional<bool> answer;      // ... "yes" or "no", the answer to "did you say ...?"
  Rejection rejection = Rejection::none;
  std::string reason;  // why not understood, one sentence
  // The best other sentence of the n-best list that parses to another command or cue (written
  // spelling; "" if none), and its distance in nats below the best.
  std::string runner_up;
  double runner_up_margin = 0;
  bool confirm = false;  // understood, but the runner-up is within confirm_margin: ask first
  Decoding decoding;
  Levels levels;
  bool understood() const { return command || cue || answer; }
};

// Decodes the audio (resampled to 16 kHz if need be) with `recognizer` and decides whether it
// was a command: silence and steady noise by level, then the grammar's fit (Decoding).
ListenResult understand(Recognizer& recognizer, const Audio& audio,
                        const ListenOptions& options = {});

// The decision alone, on a decoding made already: understand() is decode() then judge().
bool is_speech_level(const Levels& levels, const ListenOptions& options);
ListenResult judge(Decoding decoding, const Levels& levels, const ListenOptions& options);

// The sentences of the grammar (dictionary spelling) that differ from `hypothesis` in one word
// and mean something else (another goal, object, direction, cue or answer): "drop the toy" for
// "grasp the toy".
std::vector<std::string> one_word_neighbours(const std::string& hypothesis);

// The runner-up of a decoding: the best-fitting of its one-word neighbours, by a pass held to
// them (pruned: it found the best one in 35 of 40 confusable utterances), as
// decoding.alternatives, its margin the hypothesis's acoustic score alone less the neighbour's.
// understand() calls it for speech the gap accepts; a sentence that differs in more than one
// word is not looked for.
void find_runner_up(Recognizer& recognizer, std::span<const std::int16_t> samples_16k,
                    Decoding& decoding);

// "yes" -> true, "no" -> false, else nullopt.
std::optional<bool> parse_answer(const std::string& text);

// Reads the WAV (read_utterance: throws InputError for bad files) and understands it with a
// recogniser built on first use and shared by later calls, one call at a time.
ListenResult listen(const std::string& wav_path, const ListenOptions& options = {});

// {"text", "understood", "parsed" (to_json(Command) or null), "answer" ("yes", "no" or null), "cue"
// ({"kind", "ordinal"} or
//  null), "rejection", "reason",
//  "runner_up" (text or null), "runner_up_margin", "confirm",
//  "scores": {"normalized_gap", "phone_loop_per_frame", "gap_per_frame", "grammar", "phone_loop",
//  "frames", "word_frames", "decode_ms",
//             "loudest_dbfs", "floor_dbfs"}}
Json to_json(const ListenResult& result);

}  // namespace cogil
