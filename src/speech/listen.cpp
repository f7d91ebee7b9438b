#include "speech/listen.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

#include "core/error.h"
#include "speech/jsgf.h"
#include "speech/resample.h"

namespace cogil {

Levels measure_levels(const Audio& audio) {
  const std::size_t frame = static_cast<std::size_t>(audio.sample_rate / 100);
  std::vector<double> db;
  for (std::size_t at = 0; at + frame <= audio.samples.size(); at += frame) {
    double energy = 0;
    for (std::size_t i = at; i < at + frame; ++i)
      energy += double(audio.samples[i]) * audio.samples[i];
    db.push_back(10 * std::log10(energy / frame / (32768.0 * 32768.0) + 1e-12));
  }
  Levels levels;
  if (db.empty()) return levels;
  std::sort(db.begin(), db.end());
  auto percentile = [&db](double p) { return db[static_cast<std::size_t>(p * (db.size() - 1))]; };
  levels.loudest_dbfs = percentile(0.98);
  levels.floor_dbfs = percentile(0.10);
  return levels;
}

namespace {

// Whether `text` means what `heard` understood (same goal, object and direction, or the same
// cue); nullopt when it is no whole sentence of the grammar (an n-best path cut short).
std::optional<bool> same_meaning(const ListenResult& heard, const std::string& text) {
  if (const auto cue = parse_dialogue_cue(text))
    return heard.cue && heard.cue->kind == cue->kind && heard.cue->ordinal == cue->ordinal;
  const Expected<Command> c = try_parse_command(text);
  if (!c) return std::nullopt;
  return heard.command && heard.command->goal == c->goal && heard.command->object == c->object &&
         heard.command->direction == c->direction;
}

// What a sentence (written spelling) asks for, as a key that two sentences of the same meaning
// share; nullopt when it is no whole sentence of the grammar.
std::optional<std::string> meaning_of(const std::string& text) {
  if (const auto answer = parse_answer(text)) return *answer ? "yes" : "no";
  if (const auto cue = parse_dialogue_cue(text))
    return std::string("cue ") + to_string(cue->kind) + " " + std::to_string(cue->ordinal);
  const Expected<Command> c = try_parse_command(text);
  if (!c) return std::nullopt;
  return "command " + c->goal + "|" + c->object + "|" +
         std::to_string(static_cast<int>(c->direction));
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

std::vector<std::string> one_word_neighbours(const std::string& hypothesis) {
  const std::optional<std::string> meaning = meaning_of(written_text(hypothesis));
  std::vector<std::string> words = split_words(hypothesis), found;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string original = words[i];
    for (const std::string& w : grammar_words()) {
      if (w == original) continue;
      words[i] = w;
      std::string candidate;
      for (const std::string& x : words) candidate += (candidate.empty() ? "" : " ") + x;
      const std::optional<std::string> other = meaning_of(written_text(candidate));
      if (other && other != meaning) found.push_back(candidate);
    }
    words[i] = original;
  }
  return found;
}

void find_runner_up(Recognizer& recognizer, std::span<const std::int16_t> samples_16k,
                    Decoding& decoding) {
  decoding.alternatives.clear();
  if (decoding.hypothesis.empty()) return;
  // The best-fitting neighbour by one pass over all of them, beside the hypothesis alone: their
  // scores compare (Recognizer::choose).
  const auto [best, other] = recognizer.choose_both(samples_16k, {decoding.hypothesis},
                                                    one_word_neighbours(decoding.hypothesis));
  if (other && best)
    decoding.alternatives.push_back(
        {other->sentence, best->acoustic_score - other->acoustic_score});
}

const char* to_string(Rejection rejection) {
  switch (rejection) {
    case Rejection::none:
      return "none";
    case Rejection::silence:
      return "silence";
    case Rejection::steady_noise:
      return "steady_noise";
    case Rejection::no_sentence:
      return "no_sentence";
    case Rejection::off_grammar:
      return "off_grammar";
    case Rejection::unparsable:
      return "unparsable";
  }
  return "?";
}

ListenResult understand(Recognizer& recognizer, const Audio& input, const ListenOptions& options) {
  Audio resampled;
  if (input.sample_rate != kRecognizerRate)
    resampled = {resample(input.samples, input.sample_rate, kRecognizerRate), kRecognizerRate};
  const Audio& audio = input.sample_rate == kRecognizerRate ? input : resampled;
  const Levels levels = measure_levels(audio);
  if (is_speech_level(levels, options)) {
    Decoding decoding = recognizer.decode(audio.samples);
    if (options.runner_up && decoding.normalized_gap() <= options.max_normalized_gap)
      find_runner_up(recognizer, audio.samples, decoding);
    return judge(std::move(decoding), levels, options);
  }
  return judge({}, levels, options);
}

bool is_speech_level(const Levels& levels, const ListenOptions& options) {
  return levels.loudest_dbfs >= options.min_loudest_dbfs &&
         levels.loudest_dbfs - levels.floor_dbfs >= options.min_contrast_db;
}

ListenResult judge(Decoding decoding, const Levels& levels, const ListenOptions& options) {
  ListenResult r;
  r.levels = levels;
  r.decoding = std::move(decoding);
  auto reject = [&r](Rejection why, std::string reason) {
    r.rejection = why;
    r.reason = std::move(reason);
    return r;
  };
  if (r.levels.loudest_dbfs < options.min_loudest_dbfs)
    return reject(Rejection::silence, "nothing was said (the recording is silent)");
  if (r.levels.loudest_dbfs - r.levels.floor_dbfs < options.min_contrast_db)
    return reject(Rejection::steady_noise, "nothing was said (only steady background noise)");
  r.text = written_text(r.decoding.hypothesis);
  if (r.text.empty())
    return reject(Rejection::no_sentence, "no command of the grammar fits what was said");
  if (r.decoding.normalized_gap() > options.max_normalized_gap)
    return reject(Rejection::off_grammar, "what was said does not sound like \"" + r.text + "\"");
  if ((r.answer = parse_answer(r.text))) return r;
  if (!(r.cue = parse_dialogue_cue(r.text))) {
    const Expected<Command> command = try_parse_command(r.text);
    if (!command) return reject(Rejection::unparsable, command.error());
    r.command = *command;
  }
  for (const Alternative& a : r.decoding.alternatives) {
    const std::string text = written_text(a.sentence);
    if (!same_meaning(r, text).value_or(true)) {
      r.runner_up = text;
      r.runner_up_margin = a.margin;
      r.confirm = a.margin < options.confirm_margin;
      break;
    }
  }
  return r;
}

std::optional<bool> parse_answer(const std::string& text) {
  if (text == "yes") return true;
  if (text == "no") return false;
  return std::nullopt;
}

ListenResult listen(const std::string& wav_path, const ListenOptions& options) {
  const Audio audio = read_utterance(wav_path);
  static std::mutex busy;
  const std::lock_guard lock(busy);
  static Recognizer recognizer;
  return understand(recognizer, audio, options);
}

Json to_json(const ListenResult& r) {
  const Decoding& d = r.decoding;
  return {
      {"text", r.text},
      {"understood", r.understood()},
      {"parsed", r.command ? to_json(*r.command) : Json()},
      {"answer", r.answer ? Json(*r.answer ? "yes" : "no") : Json()},
      {"cue", r.cue ? Json{{"kind", to_string(r.cue->kind)}, {"ordinal", r.cue->ordinal}} : Json()},
      {"rejection", to_string(r.rejection)},
      {"reason", r.reason},
      {"runner_up", r.runner_up.empty() ? Json() : Json(r.runner_up)},
      {"runner_up_margin", r.runner_up_margin},
      {"confirm", r.confirm},
      {"scores",
       {{"normalized_gap", d.normalized_gap()},
        {"phone_loop_per_frame", d.phone_loop_per_frame()},
        {"gap_per_frame", d.gap_per_frame()},
        {"grammar", d.grammar_score},
        {"phone_loop", d.phone_loop_score},
        {"frames", d.frames},
        {"word_frames", d.word_frames()},
        {"worst_word_gap", d.worst_word_gap()},
        {"decode_ms", d.decode_ms},
        {"loudest_dbfs", r.levels.loudest_dbfs},
        {"floor_dbfs", r.levels.floor_dbfs}}}};
}

}  // namespace cogil
