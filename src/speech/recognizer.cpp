#include "speech/recognizer.h"

#include <pocketsphinx.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "core/read_file.h"
#include "speech/jsgf.h"
#include "speech/pronunciation.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;

constexpr const char* kGrammarSearch = "commands";
constexpr const char* kPhoneSearch = "phones";
constexpr const char* kSentenceSearch = "sentence";
constexpr const char* kChoiceSearch = "choice";
// PocketSphinx keeps path scores shifted right by SENSCR_SHIFT (10 bits, its hmm.h).
constexpr double kScoreScale = 1 << 10;

struct Segment {
  std::string word;   // base word: "the"
  std::string entry;  // the dictionary entry of the pronunciation taken: "the(2)"
  int first = 0, last = 0;
  double score = 0;  // nats
};

bool is_word(const std::string& w) {  // not silence, a filler or a null transition
  return !w.empty() && w[0] != '<' && w[0] != '[' && w[0] != '+' && w != "(NULL)";
}

std::string_view base_word(std::string_view line) {  // "the(2) DH IY" -> "the"
  return dictionary_word(line.substr(0, line.find_first_of(" \t")));
}

std::string read_file(const fs::path& path) {
  std::optional<std::string> text = file_contents(path);
  if (!text)
    throw std::runtime_error("cannot read " + path.string() + " (install pocketsphinx-en-us)");
  return std::move(*text);
}

// Calls `entry(base word, whole line)` for every line of a CMUdict-format dictionary.
template <typename F>
void for_each_entry(const std::string& dict_text, F entry) {
  std::string_view text = dict_text;
  while (!text.empty()) {
    const auto end = std::min(text.find('\n'), text.size());
    const std::string_view line = text.substr(0, end);
    if (!line.empty()) entry(base_word(line), line);
    text.remove_prefix(std::min(end + 1, text.size()));
  }
}

// A file removed when this goes out of scope.
struct TemporaryFile {
  fs::path path;
  explicit TemporaryFile(fs::path p) : path(std::move(p)) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    std::error_code ignored;
    fs::remove(path, ignored);
  }
};

int phone_count(std::string_view line) {  // "the(2) DH IY" -> 2
  std::istringstream in{std::string(line)};
  std::string token;
  int n = -1;
  while (in >> token) ++n;
  return std::max(n, 1);
}

// A file name of this process in the temporary folder, new on every call.
fs::path temporary_path(const std::string& extension) {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() /
         ("cogil-" + std::to_string(getpid()) + "-" + std::to_string(counter++) + extension);
}

// The grammar's words (every pronunciation, and with `accents` the variants of
// grammar_dictionary) in a temporary dictionary: PocketSphinx then loads about a hundred entries
// instead of 135 000. Throws naming the first word the full dictionary lacks. Fills `phones` with
// the number of phones of each entry.
fs::path small_dictionary(const fs::path& full_dict, const std::vector<std::string>& words,
                          bool accents, std::unordered_map<std::string, int>& phones) {
  const std::string text = grammar_dictionary(read_file(full_dict), words, accents);
  std::unordered_set<std::string_view> found;
  for_each_entry(text, [&](std::string_view word, std::string_view line) {
    found.insert(word);
    phones[std::string(line.substr(0, line.find_first_of(" \t")))] = phone_count(line);
  });
  for (const std::string& w : words)
    if (!found.count(w))
      throw std::runtime_error("the dictionary " + full_dict.string() + " does not know '" + w +
                               "'");
  const fs::path path = temporary_path(".dict");
  std::ofstream out(path);
  if (!(out << text)) throw std::runtime_error("cannot write " + path.string());
  return path;
}

ps_decoder_t* make_decoder(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  cmd_ln_t* config =
      cmd_ln_parse_r(nullptr, ps_args(), static_cast<int>(argv.size()), argv.data(), TRUE);
  if (!config) throw std::runtime_error("PocketSphinx rejected its options");
  ps_decoder_t* ps = ps_init(config);
  cmd_ln_free_r(config);
  if (!ps) throw std::runtime_error("PocketSphinx could not load its model");
  return ps;
}

// Exact digital silence (synthetic speech has it between words) gives log(0) frame energies
// that upset the front end; one bit of triangular dither, seeded per utterance so that decoding
// stays deterministic, keeps every frame finite.
std::vector<std::int16_t> dithered(std::span<const std::int16_t> samples) {
  std::vector<std::int16_t> out(samples.begin(), samples.end());
  std::minstd_rand rng(1);
  std::uniform_int_distribution<int> bit(0, 1);
  for (std::int16_t& s : out)
    s = static_cast<std::int16_t>(std::clamp(s + bit(rng) - bit(rng), -32768, 32767));
  return out;
}

