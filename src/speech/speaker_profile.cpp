#include "speech/speaker_profile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "language/command.h"
#include "language/dialogue.h"
#include "speech/jsgf.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;

constexpr const char* kKeyFile = "key.txt";

bool is_sentence(const std::string& text) {
  return parse_dialogue_cue(text).has_value() || try_parse_command(text).has_value();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The known sentence's pronunciations as aligned, for adaptation.
AdaptationSentence aligned(const Audio& audio, const Decoding& known) {
  AdaptationSentence s{audio.samples, {}};
  for (const WordScore& w : known.words) s.entries.push_back(w.entry);
  return s;
}

// PocketSphinx's MLLR file (parse_mllr, mllr.h). Throws InputError at `field` for anything else:
// PocketSphinx would read past it.
std::string mllr_transform(const JsonField& field) {
  const std::string text = field.string();
  try {
    parse_mllr(text);
  } catch (const std::runtime_error& e) {
    field.fail("is not an MLLR transform (" + std::string(e.what()) + ")");
  }
  return text;
}

}  // namespace

std::vector<CalibrationRecording> read_calibration_set(const std::string& dir) {
  if (!fs::is_directory(dir)) throw_input_error(dir, "", "", "is not a folder");
  std::vector<std::string> wavs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".wav")
      wavs.push_back(entry.path().filename().string());
  std::sort(wavs.begin(), wavs.end());
  if (wavs.empty()) throw_input_error(dir, "", "", "holds no .wav recordings");
  const fs::path key = fs::path(dir) / kKeyFile;
  std::vector<CalibrationRecording> set;
  if (!fs::exists(key)) {
    for (const std::string& w : wavs) {
      std::string text = fs::path(w).stem().string();
      std::replace(text.begin(), text.end(), '_', ' ');
      if (!is_sentence(text))
        throw_input_error(dir, w, "\"" + text + "\"",
                          "is not a sentence of the grammar, and there is no key file " +
                              std::string(kKeyFile) + " (lines \"FILE.wav sentence\")");
      set.push_back({(fs::path(dir) / w).string(), text});
    }
    return set;
  }
  std::ifstream in(key);
  std::map<std::string, std::string> said;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream words(line);
    std::string file, text, w;
    if (!(words >> file) || file[0] == '#') continue;
    while (words >> w) text += (text.empty() ? "" : " ") + w;
    const std::string where = key.string() + ":" + std::to_string(number);
    if (std::find(wavs.begin(), wavs.end(), file) == wavs.end())
      throw_input_error(where, "file", file, "is not a .wav file in " + dir);
    if (!is_sentence(text))
      throw_input_error(where, "sentence", "\"" + text + "\"", "is not a sentence of the grammar");
    said[file] = text;
  }
  for (const std::string& w : wavs) {
    if (!said.count(w)) throw_input_error(key.string(), "file", w, "is not listed in the key");
    set.push_back({(fs::path(dir) / w).string(), said[w]});
  }
  return set;
}

SpeakerProfile calibrate_speaker(Recognizer& recognizer,
                                 const std::vector<CalibrationRecording>& recordings,
                                 const ListenOptions& base,
                                 const std::optional<MllrOptions>& adapt) {
  SpeakerProfile profile;
  profile.options = base;
  profile.accents = recognizer.accents();
  profile.shift = recognizer.mllr() == calibration_voices_mllr();
  if (recordings.empty()) return profile;  // nothing to measure: the defaults stay
  std::vector<Audio> audio;
  for (const CalibrationRecording& r : recordings) audio.push_back(read_utterance(r.wav));
  std::optional<Recognizer> adapted;
  if (adapt) {
    std::vector<AdaptationSentence> sentences;
    for (std::size_t i = 0; i < recordings.size(); ++i) {
      const Decoding known =
          recognizer.decode(audio[i].samples, dictionary_text(recordings[i].text));
      if (!known.words.empty()) sentences.push_back(aligned(audio[i], known));
    }
    if (sentences.empty())
      throw_input_error(fs::path(recordings.front().wav).parent_path().string(), "", "",
                        "has no recording that aligns to its sentence: nothing to adapt to");
    RecognizerOptions options;
    options.accents = recognizer.accents();
    MllrOptions from = *adapt;
    from.base = recognizer.mllr();
    options.mllr = profile.mllr = estimate_mllr(options.model_dir, sentences, from);
    adapted.emplace(options);
  }
  Recognizer& measuring = adapted ? *adapted : recognizer;
  std::vector<double> gaps;
  for (std::size_t i = 0; i < recordings.size(); ++i) {
    const CalibrationRecording& r = recordings[i];
    const Decoding known = measuring.decode(audio[i].samples, dictionary_text(r.text));
    ListenOptions hearing = base;  // what is heard, not what it might be confused with
    hearing.runner_up = false;
    const ListenResult heard = understand(measuring, audio[i], hearing);
    profile.sentences.push_back({r.wav, r.text, heard.text, known.normalized_gap()});
    if (!known.words.empty()) gaps.push_back(known.normalized_gap());
  }
  if (gaps.empty()) return profile;  // nothing aligned: the defaults stay
  profile.normalized_gap_median = median(gaps);
  profile.options.max_normalized_gap =
      std::clamp(profile.normalized_gap_median + kGapSpread, base.max_normalized_gap,
                 base.max_normalized_gap + kMaxGapRaise);
  return profile;
}

Json to_json(const SpeakerProfile& p) {
  Json sentences = Json::array();
  for (const CalibratedSentence& s : p.sentences)
    sentences.push_back({{"wav", s.wav},
                         {"text", s.text},
                         {"heard", s.heard},
                         {"normalized_gap", s.normalized_gap}});
  Json json = {{"max_normalized_gap", p.options.max_normalized_gap},
               {"confirm_margin", p.options.confirm_margin},
               {"normalized_gap_median", p.normalized_gap_median},
               {"accents", p.accents},
               {"shift", p.shift},
               {"sentences", sentences}};
  if (!p.mllr.empty()) json["mllr"] = p.mllr;
  return json;
}

void write_speaker_profile(const std::string& path, const SpeakerProfile& profile) {
  std::ofstream out(path);
  if (!(out << to_json(profile).dump(2) << "\n"))
    throw_input_error(path, "", "", "cannot be written");
}

Speaker read_speaker(const std::string& path) {
  const Json json = read_json_file(path);
  const JsonField root(json, path);
  Speaker speaker;
  ListenOptions& options = speaker.listen;
  options.max_normalized_gap = root.at("max_normalized_gap").number();
  options.confirm_margin = root.at("confirm_margin").non_negative();
  if (options.max_normalized_gap > ListenOptions{}.max_normalized_gap + kMaxGapRaise)
    root.at("max_normalized_gap")
        .fail("is above the largest a calibration sets (" +
              std::to_string(ListenOptions{}.max_normalized_gap + kMaxGapRaise) + ")");
  if (json.contains("accents")) speaker.recognizer.accents = root.at("accents").boolean();
  // A profile without "shift" was written before the shift and measured without it; a transform
  // of its own replaces the recogniser's either way.
  if (!json.contains("shift") || !root.at("shift").boolean()) speaker.recognizer.mllr.clear();
  if (json.contains("mllr")) speaker.recognizer.mllr = mllr_transform(root.at("mllr"));
  return speaker;
}

}  // namespace cogil