// The phone loop's score over frames [first, last], sharing each phone's score by frames.
double score_within(const std::vector<Segment>& phones, int first, int last) {
  double score = 0;
  for (const Segment& p : phones) {
    const int overlap = std::min(last, p.last) - std::max(first, p.first) + 1;
    if (overlap > 0) score += p.score * overlap / (p.last - p.first + 1);
  }
  return score;
}

// Runs `search` over the whole utterance; returns its best path's hypothesis and segments.
std::string run_pass(ps_decoder_t* ps, const char* search, std::span<const std::int16_t> audio,
                     std::vector<Segment>& segments) {
  if (ps_set_search(ps, search) < 0 || ps_start_utt(ps) < 0 ||
      ps_process_raw(ps, audio.data(), audio.size(), FALSE, TRUE) < 0 || ps_end_utt(ps) < 0)
    throw std::runtime_error(std::string("PocketSphinx failed decoding with search ") + search);
  logmath_t* lmath = ps_get_logmath(ps);
  segments.clear();
  for (ps_seg_t* seg = ps_seg_iter(ps); seg; seg = ps_seg_next(seg)) {
    Segment s;
    s.entry = ps_seg_word(seg);
    s.word = base_word(s.entry);
    ps_seg_frames(seg, &s.first, &s.last);
    std::int32_t ascr = 0, lscr = 0, lback = 0;
    ps_seg_prob(seg, &ascr, &lscr, &lback);
    s.score = logmath_log_to_ln(lmath, ascr) * kScoreScale;
    segments.push_back(std::move(s));
  }
  std::int32_t best = 0;
  const char* hyp = ps_get_hyp(ps, &best);
  return hyp ? hyp : "";
}

}  // namespace

std::string default_model_dir() {
  return COGIL_SPHINX_MODELDIR "/en-us";
}

int Decoding::word_frames() const {
  int n = 0;
  for (const WordScore& w : words) n += w.frames();
  return n;
}

double Decoding::gap_per_frame() const {
  double grammar = 0, phones = 0;
  for (const WordScore& w : words) grammar += w.grammar_score, phones += w.phone_loop_score;
  return words.empty() ? 0.0 : (phones - grammar) / word_frames();
}

double Decoding::worst_word_gap() const {
  double worst = 0;
  for (const WordScore& w : words) worst = std::max(worst, w.gap_per_frame());
  return worst;
}

// Two decoders on the same acoustic model, so that the two passes can run at the same time.
struct Recognizer::Decoder {
  ps_decoder_t* grammar = nullptr;
  ps_decoder_t* phones = nullptr;
  ps_decoder_t* wide = nullptr;  // the grammar with wider beams, for when `grammar` fails
  // Wide beams and every senone scored in every frame: the decoders of choose(), two so that
  // choose_both() runs both at once.
  ps_decoder_t* choice[2] = {nullptr, nullptr};
  bool retry = true;
  bool accents = true;
  std::string mllr;
  std::unordered_map<std::string, int> phone_counts;  // dictionary entry -> its phones
  ~Decoder() {
    if (grammar) ps_free(grammar);
    if (phones) ps_free(phones);
    if (wide) ps_free(wide);
    for (ps_decoder_t* c : choice)
      if (c) ps_free(c);
  }
};

Recognizer::Recognizer(RecognizerOptions options) : decoder_(std::make_unique<Decoder>()) {
  if (options.top_gaussians < 1)
    throw std::runtime_error("top_gaussians " + std::to_string(options.top_gaussians) +
                             " is below 1");
  decoder_->accents = options.accents && options.jsgf.empty();  // the variants: default grammar
  // The default shift belongs to Debian's en-us model; another model is taken as it is.
  if (options.mllr == calibration_voices_mllr() &&
      fs::path(options.model_dir) != fs::path(default_model_dir()))
    options.mllr.clear();
  decoder_->mllr = options.mllr;
  const fs::path dir = options.model_dir;
  const fs::path hmm = dir / "en-us", full_dict = dir / "cmudict-en-us.dict";
  if (!fs::exists(hmm / "mdef"))
    throw std::runtime_error("no acoustic model in " + hmm.string() +
                             " (install pocketsphinx-en-us)");
  std::optional<TemporaryFile> dict;
  if (options.jsgf.empty()) {
    options.jsgf = command_jsgf();
    dict.emplace(
        small_dictionary(full_dict, grammar_words(), options.accents, decoder_->phone_counts));
  }
  const std::string dict_path = dict ? dict->path.string() : full_dict.string();
  // Beams wider than PocketSphinx's defaults (1e-48, 7e-29, 1e-48): with those, a long sentence
  // in a voice unlike the model's ("play the yo-yo while keeping similar dynamics", espeak-ng's
  // default voice) lost its only path through the grammar and decoded as nothing. Same speed.
  std::vector<std::string> args = {"-hmm",   hmm.string(),
                                   "-dict",  dict_path,
                                   "-logfn", "/dev/null",
                                   "-beam",  "1e-60",
                                   "-wbeam", "1e-40",
                                   "-pbeam", "1e-60",
                                   "-topn",  std::to_string(options.top_gaussians)};
  std::optional<TemporaryFile> mllr;  // PocketSphinx reads it when each decoder is made
  if (!options.mllr.empty()) {
    mllr.emplace(temporary_path(".mllr"));
    if (!(std::ofstream(mllr->path) << options.mllr))
      throw std::runtime_error("cannot write " + mllr->path.string());
    args.insert(args.end(), {"-mllr", mllr->path.string()});
  }
  for (std::size_t i = 0; i + 1 < options.extra_args.size(); i += 2) {  // replace or add
    const auto it = std::find(args.begin(), args.end(), options.extra_args[i]);
    if (it != args.end()) {
      *(it + 1) = options.extra_args[i + 1];
    } else {
      args.insert(args.end(), {options.extra_args[i], options.extra_args[i + 1]});
    }
  }
  decoder_->grammar = make_decoder(args);
  if (ps_set_jsgf_string(decoder_->grammar, kGrammarSearch, options.jsgf.c_str()) < 0)
    throw std::runtime_error("PocketSphinx rejected the command grammar");
  // A long sentence in an unfamiliar voice can still lose its path ("can you push the ball while
  // avoiding the obstacle or keep similar dynamics", espeak-ng's en-us at 175 words a minute):
  // a second pass with wider beams (RecognizerOptions::retry_widening) finds it.
  std::vector<std::string> wide_args = args;
  for (const char* beam : {"-beam", "-pbeam", "-wbeam"}) {
    auto it = std::find(wide_args.begin(), wide_args.end(), beam) + 1;
    std::ostringstream beam_value;  // not std::to_string: its %f writes 1e-80 as 0, no beam
    beam_value << std::stod(*it) / std::max(1.0, options.retry_widening);
    *it = beam_value.str();
  }
  decoder_->retry = options.retry_widening > 1;
  decoder_->wide = make_decoder(wide_args);
  if (ps_set_jsgf_string(decoder_->wide, kGrammarSearch, options.jsgf.c_str()) < 0)
    throw std::runtime_error("PocketSphinx rejected the command grammar");
  // choose() scores sentences against each other, so its decoders compute every senone in every
  // frame: PocketSphinx scores a frame relative to its best active senone, and which are active
  // depends on the grammar, so without it one sentence scored in two grammars differed by up to
  // 70 nats ("lift the ball" alone fitting a "lift the box" 36 nats better than "lift the box"
  // alone; with it the sentence heard fits best alone in 40 of 40). The grammar and phone-loop
  // passes keep PocketSphinx's own scoring, which the acceptance threshold was set on (with its
  // default four Gaussians a codebook, and kept at top_gaussians: the calibration voices accept
  // 3 of 200 off-task sentences at 16, 4 at 4). Scoring every senone, the choice decoders keep
  // PocketSphinx's four Gaussians: sixteen made a command's runner-up 2.5 times slower.
  wide_args.insert(wide_args.end(), {"-compallsen", "yes"});
  *(std::find(wide_args.begin(), wide_args.end(), "-topn") + 1) =
      std::to_string(kChoiceTopGaussians);
  for (ps_decoder_t*& c : decoder_->choice) c = make_decoder(wide_args);
  // Context-independent phones, no phone language model: every phone may follow every other.
  args.insert(args.end(), {"-allphone_ci", "yes"});
  decoder_->phones = make_decoder(args);
  if (ps_set_allphone(decoder_->phones, kPhoneSearch, nullptr) < 0)
    throw std::runtime_error("PocketSphinx could not build the phone loop");
}

Recognizer::~Recognizer() = default;
Recognizer::Recognizer(Recognizer&&) noexcept = default;
Recognizer& Recognizer::operator=(Recognizer&&) noexcept = default;

bool Recognizer::accents() const {
  return decoder_->accents;
}

const std::string& Recognizer::mllr() const {
  return decoder_->mllr;
}

Decoding Recognizer::decode(std::span<const std::int16_t> samples, const std::string& sentence) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::int16_t> audio = dithered(samples);
  Decoding d;
  std::vector<Segment> words, phones;
  // The phone loop runs beside the grammar, over the whole utterance so that both passes
  // normalise the cepstra alike.
  auto phone_pass = std::async(std::launch::async,
                               [&] { run_pass(decoder_->phones, kPhoneSearch, audio, phones); });
  const char* search = kGrammarSearch;
  if (!sentence.empty()) {
    const std::string jsgf = "#JSGF V1.0;\ngrammar known;\npublic <s> = " + sentence + ";\n";
    if (ps_set_jsgf_string(decoder_->grammar, kSentenceSearch, jsgf.c_str()) < 0)
      throw std::runtime_error("PocketSphinx rejected the sentence \"" + sentence + "\"");
    search = kSentenceSearch;
  }
  ps_decoder_t* grammar = decoder_->grammar;
  d.hypothesis = run_pass(grammar, search, audio, words);
  if (d.hypothesis.empty() && sentence.empty() && decoder_->retry)
    d.hypothesis = run_pass(grammar = decoder_->wide, kGrammarSearch, audio, words);
  d.frames = ps_get_n_frames(grammar);
  phone_pass.get();
  const auto phone_count_of = [this](const std::string& entry) {
    const auto it = decoder_->phone_counts.find(entry);
    return it == decoder_->phone_counts.end() ? 1 : it->second;
  };
  if (!d.hypothesis.empty()) {  // else no sentence fits: nothing to compare
    for (const Segment& s : words) d.grammar_score += s.score;
    for (const Segment& p : phones) d.phone_loop_score += p.score;
    for (const Segment& s : words)
      if (is_word(s.word))
        d.words.push_back({s.word, s.first, s.last, s.score, score_within(phones, s.first, s.last),
                           phone_count_of(s.entry), s.entry});
  }
  d.decode_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return d;
}

namespace {

// The pass of choose(): `audio` already dithered.
std::optional<Choice> choose_on(ps_decoder_t* ps, const std::vector<std::int16_t>& audio,
                                const std::vector<std::string>& sentences) {
  if (sentences.empty()) return std::nullopt;
  std::string rule;
  for (const std::string& s : sentences) rule += (rule.empty() ? "" : " | ") + s;
  const std::string jsgf = "#JSGF V1.0;\ngrammar choice;\npublic <s> = " + rule + ";\n";
  if (ps_set_jsgf_string(ps, kChoiceSearch, jsgf.c_str()) < 0)
    throw std::runtime_error("PocketSphinx rejected the sentences \"" + rule + "\"");
  std::vector<Segment> segments;
  Choice c;
  c.sentence = run_pass(ps, kChoiceSearch, audio, segments);
  if (c.sentence.empty()) return std::nullopt;
  for (const Segment& s : segments) c.acoustic_score += s.score;
  return c;
}

}  // namespace

// Wide beams: the grammars are small, so they cost little, and a sentence far behind at its
// first word ("grasp" for a "drop the toy") survives to the words that decide.
std::optional<Choice> Recognizer::choose(std::span<const std::int16_t> samples,
                                         const std::vector<std::string>& sentences) {
  return choose_on(decoder_->choice[0], dithered(samples), sentences);
}

std::pair<std::optional<Choice>, std::optional<Choice>> Recognizer::choose_both(
    std::span<const std::int16_t> samples, const std::vector<std::string>& first,
    const std::vector<std::string>& second) {
  const std::vector<std::int16_t> audio = dithered(samples);
  auto other =
      std::async(std::launch::async, [&] { return choose_on(decoder_->choice[1], audio, second); });
  std::optional<Choice> one = choose_on(decoder_->choice[0], audio, first);
  return {std::move(one), other.get()};
}

std::vector<std::string> missing_words(const std::string& dict_path,
                                       const std::vector<std::string>& words) {
  const std::string text = read_file(dict_path);
  std::unordered_set<std::string_view> known;
  for_each_entry(text, [&](std::string_view word, std::string_view) { known.insert(word); });
  std::vector<std::string> missing;
  for (const std::string& w : words)
    if (!known.count(w)) missing.push_back(w);
  return missing;
}

}  // namespace cogil
